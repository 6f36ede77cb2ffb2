#!/usr/bin/env bash
# The README's test command: build, run every test through ctest, then run the
# renderer and loader tests again in an ASan + UBSan build, the render session
# and the window in a ThreadSanitizer build, and the fuzzers for a bounded time.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
(cd build && ctest --output-on-failure -j"$(nproc)")

# Sanitizer build (clang, ASan + UBSan), shared with the fuzz phase below:
# only the tests below and, later, the fuzzers.
SAN_TESTS="test_error_curve test_mis test_furnace test_agreement test_point_plane test_replay test_techniques test_chi2_bsdf test_chi2_lights test_gltf_corpus test_gltf_loader test_huge_page_allocator"
targets=()
for t in $SAN_TESTS; do [ -f "tests/$t.cpp" ] && targets+=("$t"); done
bash scripts/sanitizer_build.sh build-asan "${targets[@]}"
labels=$(IFS='|'; echo "${targets[*]}")
(cd build-asan && ASAN_OPTIONS=detect_leaks=1 ctest --output-on-failure -j"$(nproc)" -L "^(${labels})\$")

echo "test.sh: build, ctest and the sanitizer phase took $SECONDS s so far"

# ThreadSanitizer build: the render session's tests (its render thread, the
# commands and snapshots the GUI exchanges with it, TBB inside). TBB's
# scheduler is not instrumented: tests/tsan.supp says which reports are false and why.
phase=$SECONDS
cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPATHLAB_TSAN=ON -DPATHLAB_BENCH=OFF >/dev/null
cmake --build build-tsan -j"$(nproc)" --target test_viz_render_session
(cd build-tsan && TSAN_OPTIONS="halt_on_error=1 history_size=7 suppressions=$PWD/../tests/tsan.supp" \
    ctest --output-on-failure -j"$(nproc)" -L '^test_viz_render_session$')
echo "test.sh: the ThreadSanitizer phase took $((SECONDS - phase)) s"

# The glTF loader, the GUI's state-file parser and the tour reader under
# libFuzzer for a bounded time (clang, ASan + UBSan).
phase=$SECONDS
PATHLAB_FUZZ_BUILD=build-asan bash scripts/fuzz.sh 60 30 2>&1 | tail -n 30
echo "test.sh: the fuzz phase took $((SECONDS - phase)) s; all of test.sh $SECONDS s"
