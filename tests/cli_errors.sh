#!/usr/bin/env bash
# Bad input gets one line on stderr and exit code 2, never a crash.
set -u
PL="$1"
fail=0
expect() {  # expect CODE PATTERN -- args...
    local code="$1" pattern="$2"; shift 3
    local err rc
    err=$("$PL" "$@" 2>&1 >/dev/null); rc=$?
    local lines; lines=$(printf '%s' "$err" | grep -c '')
    if [ "$rc" != "$code" ] || ! printf '%s' "$err" | grep -q -- "$pattern" || [ "$lines" -gt 1 ]; then
        echo "FAIL: pathlab $* -> rc=$rc (want $code), stderr: $err"; fail=1
    else
        echo "ok: pathlab $* -> $rc: $err"
    fi
}
tmp=$(mktemp -d)
expect 2 "unknown scene" -- render --scene no-such-scene --spp 1
expect 2 "algo" -- render --algo foo
expect 2 "mis" -- render --mis nope
expect 2 "\-\-stats: expected a file name, got .\-\-quiet." -- render --scene cornell --spp 1 --stats --quiet
expect 2 "\-\-out: expected a file name, got .\-x." -- screenshot --scene cornell --out -x
expect 2 "size" -- render --size 12by3
expect 2 "technique" -- render --techniques s0x --scene furnace
# Merge masks: lengths 2 .. K, a number after m.
expect 2 "bad technique 'm0': merges have lengths m2 .. m5" -- render --algo vcm --max-length 5 --techniques all,m0 --scene furnace --spp 1
expect 2 "bad technique 'm99': merges have lengths" -- render --algo vcm --techniques m99 --scene furnace --spp 1
expect 2 "bad technique 'mx': expected a number" -- render --algo vcm --techniques mx --scene furnace --spp 1
expect 2 "bad technique '-m1'" -- inspect --algo vcm --techniques=-m1 --scene furnace --pixel 1,1
expect 2 "spp" -- render --spp -3
expect 2 "cannot write" -- render --scene furnace --spp 1 --out /nonexistent-dir/x.exr
expect 2 "unknown image format" -- render --scene furnace --spp 1 --out "$tmp/x.bmp"
expect 2 "albedo" -- render --scene "furnace:albedo=2" --spp 1
expect 2 "unknown parameter" -- render --scene "furnace:colour=2" --spp 1
expect 2 "outside" -- inspect --scene furnace --pixel 999,0
expect 2 "path expression \"L S+ (D E\": '(' is never closed at position 6" -- render --scene furnace --spp 1 --paths "L S+ (D E"
expect 2 "unknown symbol 'X'" -- inspect --scene furnace --pixel 1,1 --paths "L X E"
expect 2 "pixel" -- inspect --scene furnace --pixel abc
# A state file with a number JSON cannot hold (found by the state-file fuzzer).
if "$PL" screenshot --help >/dev/null 2>&1; then
    states="$(cd "$(dirname "$0")" && pwd)/state_corpus"
    expect 2 "number-overflow.json: not valid JSON (number overflow parsing" -- screenshot --state "$states/number-overflow.json" --out "$tmp/x.png"
fi
# glTF files: each error names the file, on one line.
corpus="$(cd "$(dirname "$0")" && pwd)/gltf_corpus"
expect 2 "missing.gltf: no such file" -- render --scene "$tmp/missing.gltf" --spp 1
expect 2 "broken-json.gltf: invalid JSON" -- render --scene "$corpus/broken-json.gltf" --spp 1
expect 2 "index-out-of-range.gltf: mesh 0 primitive 0: index 7" -- render --scene "$corpus/index-out-of-range.gltf" --spp 1
expect 2 "missing-buffer.gltf: File not found" -- render --scene "$corpus/missing-buffer.gltf" --spp 1
expect 2 "no-light.gltf: the scene has no light" -- render --scene "$corpus/no-light.gltf" --spp 1 --no-default-light
expect 2 "no-light.gltf: the scene has no light" -- inspect --scene "$corpus/no-light.gltf" --pixel 0,0 --no-default-light
expect 2 "no-light.gltf: the scene has no light" -- inspect --scene "$corpus/no-light.gltf" --pixel 0,0 --find 1,2 --no-default-light
expect 2 "no camera named 'nope'" -- render --scene cornell --camera nope --spp 1
expect 2 "applies to glTF scenes only" -- render --scene furnace --camera x --spp 1
# Error against time and the stress suite.
expect 2 "has no closed form" -- converge --scene cornell-smallvcm-diffuse --time 1 --out "$tmp/c"
expect 2 "is not pt, lt, bpt, ppm, bpm or vcm" -- converge --scene furnace --algos pt,foo --time 1 --out "$tmp/c"
expect 2 "unknown option 'fancy'" -- converge --scene furnace --algos bpt:fancy --time 1 --out "$tmp/c"
expect 2 "give --time" -- converge --scene furnace --out "$tmp/c"
expect 2 "missing.exr: no such file" -- converge --scene furnace --reference "$tmp/missing.exr" --time 1 --out "$tmp/c"
expect 2 "must be an .exr file" -- reference --scene furnace --time 1 --out "$tmp/r.png"
expect 2 "unknown stress case 'nope'" -- stress --only nope
rm -rf "$tmp"
exit $fail
