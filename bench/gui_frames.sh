#!/usr/bin/env bash
# GUI frame intervals under Xvfb (software OpenGL), idle and while a user
# interacts: `bash bench/gui_frames.sh [build/pathlab]`. xdotool drags the
# orbit camera of the scene view, hovers over the technique grid and the render
# view, and zooms the render view while the window renders cornell-smallvcm
# at 512x512 with BPT. Prints the window's own statistics (`pathlab gui
# --frames`); a figure, not a test (shared machines are noisy).
# CHECK=1: also compare every incrementally drawn frame with a full redraw
# (tests/gui_interaction.sh); INTERACTION_ONLY=1: skip the idle run.
set -euo pipefail
PL="${1:-build/pathlab}"
command -v xdotool >/dev/null || { echo "bench/gui_frames.sh: needs xdotool (scripts/install-deps.sh)"; exit 2; }
source "$(dirname "$0")/../tests/xvfb.sh"
out=$(mktemp -d)
trap 'stop_xvfb; rm -rf "$out"' EXIT
start_xvfb 1920x1080x24  # returns once the server accepts connections

if [ -z "${INTERACTION_ONLY:-}" ]; then
    echo "== idle (rendering, no input), 450 frames"
    "$PL" gui --frames 450 | grep '^gui:'
fi

echo "== interacting: orbit drag in the scene view, hovering the grid and the render view, wheel zoom"
"$PL" gui --frames 700 ${CHECK:+--check-drawing} > "$out/frames.txt" &
gui=$!
win=$(xdotool search --sync --name PathLab | head -1)  # waits until the window is mapped
xdotool windowmove "$win" 0 0
# The default layout of a 1600x1000 window: scene view at x 0.56..1, y 0..0.6; grid at y 0.6..1.
xdotool mousemove 1200 300 mousedown 1
for i in $(seq 1 60); do xdotool mousemove_relative -- 4 1; sleep 0.01; done
xdotool mouseup 1
for i in $(seq 1 40); do xdotool mousemove $((500 + i * 8)) 800; sleep 0.02; done
for i in $(seq 1 40); do xdotool mousemove $((450 + i * 5)) $((200 + i * 3)); sleep 0.02; done
xdotool mousemove 600 300 click 4 click 4 click 5
wait $gui
grep '^gui:' "$out/frames.txt"
