#!/usr/bin/env bash
# Fuzzes the glTF loader (libFuzzer + ASan + UBSan, clang-14) for a bounded
# time: scripts/fuzz.sh [SECONDS] (default 60), then the tour reader for
# PATHLAB_FUZZ_TOUR_SECONDS (default 20; seeds: assets/tours). Seeds: the malformed corpus
# (tests/gltf_corpus) and the classroom scenes. Builds into build-fuzz/
# (override with PATHLAB_FUZZ_BUILD). A crash leaves crash-* in that
# directory and exits non-zero; reproduce with: build-fuzz/scenes/fuzz_gltf_loader FILE
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
build="${PATHLAB_FUZZ_BUILD:-build-fuzz}"
bash scripts/install-deps.sh
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DPATHLAB_FUZZ=ON -DPATHLAB_GUI=OFF -DPATHLAB_TESTS=OFF -DPATHLAB_BENCH=OFF >/dev/null
cmake --build "$build" --target fuzz_gltf_loader fuzz_tour_parser
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/corpus"
cp tests/gltf_corpus/*.gltf tests/gltf_corpus/*.glb assets/scenes/*.gltf "$work/corpus/"
mkdir -p "$work/tours"
cp assets/tours/*.json "$work/tours/"
cd "$build"
./scenes/fuzz_gltf_loader -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=262144 \
  -print_final_stats=1 "$work/corpus"
./app/fuzz_tour_parser -max_total_time="${PATHLAB_FUZZ_TOUR_SECONDS:-20}" -timeout=10 -rss_limit_mb=2048 \
  -max_len=65536 -print_final_stats=1 "$work/tours"
