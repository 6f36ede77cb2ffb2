#!/usr/bin/env bash
# The real GUI window under Xvfb, and the GUI's command-line behaviour:
#   - `pathlab gui --frames N --screenshot F` opens the window, renders, writes
#     a non-trivial PNG of the window's size and exits 0;
#   - a state file is loaded, and the state saved on quit keeps it;
#   - a broken state file: one line naming the file, exit 2;
#   - `pathlab screenshot` draws the inspector headless from that state;
#   - without a display, one line says so and the images land in pathlab-output/.
set -u
PL="$1"
CHECK="$2"
tmp=$(mktemp -d)
source "$(dirname "$0")/xvfb.sh"
trap 'stop_xvfb; rm -rf "$tmp"' EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }
start_xvfb 1400x900x24  # one server for the whole script, ready before the first window

# 1. The window: 40 frames, a screenshot, exit code 0.
out=$(cd "$tmp" && timeout 300 "$PL" gui --size 96x96 --max-length 4 --window-size 1280x720 --frames 40 \
      --screenshot "$tmp/window.png" 2>&1)
rc=$?
echo "$out"
[ "$rc" = 0 ] || bad "pathlab gui --frames exited $rc"
printf '%s' "$out" | grep -q "^gui: 40 frames" || bad "no frame statistics line"
"$CHECK" "$tmp/window.png" 1280 720 || bad "window screenshot"
printf '%s' "$out" | grep -q "over 33 ms" || bad "no frame interval statistics"

# 1b. Incremental drawing: every frame that was drawn only where it changed
# must equal a full redraw of it, pixel for pixel (app/gui_presenter.h). The
# frames to check come from scripted changes while the image renders, one
# frame each (pathlab gui --actions), not from how fast this machine renders.
cat > "$tmp/redraws.json" <<'JSON'
[{"exposure": 1.5}, {"display": "false-colour"}, {"pixel": [40, 30]}, {"grid": "weight"}, {"exposure": -2},
 {"display": "srgb"}, {"pixel": [100, 90]}, {"grid": "unweighted"}, {"algorithm": "pt"}, {"sample": 3},
 {"step": 1}, {"resize": [1100, 700]}, {"wait": 2}, "quit"]
JSON
out=$(cd "$tmp" && timeout 300 "$PL" gui --size 128x128 --max-length 5 --window-size 1280x720 \
      --actions "$tmp/redraws.json" --check-drawing 2>&1)
rc=$?
echo "$out" | grep "incremental"
[ "$rc" = 0 ] || bad "gui --check-drawing exited $rc"
printf '%s' "$out" | grep -Eq "checked on (1[2-9]|[2-9][0-9]|[1-9][0-9][0-9]+) frames: 0 pixels differ" || bad "incremental drawing differs from a full redraw (or fewer than the 12 changed frames checked): $out"

# 2. A state file in, the state out on quit.
cat > "$tmp/lecture.json" <<'JSON'
{"scene": "cornell-smallvcm-diffuse", "size": [64, 48],
 "render": {"algorithm": "pt", "heuristic": "balance", "maxLength": 3, "techniques": "all,-s0t3", "targetSpp": 2},
 "display": {"exposure": 1.5, "mode": "false-colour"},
 "inspector": {"pixel": [30, 20], "sample": 3}, "grid": {"image": "weight"}}
JSON
out=$(cd "$tmp" && timeout 300 "$PL" gui --state "$tmp/lecture.json" --frames 10 --save-state "$tmp/saved.json" 2>&1)
rc=$?
[ "$rc" = 0 ] || bad "gui --state: exit $rc: $out"
for want in '"scene": "cornell-smallvcm-diffuse"' '"algorithm": "pt"' '"heuristic": "balance"' '"techniques": "all,-s0t3"' \
            '"mode": "false-colour"' '"image": "weight"' '"sample": 3' '"Render"'; do
    grep -q -- "$want" "$tmp/saved.json" || bad "saved state lacks $want"
