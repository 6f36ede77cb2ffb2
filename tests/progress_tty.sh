#!/usr/bin/env bash
# Long commands draw a progress line (what, elapsed, remaining) when stderr is
# a terminal (here a pseudo-terminal from script(1)), and nothing but the
# result lines when it is not.
set -u
PL="$(realpath "$1")"
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
on_tty() {  # on_tty NAME PATTERN -- ARGS...: the terminal shows PATTERN, elapsed and remaining
    local name="$1" pattern="$2"; shift 3
    script -qec "$(printf '%q ' "$PL" "$@")" /dev/null >"$name.tty" 2>&1 </dev/null
    if grep -q -- "$pattern" "$name.tty" && grep -q "elapsed" "$name.tty" && grep -q "remaining" "$name.tty"; then
        echo "ok: $name on a terminal shows its progress"
    else
        echo "FAIL: $name on a terminal: no progress line with '$pattern'"; cat -v "$name.tty"; fail=1
    fi
    "$PL" "$@" >"$name.out" 2>"$name.err"
    if grep -q $'\r' "$name.err" "$name.out" || grep -q "elapsed .* remaining" "$name.err" "$name.out"; then
        echo "FAIL: $name not on a terminal printed progress:"; cat "$name.err"; fail=1
    else
        echo "ok: $name not on a terminal: result lines only"
    fi
}
on_tty render "render 1/40 spp" -- render --scene furnace --size 16x16 --spp 40 --out r.pfm
on_tty reference "reference 1 spp" -- reference --scene cornell-smallvcm-diffuse --size 16x16 --spp 20 --out ref.exr
on_tty converge "converge pt (1/2) run 1/1" -- converge --scene furnace --size 16x16 --algos pt,bpt --spp 16 --runs 1 --out conv
on_tty stress "stress corner: " -- stress --only corner
# --quiet: nothing on a terminal either.
script -qec "$(printf '%q ' "$PL" render --scene furnace --size 16x16 --spp 40 --quiet)" /dev/null >quiet.tty 2>&1 </dev/null
if grep -q "remaining" quiet.tty; then echo "FAIL: --quiet drew a progress line"; fail=1; else echo "ok: --quiet"; fi
exit $fail
