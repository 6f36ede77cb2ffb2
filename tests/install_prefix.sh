#!/usr/bin/env bash
# `cmake --install` into a temporary prefix, then the installed pathlab, run
# from another directory with no PATHLAB_ASSETS, finds its assets through the
# prefix and renders a classroom scene; the docs and the stress scenes are there.
# Usage: install_prefix.sh BUILD_DIR SOURCE_DIR
set -u
build="$1" src="$2"
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }
prefix=$(mktemp -d) elsewhere=$(mktemp -d)
trap 'rm -rf "$prefix" "$elsewhere"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null || { echo "FAIL: cmake --install"; exit 1; }
pl="$prefix/bin/pathlab"
check "installed the program" '[ -x "$pl" ]'
for f in $(cd "$src/assets" && find . -type f); do
    [ -f "$prefix/share/pathlab/assets/$f" ] || { echo "FAIL: assets/$f not installed"; fail=1; }
done
check "installed the stress scenes" '[ -f "$prefix/share/pathlab/assets/scenes/stress/corner.gltf" ]'
check "installed the docs" '[ -f "$prefix/share/doc/pathlab/README.md" ] && [ -f "$prefix/share/doc/pathlab/docs/code-tour.md" ]'
cd "$elsewhere"
listing=$(env -u PATHLAB_ASSETS "$pl" scenes)
check "scenes lists the installed classroom scenes" \
    'printf "%s\n" "$listing" | grep -qx "(classroom scenes from $prefix/share/pathlab/assets/scenes)"'
check "scenes lists veach-mis" 'printf "%s\n" "$listing" | grep -q "^veach-mis "'
env -u PATHLAB_ASSETS "$pl" render --scene veach-mis --spp 2 --size 40x30 --out veach.pfm --quiet
check "renders a classroom scene from another directory" '[ -s veach.pfm ]'
env -u PATHLAB_ASSETS "$pl" stress --list >stress.txt
check "the stress suite finds its scenes" 'grep -q corner stress.txt'
exit $fail
