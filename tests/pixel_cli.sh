#!/usr/bin/env bash
# `pathlab pixel`: its total is the pixel of `pathlab render --spp N` with the
# same seed and settings (bit for bit, read back from a PFM), for BPT and LT on
# cornell-smallvcm and on a caustic, and for VCM, BPM and PPM (merges included); the largest listed contribution replays
# with `pathlab inspect` (same technique, same w f/p, landing in the pixel);
# `inspect --find` finds a splat that lands in the pixel and (mN) a merge;
# bad input is one line.
set -u
PL="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check_total() {  # scene algo x y [render flags]
    local scene="$1" algo="$2" x="$3" y="$4" n=8
    shift 4
    "$PL" render --scene "$scene" --algo "$algo" --size 24x24 --seed 5 --spp $n "$@" --quiet --out "$tmp/r.pfm" || { echo "FAIL: render"; fail=1; return; }
    "$PL" pixel --scene "$scene" --algo "$algo" --size 24x24 --seed 5 --pixel "$x,$y" --samples $n "$@" --json > "$tmp/p.json" || { echo "FAIL: pixel"; fail=1; return; }
    if python3 - "$tmp/r.pfm" "$tmp/p.json" "$x" "$y" <<'PY'
import json, struct, sys
pfm, js, x, y = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
data = open(pfm, 'rb').read()
parts = data.split(b'\n', 3)
w, h = map(int, parts[1].split())
pix = parts[3]
row = h - 1 - y                      # PFM rows bottom to top
off = (row * w + x) * 12
want = struct.unpack('<3f', pix[off:off + 12])
got = [struct.unpack('<f', struct.pack('<f', v))[0] for v in json.load(open(js))['total']]
sys.exit(0 if list(want) == got and sum(want) > 0 else (print(want, got) or 1))
PY
    then echo "ok: $scene $algo pixel $x,$y total = rendered pixel"; else echo "FAIL: $scene $algo pixel $x,$y"; fail=1; fi
}
check_total cornell-smallvcm bpt 2 8
check_total cornell-smallvcm lt 2 8
check_total caustic bpt 15 13
check_total caustic lt 15 13
# Vertex merging: each iteration stores its light subpaths first, as the render does.
check_total cornell-smallvcm vcm 2 8 --radius 0.1
check_total cornell-smallvcm bpm 2 8 --radius 0.1
check_total cornell-smallvcm ppm 2 8 --radius 0.1
"$PL" pixel --scene cornell-smallvcm --algo vcm --radius 0.1 --size 24x24 --seed 5 --pixel 2,8 --samples 8 --json > "$tmp/p.json"
if python3 -c "import json,sys; d=json.load(open(sys.argv[1])); m=[t for t in d['techniques'] if t['merge'] and t['count'] > 0]; sys.exit(0 if len(m) >= 3 and all(t['s'] == -1 and t['t'] == t['k'] + 2 for t in m) else 1)" "$tmp/p.json"
then echo "ok: vcm pixel lists its merging cells"; else echo "FAIL: vcm pixel merging cells"; fail=1; fi

# The largest contribution, replayed by `pathlab inspect` at its source pixel and sample.
"$PL" pixel --scene cornell-smallvcm --size 24x24 --seed 5 --pixel 2,8 --samples 16 --json > "$tmp/p.json"
read -r s t sample sx sy < <(python3 -c "import json,sys; l=json.load(open(sys.argv[1]))['largest'][0]; print(l['s'], l['t'], l['sample'], *l['source'])" "$tmp/p.json")
"$PL" inspect --scene cornell-smallvcm --size 24x24 --seed 5 --pixel "$sx,$sy" --sample "$sample" --json > "$tmp/i.json"
if python3 - "$tmp/p.json" "$tmp/i.json" <<'PY'
import json, sys
l = json.load(open(sys.argv[1]))['largest'][0]
rec = json.load(open(sys.argv[2]))
def techniques(r):
    return r.get('techniques', [])
ok = False
for t in techniques(rec):
    st = (t.get('s'), t.get('t'))
    if st == (l['s'], l['t']) and t.get('weighted') == l['weighted'] and list(t.get('pixel', [None, None])) == [2, 8]:
        ok = True
sys.exit(0 if ok else (print(l, [t for t in techniques(rec) if (t.get('s'), t.get('t')) == (l['s'], l['t'])]) or 1))
PY
then echo "ok: the largest ($s,$t) of sample $sample of pixel $sx,$sy replays in inspect"; else echo "FAIL: replay of the largest"; fail=1; fi

# --find for a splat technique: the found sample's (s,1) lands in the pixel.
out=$("$PL" inspect --scene cornell-smallvcm --size 24x24 --seed 5 --pixel 2,8 --find 2,1)
if echo "$out" | head -1 | grep -q "(2,1) contributes to pixel 2,8 in sample" && echo "$out" | grep "s=2,t=1" | grep -q "pixel 2,8"; then
    echo "ok: inspect --find 2,1 finds a splat landing in 2,8"
else echo "FAIL: inspect --find: $out"; fail=1; fi

# --find mN: the found sample's record holds a merge of length N with a non-zero w f/p.
out=$("$PL" inspect --scene cornell-smallvcm --algo vcm --radius 0.1 --size 24x24 --seed 5 --pixel 2,8 --find m3)
sample=$(echo "$out" | head -1 | sed -n 's/^m3 contributes to pixel 2,8 in sample \([0-9]*\) of pixel 2,8:$/\1/p')
if [ -n "$sample" ] && "$PL" inspect --scene cornell-smallvcm --algo vcm --radius 0.1 --size 24x24 --seed 5 --pixel 2,8 --sample "$sample" --json |
    python3 -c "import json,sys; d=json.load(sys.stdin); sys.exit(0 if any(m['k'] == 3 and sum(m['weighted']) > 0 for m in d['merges']) else 1)"
then echo "ok: inspect --find m3 finds a sample with a merge of length 3 (sample $sample)"
else echo "FAIL: inspect --find m3: $out" | head -3; fail=1; fi

# Bad input: one line, non-zero exit.
bad() {
    local pattern="$1"; shift
    local err rc; err=$("$PL" "$@" 2>&1 >/dev/null); rc=$?
    if [ "$rc" -ne 0 ] && [ "$(printf '%s' "$err" | grep -c '')" -eq 1 ] && printf '%s' "$err" | grep -q -- "$pattern"; then
        echo "ok: pathlab $* -> $rc: $err"
    else echo "FAIL: pathlab $* -> rc=$rc: $err"; fail=1; fi
}
bad "outside" pixel --scene cornell-smallvcm --size 24x24 --pixel 24,3 --samples 4
bad "outside" pixel --scene cornell-smallvcm --size 24x24 --pixel 20,3 --region 5x1 --samples 4
bad "samples" pixel --scene cornell-smallvcm --size 24x24 --pixel 2,3 --samples 0
bad "samples" pixel --scene cornell-smallvcm --size 24x24 --pixel 2,3 --samples -5
bad "pixel" pixel --scene cornell-smallvcm --pixel nope
bad "find" inspect --scene cornell-smallvcm --pixel 1,1 --find x
exit $fail
