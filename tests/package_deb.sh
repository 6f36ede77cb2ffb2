#!/usr/bin/env bash
# CPack builds a .deb whose Depends line names the Debian package of every
# shared library pathlab links directly (dpkg -S on each NEEDED library),
# and whose files are the installed tree under /usr.
# Usage: package_deb.sh BUILD_DIR PATHLAB
set -u
build="$1" pl="$2"
fail=0
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cpack --config "$build/CPackConfig.cmake" -G DEB -B "$out" >"$out/cpack.log" 2>&1 || { cat "$out/cpack.log"; exit 1; }
deb=$(ls "$out"/*.deb | head -1)
[ -f "$deb" ] || { echo "FAIL: no .deb"; exit 1; }
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
contents=$(dpkg-deb -c "$deb")
for f in ./usr/bin/pathlab ./usr/share/pathlab/assets/scenes/cornell.gltf ./usr/share/pathlab/assets/scenes/stress/corner.gltf \
         ./usr/share/doc/pathlab/README.md; do
    printf '%s\n' "$contents" | grep -q " $f\$" || { echo "FAIL: $f not in the package"; fail=1; }
done
# The package of each library pathlab needs, as dpkg knows it.
for lib in $(objdump -p "$pl" | awk '$1 == "NEEDED" {print $2}'); do
    path=$(ldd "$pl" | awk -v l="$lib" '$1 == l {print $3}')
    pkg=""
    for p in "$path" "$(realpath "$path")" "${path#/usr}" "/usr$path"; do
        pkg=$(dpkg -S "$p" 2>/dev/null | head -1 | cut -d: -f1) && [ -n "$pkg" ] && break
    done
    if [ -z "$pkg" ]; then echo "FAIL: no Debian package ships $lib ($path)"; fail=1; continue; fi
    if printf '%s\n' "$depends" | tr ',' '\n' | grep -q "^ *$pkg\( \|$\)"; then
        echo "ok: $lib -> $pkg"
    else
        echo "FAIL: $lib is in $pkg, which Depends does not name"; fail=1
    fi
done
# Libraries opened at run time (dlopen): named by hand in cmake/install.cmake.
for pkg in libgl1 libegl1; do
    printf '%s\n' "$depends" | tr ',' '\n' | grep -q "^ *$pkg\( \|$\)" || { echo "FAIL: Depends lacks $pkg (dlopen)"; fail=1; }
done
dpkg-deb -f "$deb" Recommends | grep -q libosmesa6 || { echo "FAIL: Recommends lacks libosmesa6"; fail=1; }
exit $fail
