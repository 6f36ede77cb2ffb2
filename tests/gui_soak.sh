#!/usr/bin/env bash
# A semester in two minutes: the window under Xvfb runs a warm-up, then 1000
# random actions (fixed seed; `pathlab gui --actions`, app/gui_actions.h) -
# rapid switching of scenes, algorithms, techniques, lengths, display, pixels,
# window sizes, good and broken state files, broken scene files - then the
# warm-up's last configuration again. It must:
#   - answer every action: no crash, and no deadlock (the watchdog ends the
#     window with exit 3 when no frame is shown for PATHLAB_SOAK_WATCHDOG
#     seconds, default 5: a deadlock detector, not a speed test - on a shared
#     2-core machine a 1280x800 screenshot or a resize can take a second; the
#     actions slower than 1 s are counted in the summary line);
#   - refuse exactly the broken inputs, each with the GUI's message naming it;
#   - still obey at the end (the state saved after the last actions holds them);
#   - keep its memory bounded: resident memory at the end within 15% + 40 MB of
#     the resident memory after the warm-up (same configuration, same window size).
# Usage: gui_soak.sh PATHLAB [SEED]
set -u
PL="$1"
SEED="${2:-20261216}"
WATCHDOG="${PATHLAB_SOAK_WATCHDOG:-5}"
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
tmp=$(mktemp -d)
source "$here/xvfb.sh"
trap 'stop_xvfb; rm -rf "$tmp"' EXIT
start_xvfb 1400x900x24

python3 - "$tmp" "$root" "$SEED" <<'PY' || { echo "FAIL: cannot write the action file"; exit 1; }
import json, random, sys
tmp, root, seed = sys.argv[1], sys.argv[2], int(sys.argv[3])
rng = random.Random(seed)
good = {"scene": "cornell-smallvcm", "size": [64, 48],
        "render": {"algorithm": "bpt", "heuristic": "power", "maxLength": 6, "techniques": "all"},
        "display": {"exposure": 0.5}, "inspector": {"pixel": [20, 20], "sample": 2}, "grid": {"image": "weighted"}}
json.dump(good, open(f"{tmp}/good.json", "w"))
broken = {"broken-field.json": json.dumps({"render": {"maxLength": "ten"}}),
          "truncated.json": '{"scene": "furnace", "render": {',
          "bad-scene.json": json.dumps({"scene": "no-such-scene"}),
          "not-an-object.json": "[1, 2, 3]"}
for name, text in broken.items():
    open(f"{tmp}/{name}", "w").write(text)
broken_files = [f"{tmp}/{n}" for n in broken] + [f"{tmp}/missing.json"]
scenes = ["cornell-smallvcm", "cornell-smallvcm-diffuse", "furnace", "point-over-plane",
          f"{root}/assets/scenes/caustic.gltf"]
broken_scenes = [f"{root}/tests/gltf_corpus/broken-json.gltf", f"{root}/tests/gltf_corpus/accessor-missing.gltf",
                 f"{tmp}/missing.gltf"]

# Warm-up: every scene, algorithm and grid image, the longest paths, the
# largest window, a screenshot; it ends in the configuration the run ends in.
warm = []
for s in scenes:
    for a in ["pt", "lt", "bpt"]:
        warm += [{"scene": s}, {"algorithm": a}, {"wait": 2}]
warm += [{"maxLength": 20}, {"techniques": "all"}, {"grid": "weight"}, {"pixel": [10, 10]}, {"wait": 3},
         {"resize": [1280, 800]}, {"wait": 3}, {"screenshot": f"{tmp}/warm.png"}, {"grid": "unweighted"}]
ending = [{"resize": [1024, 640]}, {"loadState": f"{tmp}/good.json"}, {"wait": 20}]
warm += ending

def random_action(i):
    kinds = ["scene", "algorithm", "heuristic", "techniques", "maxLength", "seed", "exposure", "display", "pixel",
             "sample", "step", "grid", "reset", "pause", "resume", "resize", "loadState", "wait", "waitSpp",
             "screenshot", "saveState"]
    weights = [6, 10, 6, 6, 6, 4, 8, 5, 8, 5, 5, 5, 4, 3, 4, 3, 6, 6, 1, 1, 1]
    k = rng.choices(kinds, weights)[0]
    if k == "scene":
        return {"scene": rng.choice(broken_scenes if rng.random() < 0.25 else scenes)}
    if k == "algorithm": return {"algorithm": rng.choice(["pt", "lt", "bpt"])}
    if k == "heuristic": return {"heuristic": rng.choice(["balance", "power", "uniform"])}
    if k == "techniques":
        return {"techniques": rng.choice(["all", "none", "all,-s0t3", "s1,t1", "k2", "all,-t1", "bogus", "all,-x9"])}
    if k == "maxLength": return {"maxLength": rng.choice([1, 2, 3, 4, 5, 6, 8, 12, 20])}
    if k == "seed": return {"seed": rng.randrange(0, 1 << 40)}
    if k == "exposure": return {"exposure": round(rng.uniform(-12, 12), 2)}
    if k == "display": return {"display": rng.choice(["srgb", "gamma2.2", "linear", "false-colour"])}
    if k == "pixel": return {"pixel": [rng.randrange(0, 80), rng.randrange(0, 60)]}
    if k == "sample": return {"sample": rng.randrange(0, 1000)}
    if k == "step": return {"step": rng.randrange(-1, 12)}
    if k == "grid": return {"grid": rng.choice(["weighted", "unweighted", "weight"])}
    if k in ("reset", "pause", "resume"): return k
    if k == "resize": return {"resize": [rng.randrange(640, 1281), rng.randrange(400, 801)]}
    if k == "loadState":
        return {"loadState": rng.choice(broken_files) if rng.random() < 0.6 else f"{tmp}/good.json"}
    if k == "wait": return {"wait": rng.randrange(1, 4)}
    if k == "waitSpp": return {"waitSpp": rng.randrange(1, 4)}
    if k == "screenshot": return {"screenshot": f"{tmp}/shot-{i}.png"}
    return {"saveState": f"{tmp}/saved-{i}.json"}

