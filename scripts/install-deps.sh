#!/usr/bin/env bash
# Installs the Debian packages PathLab needs, only those that are missing.
set -euo pipefail
PKGS=(
  build-essential cmake ninja-build pkg-config git
  libembree-dev libtbb-dev libglm-dev
  libtinygltf-dev nlohmann-json3-dev libtinyexr-dev libstb-dev libnanoflann-dev
  libcli11-dev libgtest-dev libbenchmark-dev
  libglfw3-dev libimgui-dev libepoxy-dev libgl-dev libegl-dev libegl1-mesa-dev
  libosmesa6-dev libgl1-mesa-dri libgbm-dev xvfb xauth xdotool
  fonts-dejavu-core libfontconfig-dev
  clang-14 libclang-rt-14-dev clang-format python3
  file  # cpack -G DEB finds the ELF files to run dpkg-shlibdeps on with it
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then exit 0; fi
echo "pathlab: installing Debian packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
