#!/usr/bin/env bash
# Presentation mode in the real window (Xvfb + xdotool): `pathlab gui --tour
# lecture` stepped through every step with Page Down, a screenshot (F12) per
# step that is not blank and differs from the previous step's where the
# step's state differs, back to the first step with Page Up, where every
# step's state must equal the one seen on the way forward; no crash. Also:
# a layout saved at 1600x1000 and opened at 1280x720 keeps every window on
# screen, and a setting changed while paused resumes rendering.
set -u
PL="$1"
CHECK="$2"
TOUR="${3:-lecture}"
tmp=$(mktemp -d)
xvfb_pid=""
gui_pid=""
cleanup() {
    [ -n "$gui_pid" ] && kill "$gui_pid" 2>/dev/null
    [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null
    rm -rf "$tmp"
}
trap cleanup EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }
for tool in Xvfb xdotool python3; do
    command -v "$tool" >/dev/null || { echo "FAIL: $tool is not installed (scripts/install-deps.sh)"; exit 1; }
done

# Xvfb on a free display; -displayfd prints its number once it accepts clients.
Xvfb -displayfd 3 -screen 0 1920x1080x24 -nolisten tcp 3>"$tmp/display" 2>"$tmp/xvfb.log" &
xvfb_pid=$!
for _ in $(seq 1 300); do [ -s "$tmp/display" ] && break; kill -0 "$xvfb_pid" 2>/dev/null || break; sleep 0.1; done
[ -s "$tmp/display" ] || { echo "FAIL: Xvfb did not start: $(cat "$tmp/xvfb.log")"; exit 1; }
export DISPLAY=":$(head -1 "$tmp/display")"

# Waits (up to 40 s) until FILE is a complete PNG of the window's size.
wait_png() {
    for _ in $(seq 1 400); do
        [ -s "$1" ] && "$CHECK" "$1" "$2" "$3" 16 >/dev/null 2>&1 && return 0
        kill -0 "$gui_pid" 2>/dev/null || return 1
        sleep 0.1
    done
    return 1
}
# The window's id once it is mapped.
window_id() { xdotool search --sync --onlyvisible --name '^PathLab$' 2>/dev/null | head -1; }

# 1. Presentation: every step forward with Page Down, then back with Page Up.
steps=$(cd "$tmp" && "$PL" tour --list 2>/dev/null | awk -v t="$TOUR" '$1 == t {print $2}')
[ -n "$steps" ] && [ "$steps" -gt 0 ] 2>/dev/null || { echo "FAIL: pathlab tour --list has no '$TOUR' with a step count"; exit 1; }
mkdir -p "$tmp/fwd" "$tmp/back"
(cd "$tmp/fwd" && exec "$PL" gui --tour "$TOUR" --window-size 1280x720 --threads 2 >"$tmp/gui.log" 2>&1) &
gui_pid=$!
win=$(window_id)
[ -n "$win" ] || { echo "FAIL: no PathLab window: $(cat "$tmp/gui.log")"; exit 1; }
# Keys through XTEST to the focused window (GLFW ignores synthetic events sent to a window).
focus() {
    xdotool windowmove "$1" 0 0
    for _ in $(seq 1 100); do
        xdotool windowfocus "$1" 2>/dev/null
        [ "$(xdotool getwindowfocus 2>/dev/null)" = "$1" ] && return 0
        sleep 0.1
    done
}
focus "$win"
# Held for half a second: Dear ImGui 1.86 polls key state once per frame, and a
# tap shorter than a (software-rendered) frame would go unseen.
key() { xdotool keydown "$1"; sleep 0.5; xdotool keyup "$1"; }
shot() {  # shot DIR N: F12, wait for the PNG, keep it and the step's state as DIR/N.*
    local name got=""
    name=$(printf 'tour-step-%02d' "$2")
    for _ in 1 2 3; do  # a key the window has not seen yet (mapping, focus) is pressed again
        xdotool keydown F12  # held until the window has written the PNG
        wait_png "$tmp/fwd/pathlab-output/$name.png" 1280 720 && got=1
        xdotool keyup F12
        [ -n "$got" ] && break
    done
    [ -n "$got" ] || { bad "step $2: no screenshot"; return; }
    mv "$tmp/fwd/pathlab-output/$name.png" "$1/$2.png"
    mv "$tmp/fwd/pathlab-output/$name.json" "$1/$2.json"
}
for i in $(seq 1 "$steps"); do
    shot "$tmp/fwd" "$i"
    [ "$i" -lt "$steps" ] && key Next
done
for i in $(seq "$steps" -1 1); do
    shot "$tmp/back" "$i"
    [ "$i" -gt 1 ] && key Prior