soak = [random_action(i) for i in range(1000)]
# The end: the warm-up's configuration again, then actions whose effect the saved state must show.
tail = ending + [{"algorithm": "pt"}, {"heuristic": "balance"}, {"maxLength": 4}, {"exposure": -1.5},
                 {"display": "false-colour"}, {"pixel": [30, 12]}, {"sample": 7}, {"grid": "weight"},
                 {"saveState": f"{tmp}/final.json"}, "quit"]
json.dump(warm + soak + tail, open(f"{tmp}/actions.json", "w"), indent=0)
json.dump({"warmUp": len(warm), "soak": len(soak), "ending": len(ending), "tail": len(tail)},
          open(f"{tmp}/plan.json", "w"))
PY

start=$(date +%s)
(cd "$tmp" && timeout 600 "$PL" gui --size 64x48 --max-length 4 --threads 2 --window-size 1024x640 \
    --actions "$tmp/actions.json" --actions-report "$tmp/report.json" --actions-watchdog "$WATCHDOG" \
    >"$tmp/out.txt" 2>"$tmp/err.txt")
rc=$?
end=$(date +%s)
tail -n 3 "$tmp/out.txt"
echo "soak: exit $rc after $((end - start)) s (watchdog ${WATCHDOG} s)"
if [ "$rc" != 0 ]; then
    echo "FAIL: pathlab gui --actions exited $rc"
    tail -n 5 "$tmp/out.txt"
    cat "$tmp/err.txt"
    exit 1
fi

python3 - "$tmp" <<'PY'
import json, os, sys
tmp = sys.argv[1]
actions = json.load(open(f"{tmp}/actions.json"))
plan = json.load(open(f"{tmp}/plan.json"))
report = json.load(open(f"{tmp}/report.json"))["actions"]
fail = []
if len(report) != len(actions):
    fail.append(f"{len(report)} of {len(actions)} actions answered")
broken_words = ("broken", "truncated", "bad-scene", "not-an-object", "missing", "accessor-missing")
for a, r in zip(actions, report):
    (kind, arg), = (a.items() if isinstance(a, dict) else [(a, None)])
    refused = r["status"]
    if kind == "loadState" or (kind == "scene" and "/" in str(arg)):
        bad = any(w in os.path.basename(arg) for w in broken_words)
        name = os.path.basename(arg)
        if bad and name not in refused and not (kind == "loadState" and "bad-scene" in name):
            fail.append(f"action {r['index']} {r['action']}: not refused with its name: '{refused}'")
        if bad and kind == "loadState" and "bad-scene" in name and "no-such-scene" not in refused:
            fail.append(f"action {r['index']} {r['action']}: unknown scene not named: '{refused}'")
        if not bad and refused and not refused.startswith("warning:"):
            fail.append(f"action {r['index']} {r['action']}: refused: {refused}")
    elif kind == "techniques":
        if (arg in ("bogus", "all,-x9")) != bool(refused):
            fail.append(f"action {r['index']} {r['action']}: refused '{refused}'")
    elif kind in ("screenshot", "saveState"):
        if refused or not os.path.exists(arg):
            fail.append(f"action {r['index']} {r['action']}: not written ({refused})")
    elif kind == "pixel":
        pass  # outside the image of some scenes: refused or not, by the scene's size
    elif kind not in ("waitSpp", "scene", "maxLength", "step") and refused:
        fail.append(f"action {r['index']} {r['action']}: refused: {refused}")
final = json.load(open(f"{tmp}/final.json"))
want = [("render.algorithm", "pt"), ("render.heuristic", "balance"), ("render.maxLength", 4),
        ("display.exposure", -1.5), ("display.mode", "false-colour"), ("inspector.pixel", [30, 12]),
        ("inspector.sample", 7), ("grid.image", "weight"), ("scene", "cornell-smallvcm")]
for path, value in want:
    v = final
    for p in path.split("."):
        v = v.get(p) if isinstance(v, dict) else None
    if v != value:
        fail.append(f"final state: {path} = {v!r}, expected {value!r}")
w = plan["warmUp"] - 1
e = plan["warmUp"] + plan["soak"] + plan["ending"] - 1
warm_mb, end_mb = report[w]["residentMB"], report[e]["residentMB"]
limit = warm_mb * 1.15 + 40
peak = max(r["residentMB"] for r in report)
slowest = max(report, key=lambda r: r["ms"])
over = sum(1 for r in report if r["ms"] > 1000 and not r["action"].startswith("wait"))
print(f"soak: {len(report)} actions, median {json.load(open(f'{tmp}/report.json'))['medianMs']:.1f} ms, "
      f"slowest {slowest['ms']:.0f} ms ({slowest['action']}), {over} over 1 s (waits aside); resident after warm-up {warm_mb:.1f} MB, "
      f"at the end {end_mb:.1f} MB (limit {limit:.1f}), peak {peak:.1f} MB")
if end_mb > limit:
    fail.append(f"resident memory grew from {warm_mb:.1f} MB after the warm-up to {end_mb:.1f} MB (limit {limit:.1f})")
for f in fail[:20]:
    print("FAIL:", f)
sys.exit(1 if fail else 0)
PY
