#!/usr/bin/env bash
# The Pixel window's "go to brightest": the path inspector then shows the
# sample that made the largest contribution landing in the pixel, the very
# panel one gets by inspecting that source pixel and sample index (as
# `pathlab pixel --json` lists it) directly.
set -u
PL="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
common=(--scene cornell-smallvcm --size 24x24 --seed 5 --spp 1 --panel inspector --quiet)
"$PL" screenshot "${common[@]}" --pixel 2,8 --go-to-brightest 16 --out "$tmp/brightest.png" || exit 1
"$PL" pixel --scene cornell-smallvcm --size 24x24 --seed 5 --pixel 2,8 --samples 16 --json > "$tmp/p.json" || exit 1
read -r sample sx sy < <(python3 -c "import json,sys; l=json.load(open(sys.argv[1]))['largest'][0]; print(l['sample'], *l['source'])" "$tmp/p.json")
"$PL" screenshot "${common[@]}" --pixel "$sx,$sy" --sample "$sample" --out "$tmp/direct.png" || exit 1
if cmp -s "$tmp/brightest.png" "$tmp/direct.png"; then
    echo "ok: go to brightest = inspect sample $sample of pixel $sx,$sy"
else
    echo "FAIL: go to brightest differs from inspecting sample $sample of pixel $sx,$sy"; exit 1
fi