done
kill -0 "$gui_pid" 2>/dev/null || bad "the window died while stepping: $(tail -3 "$tmp/gui.log")"
key ctrl+q
wait "$gui_pid"
rc=$?
gui_pid=""
[ "$rc" = 0 ] || bad "pathlab gui --tour exited $rc: $(tail -3 "$tmp/gui.log")"
python3 - "$tmp" "$steps" <<'PY' || fail=1
import json, sys, zlib
tmp, n = sys.argv[1], int(sys.argv[2])
ok = True
def state(d, i):
    with open(f"{tmp}/{d}/{i}.json") as f:
        return json.load(f)
def pixels(d, i):
    with open(f"{tmp}/{d}/{i}.png", "rb") as f:
        return f.read()
for i in range(1, n + 1):
    try:
        fwd, back = state("fwd", i), state("back", i)
    except OSError as e:
        print(f"FAIL: step {i}: {e}"); ok = False; continue
    if fwd != back:
        print(f"FAIL: step {i}: stepping back did not restore its state"); ok = False
    if i > 1:
        prev = state("fwd", i - 1)
        if prev != fwd and pixels("fwd", i) == pixels("fwd", i - 1):
            print(f"FAIL: step {i}: its state differs from step {i - 1} but the screenshot does not"); ok = False
print(f"{n} steps: states forward and back compared, screenshots of differing steps differ" if ok else "")
sys.exit(0 if ok else 1)
PY
for i in $(seq 1 "$steps"); do
    [ -f "$tmp/fwd/$i.png" ] && { "$CHECK" "$tmp/fwd/$i.png" 1280 720 64 >/dev/null || bad "step $i: blank screenshot"; }
done

# 2. A layout saved at 1600x1000, opened at 1280x720: every window on screen.
(cd "$tmp" && timeout 300 "$PL" gui --size 64x48 --max-length 3 --window-size 1600x1000 --frames 5 \
    --save-state "$tmp/big.json" >/dev/null 2>&1) || bad "gui at 1600x1000 failed"
(cd "$tmp" && timeout 300 "$PL" gui --state "$tmp/big.json" --window-size 1280x720 --frames 5 \
    --save-state "$tmp/small.json" >/dev/null 2>&1) || bad "gui --state at 1280x720 failed"
python3 - "$tmp/big.json" "$tmp/small.json" <<'PY' || fail=1
import json, sys
big, small = (json.load(open(p)) for p in sys.argv[1:3])
ok = big.get("layoutDisplay") == [1600, 1000] and small.get("layoutDisplay") == [1280, 720]
if not ok: print("FAIL: layoutDisplay", big.get("layoutDisplay"), small.get("layoutDisplay"))
wide = [n for n, w in big["layout"].items() if w["open"] and w["pos"][0] + w["size"][0] > 1280.5]
if not wide: print("FAIL: the 1600x1000 layout has no window beyond 1280: the test proves nothing"); ok = False
for name, w in small["layout"].items():
    (x, y), (sx, sy) = w["pos"], w["size"]
    if w["open"] and (x < -0.5 or y < -0.5 or x + sx > 1280.5 or y + sy > 720.5):
        print(f"FAIL: {name} at {x},{y} size {sx}x{sy} leaves the 1280x720 window"); ok = False
print("layout fitted: every window inside 1280x720" if ok else "")
sys.exit(0 if ok else 1)
PY

# 3. A setting changed while paused: rendering resumes (and says so).
cat > "$tmp/paused.json" <<'JSON'
{"scene": "cornell-smallvcm-diffuse", "size": [48, 48], "render": {"algorithm": "bpt", "maxLength": 3, "paused": true}}
JSON
(cd "$tmp" && exec "$PL" gui --state "$tmp/paused.json" --window-size 1280x720 --save-state "$tmp/resumed.json" \
    >"$tmp/paused.log" 2>&1) &
gui_pid=$!
win=$(window_id)
if [ -n "$win" ]; then
    focus "$win"
    key 1  # PT
    xdotool keydown F12
    wait_png "$tmp/pathlab-output/window.png" 1280 720 || bad "paused: no screenshot"
    xdotool keyup F12
    xdotool keydown ctrl+q
fi
wait "$gui_pid"
gui_pid=""
python3 - "$tmp/resumed.json" <<'PY' || fail=1
import json, sys
s = json.load(open(sys.argv[1]))
r = s["render"]
ok = r["algorithm"] == "pt" and r["paused"] is False
print("paused + new setting: resumed" if ok else f"FAIL: after a setting change while paused: {r}")
sys.exit(0 if ok else 1)
PY
exit $fail
