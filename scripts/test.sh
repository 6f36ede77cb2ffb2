#!/usr/bin/env bash
# The README's test command: build, run every test through ctest, then run the
# renderer and loader tests again in an ASan + UBSan build.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
(cd build && ctest --output-on-failure -j"$(nproc)")

# Sanitizer build: no GUI, no benchmarks, only the tests below.
SAN_TESTS="test_error_curve test_mis test_furnace test_agreement test_point_plane test_replay test_techniques test_chi2_bsdf test_chi2_lights test_gltf_corpus test_gltf_loader"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPATHLAB_SANITIZE=ON -DPATHLAB_GUI=OFF -DPATHLAB_BENCH=OFF >/dev/null
targets=()
for t in $SAN_TESTS; do [ -f "tests/$t.cpp" ] && targets+=("$t"); done
cmake --build build-asan -j"$(nproc)" --target "${targets[@]}"
labels=$(IFS='|'; echo "${targets[*]}")
(cd build-asan && ASAN_OPTIONS=detect_leaks=1 ctest --output-on-failure -j"$(nproc)" -L "^(${labels})\$")

# The glTF loader under libFuzzer for a bounded time (clang, ASan + UBSan).
bash scripts/fuzz.sh 60 2>&1 | tail -n 15
