#!/usr/bin/env bash
# Fuzzes the glTF loader, the GUI's state-file parser and the tour reader
# (libFuzzer + ASan + UBSan, clang-14) for a bounded time each:
# scripts/fuzz.sh [SECONDS] [STATE_SECONDS] (default 60 and 30), the tour
# reader for PATHLAB_FUZZ_TOUR_SECONDS (default 20). Seeds: the malformed glTF
# corpus (tests/gltf_corpus) and the classroom scenes; the state files in
# tests/state_corpus; the built-in tours (assets/tours). Builds into
# build-fuzz/ (override with PATHLAB_FUZZ_BUILD: scripts/test.sh passes its
# sanitizer build, scripts/sanitizer_build.sh). A crash leaves crash-* in
# that directory and exits non-zero; reproduce with:
# build-fuzz/scenes/fuzz_gltf_loader FILE (or build-fuzz/app/fuzz_gui_state,
# build-fuzz/app/fuzz_tour_parser).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
state_seconds="${2:-30}"
build="${PATHLAB_FUZZ_BUILD:-build-fuzz}"
bash scripts/install-deps.sh
bash scripts/sanitizer_build.sh "$build" fuzz_gltf_loader fuzz_gui_state fuzz_tour_parser
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/corpus" "$work/state-corpus"
cp tests/gltf_corpus/*.gltf tests/gltf_corpus/*.glb assets/scenes/*.gltf "$work/corpus/"
cp tests/state_corpus/*.json "$work/state-corpus/"
mkdir -p "$work/tours"
cp assets/tours/*.json "$work/tours/"
cd "$build"
./scenes/fuzz_gltf_loader -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=262144 \
  -print_final_stats=1 "$work/corpus"
./app/fuzz_gui_state -max_total_time="$state_seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
  -print_final_stats=1 "$work/state-corpus"
./app/fuzz_tour_parser -max_total_time="${PATHLAB_FUZZ_TOUR_SECONDS:-20}" -timeout=10 -rss_limit_mb=2048 \
  -max_len=65536 -print_final_stats=1 "$work/tours"
