#!/usr/bin/env bash
# Installs missing Debian packages and builds PathLab (Release) into build/,
# renderer/ compiled with the profile of a short training render
# (scripts/profile_training.sh; PATHLAB_PGO=0 builds without it), for
# x86-64-v3 where this machine runs it (PATHLAB_X86_64_V3=OFF: for any x86-64;
# cmake/x86_64_v3.cmake).
set -euo pipefail
cd -P "$(dirname "$0")/.."
bash scripts/install-deps.sh
# x86-64-v3: the environment's choice, else the one build/ was configured with, else AUTO;
# the profile's training build gets the same, so that it trains the same code.
cached=$(sed -n 's/^PATHLAB_X86_64_V3:STRING=//p' build/CMakeCache.txt 2>/dev/null || true)
export PATHLAB_X86_64_V3=${PATHLAB_X86_64_V3:-${cached:-AUTO}}
profile=(-DPATHLAB_PROFILE=off)
if [ "${PATHLAB_PGO:-1}" != 0 ]; then
  bash scripts/profile_training.sh build-profile
  profile=(-DPATHLAB_PROFILE=use -DPATHLAB_PROFILE_DIR="$(pwd -P)/build-profile/gcda")
fi
mkdir -p build
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "${profile[@]}" \
  -DPATHLAB_X86_64_V3="$PATHLAB_X86_64_V3" >build/configure.log
sed -n 's/^-- \(renderer\/ for .*\)/pathlab: \1/p' build/configure.log
cmake --build build -j"$(nproc)"
