#!/usr/bin/env bash
# `pathlab gui --actions FILE`:
#   - a bad action file: one line naming the file, the action and the field, exit 2;
#   - a script runs under Xvfb: one latency line per action, the report, a
#     screenshot of the window at the size it was resized to, and a saved
#     state that holds what the actions set; a broken state file is refused by
#     the GUI (its message in the action's line) and the session goes on.
set -u
PL="$1"
CHECK="$2"
tmp=$(mktemp -d)
source "$(dirname "$0")/xvfb.sh"
trap 'stop_xvfb; rm -rf "$tmp"' EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }

# 1. Bad action files (checked before any window opens).
check_error() {  # FILE CONTENT EXPECTED...
    local f="$tmp/$1" content="$2"
    shift 2
    printf '%s' "$content" > "$f"
    err=$(env -u DISPLAY "$PL" gui --actions "$f" 2>&1 >/dev/null)
    rc=$?
    if [ "$rc" != 2 ] || [ "$(printf '%s' "$err" | grep -c '')" != 1 ]; then
        bad "--actions $1 -> rc=$rc, stderr: $err"
        return
    fi
    for want in "$1" "$@"; do
        printf '%s' "$err" | grep -qF -- "$want" || { bad "--actions $1: '$want' not in: $err"; return; }
    done
    echo "ok: $err"
}
check_error bad-pixel.json '[{"algorithm": "pt"}, {"pixel": [1]}]' "action 2" "'pixel'" "[x, y]"
check_error bad-algorithm.json '[{"algorithm": "mlt"}]' "action 1" "'algorithm'" "unknown value 'mlt'"
check_error unknown.json '["reset", {"zoom": 2}]' "action 2" "'zoom'" "unknown action"
check_error two-keys.json '[{"wait": 2, "seed": 1}]' "action 1" "one key"
check_error range.json '[{"maxLength": 0}]' "action 1" "'maxLength'" "out of range"
check_error no-arg.json '["exposure"]' "action 1" "'exposure'" "needs an argument"
check_error truncated.json '[{"wait": ' "not valid JSON"
check_error object.json '{"actions": []}' "expected a JSON array"
check_error bad-flag.json '[{"lightVertices": "yes"}]' "action 1" "'lightVertices'" "expected true or false"
check_error bad-colour.json '[{"lightVertexColour": "power"}]' "action 1" "'lightVertexColour'" "unknown value 'power'"
err=$("$PL" gui --actions "$tmp/missing.json" 2>&1 >/dev/null)
[ $? = 2 ] && printf '%s' "$err" | grep -q "missing.json: cannot open" || bad "--actions missing.json: $err"
err=$(env -u DISPLAY -u WAYLAND_DISPLAY "$PL" gui --actions "$tmp/bad-algorithm.json" 2>&1 >/dev/null)
[ $? = 2 ] || bad "no display: exit code"

# 2. A script in the window.
start_xvfb 1400x900x24
printf '{"render": {"maxLength": "ten"}}' > "$tmp/broken-state.json"
cat > "$tmp/demo.json" <<JSON
[{"scene": "furnace"}, {"algorithm": "lt"}, {"heuristic": "uniform"}, {"maxLength": 3}, {"seed": 11},
 {"techniques": "all,-s0t3"}, {"techniques": "nonsense"}, {"exposure": 2}, {"display": "linear"},
 {"pixel": [10, 12]}, {"sample": 5}, {"step": 1}, {"grid": "unweighted"}, "pause", "reset", "resume",
 {"loadState": "$tmp/broken-state.json"}, {"resize": [900, 600]}, {"wait": 3}, {"waitSpp": 2},
 {"screenshot": "$tmp/shot.png"}, {"saveState": "$tmp/state.json"}, "quit"]
JSON
out=$(cd "$tmp" && timeout 300 "$PL" gui --size 48x48 --window-size 1000x700 --actions "$tmp/demo.json" \
      --actions-report "$tmp/report.json" 2>&1)
rc=$?
echo "$out" | grep -E "^action|^actions:"
[ "$rc" = 0 ] || bad "gui --actions exited $rc: $out"
[ "$(printf '%s\n' "$out" | grep -cE '^action [0-9]+/23 .*: [0-9.]+ ms')" = 23 ] || bad "not one latency line per action"
printf '%s\n' "$out" | grep -E '^action 7/23 techniques nonsense: .* status: techniques:' >/dev/null ||
    bad "the bad technique list is not refused in its line"
printf '%s\n' "$out" | grep -E '^action 17/23 loadState .*status: .*broken-state.json.*maxLength' >/dev/null ||
    bad "the broken state file is not refused naming it and the field"
printf '%s\n' "$out" | grep -qE '^actions: 23 of 23 answered' || bad "no summary line"
"$CHECK" "$tmp/shot.png" 900 600 || bad "screenshot after resize"
for want in '"scene": "furnace"' '"algorithm": "lt"' '"heuristic": "uniform"' '"maxLength": 3' '"seed": 11' \
            '"techniques": "all,-s0t3"' '"exposure": 2.0' '"mode": "linear"' '"sample": 5' '"image": "unweighted"' \
            '"paused": false'; do
    grep -qF -- "$want" "$tmp/state.json" || bad "saved state lacks $want"
done
grep -A3 '"pixel"' "$tmp/state.json" | tr -d ' \n' | grep -q '\[10,12\]' || bad "saved state lacks the pixel 10,12"
python3 -c "import json,sys; r=json.load(open(sys.argv[1])); assert len(r['actions'])==23 and all(a['ms']>0 and a['residentMB']>0 for a in r['actions'])" \
    "$tmp/report.json" || bad "report"

# 3. Vertex merging's scene-view overlays: set by actions, kept in the saved state.
cat > "$tmp/merging.json" <<JSON
[{"algorithm": "vcm"}, {"lightVertices": true}, {"lightVertexColour": "throughput"}, {"mergeRadius": false},
 {"pixel": [20, 30]}, {"waitSpp": 1}, {"screenshot": "$tmp/merging.png"}, {"saveState": "$tmp/merging-state.json"}, "quit"]
JSON
out=$(cd "$tmp" && timeout 300 "$PL" gui --scene cornell-smallvcm --size 48x48 --window-size 1000x700 \
      --actions "$tmp/merging.json" 2>&1)
[ $? = 0 ] || bad "gui --actions merging.json: $out"
"$CHECK" "$tmp/merging.png" 1000 700 || bad "merging screenshot"
python3 -c "import json,sys; v=json.load(open(sys.argv[1]))['sceneView']; assert v['lightVertices'] is True and v['lightVertexColour']=='throughput' and v['mergeRadius'] is False, v" \
    "$tmp/merging-state.json" || bad "saved state lacks the merging overlays"
exit $fail
