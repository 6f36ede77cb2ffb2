#!/usr/bin/env bash
# The window under simulated input (xdotool under Xvfb: an orbit drag in the
# scene view, tooltips over the grid and the render view, wheel zoom, focus
# changes): every frame drawn incrementally must equal a full redraw of it,
# pixel for pixel (app/gui_presenter.h), and the window must run to its last
# frame. Uses bench/gui_frames.sh for the input.
set -u
PL="$1"
out=$(CHECK=1 INTERACTION_ONLY=1 timeout 300 bash "$(dirname "$0")/../bench/gui_frames.sh" "$PL" 2>&1)
rc=$?
echo "$out"
[ "$rc" = 0 ] || { echo "FAIL: gui_frames.sh exited $rc"; exit 1; }
echo "$out" | grep -q "^gui: 700 frames" || { echo "FAIL: the window did not run its 700 frames"; exit 1; }
# However fast the machine: events that arrive between two frames are one frame.
echo "$out" | grep -Eq "checked on ([5-9]|[1-9][0-9]+) frames: 0 pixels differ" ||
    { echo "FAIL: incremental drawing differs from a full redraw (or fewer than 5 frames checked)"; exit 1; }
