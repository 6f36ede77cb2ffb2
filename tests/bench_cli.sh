#!/usr/bin/env bash
# pathlab-bench's bad input gets one line on stderr and exit code 2, before any run.
set -u
BENCH="$1"
fail=0
expect() {  # expect CODE PATTERN -- args...
    local code="$1" pattern="$2"; shift 3
    local err rc
    err=$("$BENCH" "$@" 2>&1 >/dev/null); rc=$?
    local lines; lines=$(printf '%s' "$err" | grep -c '')
    if [ "$rc" != "$code" ] || ! printf '%s' "$err" | grep -q -- "$pattern" || [ "$lines" -gt 1 ]; then
        echo "FAIL: pathlab-bench $* -> rc=$rc (want $code), stderr: $err"; fail=1
    else
        echo "ok: pathlab-bench $* -> $rc: $err"
    fi
}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
touch "$tmp/not-executable"
expect 2 "\-\-smallvcm /nonexistent: no such file" -- --smallvcm /nonexistent
expect 2 "not-executable: not an executable file" -- --smallvcm "$tmp/not-executable"
expect 2 "\-\-smallvcm $tmp: not an executable file" -- --smallvcm "$tmp"
expect 2 "\-\-runs 0: must be 1 to 1000" -- --runs 0
expect 2 "\-\-runs -3: must be 1 to 1000" -- --runs -3
expect 2 "\-\-runs = abc" -- --runs abc
expect 2 "\-\-spp 0" -- --spp 0
expect 2 "\-\-threads -1: must be 0 (all CPUs) to 1024" -- --threads -1
expect 2 "\-\-threads 5000: must be 0 (all CPUs) to 1024" -- --threads 5000
expect 2 "\-\-threads 1000: this process may run on only" -- --threads 1000
expect 2 "give --smallvcm PATH" -- --equal-time 5
expect 2 "missing.exr" -- --smallvcm /bin/true --equal-time 1 --reference "$tmp/missing.exr"
expect 2 "\-\-sampler: halton not in" -- --sampler halton
expect 2 "\-\-reference-algorithm: foo not in" -- --reference-algorithm foo
expect 2 "\-\-compare needs \-\-reference FILE" -- --compare "$tmp/a.pfm"
{ printf 'PF\n512 512\n-1\n'; head -c $((512 * 512 * 12)) /dev/zero; } >"$tmp/ref.pfm"
{ printf 'PF\n4 4\n-1\n'; head -c $((4 * 4 * 12)) /dev/zero; } >"$tmp/small.pfm"
expect 2 "missing.pfm: no such file" -- --reference "$tmp/ref.pfm" --compare "$tmp/missing.pfm"
expect 2 "small.pfm: not the size of the reference" -- --reference "$tmp/ref.pfm" --compare "$tmp/small.pfm"
expect 2 "\-\-compare renders nothing" -- --reference "$tmp/ref.pfm" --compare "$tmp/ref.pfm" --equal-time 5
touch "$tmp/a-file"
expect 2 "\-\-images $tmp/a-file/x: cannot create the directory" -- --smallvcm /bin/true --equal-time 1 --images "$tmp/a-file/x"
exit $fail
