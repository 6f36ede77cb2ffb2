#!/usr/bin/env python3
"""Times two commands in turn, N pairs (A, B, A, B, ...), and prints the median
wall time of each with [min-max] and the median of the per-pair ratios A/B.
Alternating the runs puts both under the same load on a shared machine.

    python3 bench/alternate_runs.py 6 "build/pathlab render --spp 8" "build-nopgo/pathlab render --spp 8"
"""
import shlex
import statistics
import subprocess
import sys
import time


def wall_seconds(command):
    start = time.perf_counter()
    result = subprocess.run(shlex.split(command), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    seconds = time.perf_counter() - start
    if result.returncode != 0:
        sys.exit(f"alternate_runs: '{command}' failed (exit {result.returncode}): {result.stderr.strip()[-300:]}")
    return seconds


def summary(values):
    return f"{statistics.median(values):.3f} [{min(values):.3f}-{max(values):.3f}]"


def main():
    if len(sys.argv) != 4 or not sys.argv[1].isdigit() or int(sys.argv[1]) < 1:
        sys.exit("usage: alternate_runs.py N 'COMMAND A' 'COMMAND B' (N >= 1 pairs)")
    pairs, a, b = int(sys.argv[1]), sys.argv[2], sys.argv[3]
    ta, tb = [], []
    for _ in range(pairs):
        ta.append(wall_seconds(a))
        tb.append(wall_seconds(b))
    print(f"A: {a}\n   wall s {summary(ta)}")
    print(f"B: {b}\n   wall s {summary(tb)}")
    print(f"A/B wall, median of {pairs} pairs: {summary([x / y for x, y in zip(ta, tb)])}")


if __name__ == "__main__":
    main()
