#!/usr/bin/env bash
# Profile-guided optimisation, first step (scripts/build.sh calls it): builds an
# instrumented `pathlab` in DIR (default build-profile) and renders the training
# set with it. The renderer's branch and call counts go to DIR/gcda, which the
# Release build in build/ reads (-DPATHLAB_PROFILE=use). It trains again only
# when the instrumented renderer library or this script changed.
set -euo pipefail
script=$(realpath "$0")
cd -P "$(dirname "$0")/.."
dir=${1:-build-profile}
mkdir -p "$dir"
dir=$(cd -P "$dir" && pwd -P)
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPATHLAB_GUI=OFF -DPATHLAB_TESTS=OFF \
    -DPATHLAB_BENCH=OFF -DPATHLAB_PROFILE=generate -DPATHLAB_PROFILE_DIR="$dir/gcda" \
    -DPATHLAB_X86_64_V3="${PATHLAB_X86_64_V3:-AUTO}" >/dev/null
cmake --build "$dir" -j"$(nproc)" --target pathlab
stamp=$dir/trained
profiles="$dir/gcda/renderer#CMakeFiles#pathlab_renderer.dir#"
if [ -f "$stamp" ] && [ -f "${profiles}bpt.cpp.gcda" ] && [ "$stamp" -nt "$dir/renderer/libpathlab_renderer.a" ] &&
    [ "$stamp" -nt "$script" ]; then exit 0; fi
rm -f "$stamp"
rm -rf "$dir/gcda-previous"
if [ -d "$dir/gcda" ]; then mv "$dir/gcda" "$dir/gcda-previous"; fi
mkdir -p "$dir/gcda" "$dir/training"
# What the GUI and the benchmarks run most: BPT, PT, light tracing and VCM on the
# default scene (diffuse, mirror, glass), a glossy scene, technique images, Sobol,
# and BPT and PT on the benchmark's scene (glossy floor, mirror sphere);
# one thread, so that the counts are the same every time.
log=$dir/training/log.txt
: >"$log"
train() {
  "$dir/pathlab" render --quiet --threads 1 --size 192x192 --out "$dir/training/image.pfm" "$@" 2>>"$log" ||
    { cat "$log" >&2; echo "pathlab: the profile training run failed: render $* (PATHLAB_PGO=0 builds without a profile)" >&2; exit 1; }
}
train --algo bpt --rr --spp 4
train --algo bpt --spp 2
train --algo bpt --rr --spp 2 --technique-images "$dir/training"
train --algo bpt --rr --spp 2 --sampler sobol
train --algo pt --rr --spp 16
train --scene cornell-smallvcm --algo bpt --rr --spp 4
train --scene cornell-smallvcm --algo pt --rr --spp 16
train --algo lt --rr --spp 4
train --algo vcm --rr --spp 2
train --scene assets/scenes/veach-mis.gltf --algo bpt --rr --spp 4
n=$(find "$dir/gcda" -path "${profiles}*.gcda" | wc -l)
if [ "$n" -lt 20 ]; then echo "pathlab: the training wrote only $n renderer profiles to $dir/gcda" >&2; exit 1; fi
# Counts that did not change keep their file's time: build/ recompiles only the
# sources whose counts changed (each renderer object depends on its profile file).
for f in "$dir"/gcda/*.gcda; do
  old=$dir/gcda-previous/${f##*/}
  if [ -f "$old" ] && cmp -s "$f" "$old"; then touch -r "$old" "$f"; fi
done
rm -rf "$dir/gcda-previous"
touch "$stamp"
echo "pathlab: renderer profile trained ($dir/gcda)"