done
grep -A3 '"pixel"' "$tmp/saved.json" | tr -d ' \n' | grep -q '\[30,20\]' || bad "saved state lacks the pixel 30,20"

# 3. A broken state file: one line naming it, exit 2 (and no window).
printf '{"render": {"algorithm": "pt", "maxLength": "ten"}}' > "$tmp/broken.json"
printf '{"scene": ' > "$tmp/truncated.json"
for f in broken.json truncated.json missing.json; do
    err=$(cd "$tmp" && timeout 60 "$PL" gui --state "$tmp/$f" 2>&1 >/dev/null)
    rc=$?
    lines=$(printf '%s' "$err" | grep -c '')
    if [ "$rc" != 2 ] || [ "$lines" != 1 ] || ! printf '%s' "$err" | grep -q "$f"; then
        bad "gui --state $f -> rc=$rc, stderr: $err"
    else
        echo "ok: gui --state $f -> $err"
    fi
done

# 4. The inspector panel headless from the saved state.
out=$("$PL" screenshot --state "$tmp/saved.json" --panel inspector --spp 1 --out "$tmp/inspector.png" 2>&1)
rc=$?
[ "$rc" = 0 ] || bad "screenshot --state: exit $rc: $out"
"$CHECK" "$tmp/inspector.png" 0 0 || bad "inspector screenshot"

# 5. Error against time: the reference travels with the state; a bad one is one line naming it.
out=$(cd "$tmp" && timeout 300 "$PL" gui --scene furnace --size 48x48 --max-length 4 --reference analytic \
      --frames 10 --save-state "$tmp/ref.json" 2>&1)
rc=$?
[ "$rc" = 0 ] || bad "gui --reference analytic: exit $rc: $out"
grep -q '"reference": "analytic"' "$tmp/ref.json" || bad "saved state lacks the reference"
out=$("$PL" screenshot --state "$tmp/ref.json" --panel error --spp 16 --out "$tmp/error.png" 2>&1)
rc=$?
[ "$rc" = 0 ] || bad "screenshot --panel error: exit $rc: $out"
# A plot has few colours (no image in it): background, grid, ink, the curve, the guide.
"$CHECK" "$tmp/error.png" 960 600 6 || bad "error panel screenshot"
for args in "--scene furnace --reference $tmp/missing.exr|missing.exr: no such file" \
            "--scene cornell-smallvcm-diffuse --reference analytic|has no closed form"; do
    a="${args%%|*}"; want="${args#*|}"
    err=$(cd "$tmp" && timeout 60 "$PL" gui $a 2>&1 >/dev/null)
    rc=$?
    if [ "$rc" != 2 ] || [ "$(printf '%s' "$err" | grep -c '')" != 1 ] || ! printf '%s' "$err" | grep -q "$want"; then
        bad "gui $a -> rc=$rc, stderr: $err"
    else
        echo "ok: gui $a -> $err"
    fi
done

# 6. No display: say so in one line, render headless into pathlab-output/.
mkdir -p "$tmp/nodisplay"
err=$(cd "$tmp/nodisplay" && env -u DISPLAY -u WAYLAND_DISPLAY timeout 300 "$PL" gui --size 48x48 --max-length 3 2>&1 >"$tmp/nodisplay.out")
rc=$?
cat "$tmp/nodisplay.out"
[ "$rc" = 0 ] || bad "no-display fallback exited $rc: $err"
[ "$(printf '%s' "$err" | grep -c '')" = 1 ] && printf '%s' "$err" | grep -q "no display" || bad "no-display notice: $err"
"$CHECK" "$tmp/nodisplay/pathlab-output/cornell-smallvcm.png" 48 48 || bad "fallback image"
"$CHECK" "$tmp/nodisplay/pathlab-output/window.png" 1600 1000 || bad "fallback window screenshot"
grep -q "pathlab-output/window.png" "$tmp/nodisplay.out" || bad "fallback does not say where the window screenshot went"

exit $fail
