#!/usr/bin/env bash
# Configures and builds the clang ASan + UBSan build that the sanitizer tests
# and the fuzzers share (scripts/test.sh, scripts/fuzz.sh), so that the
# libraries are compiled once for both:
#   scripts/sanitizer_build.sh DIR TARGET...
# The libraries under fuzzing (scenes/, the state and tour readers) also carry
# libFuzzer's coverage instrumentation; ASan's runtime serves it in the tests.
set -euo pipefail
cd "$(dirname "$0")/.."
build="$1"
shift
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DPATHLAB_SANITIZE=ON -DPATHLAB_FUZZ=ON -DPATHLAB_GUI=ON -DPATHLAB_BENCH=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target "$@"
