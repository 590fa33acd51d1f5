#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Peak memory of msum against CGAL 5.5 on the same pairs: whole-process peak RSS (/usr/bin/time
# -f %M) of `msum sum A B -o /dev/null --no-summary` (auto) and of `msum_experiments_cgal A B
# METHOD 1` (bench/experiments/cgal_time.cpp: one minkowski_sum_2 call after reading the files
# with msum's readers) for each of CGAL's methods. Prints a markdown table and a summary line:
# on how many pairs msum is at or below CGAL's least-memory method, and the largest excess.
#
# Usage: python3 bench/peak_memory_vs_cgal.py MSUM CGAL_TOOL PAIRS_FILE [--methods M,M,...] [--timeout S]
# PAIRS_FILE: lines "name A B" (bench/auto_corpus.py --pairs-out writes them).
import argparse
import subprocess
import sys

DEFAULT_METHODS = "cgal-reduced-convolution,cgal-full-convolution,cgal-triangulation,cgal-hertel-mehlhorn"


def peak_kb(cmd, timeout):
    """Peak RSS in KB of one run, or None when it fails or runs past the timeout."""
    try:
        r = subprocess.run(["/usr/bin/time", "-f", "%M"] + cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None
    if r.returncode != 0:
        return None
    return int(r.stderr.strip().splitlines()[-1])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("msum")
    ap.add_argument("cgal")
    ap.add_argument("pairs")
    ap.add_argument("--methods", default=DEFAULT_METHODS)
    ap.add_argument("--timeout", type=float, default=60)
    args = ap.parse_args()
    methods = args.methods.split(",")
    print("| pair | msum auto | " + " | ".join(m.replace("cgal-", "") for m in methods) + " | msum / least CGAL |")
    print("| --- | ---: | " + " | ".join("---:" for _ in methods) + " | ---: |")
    at_or_below, compared, worst = 0, 0, (0.0, "")
    for line in open(args.pairs):
        if not line.strip():
            continue
        name, a, b = line.split()
        mine = peak_kb([args.msum, "sum", a, b, "-o", "/dev/null", "--no-summary"], args.timeout)
        theirs = [peak_kb([args.cgal, a, b, m, "1"], args.timeout) for m in methods]
        done = [t for t in theirs if t is not None]
        ratio = mine / min(done) if mine and done else None
        if ratio is not None:
            compared += 1
            at_or_below += ratio <= 1
            worst = max(worst, (ratio, name))
        cells = [str(t) if t is not None else "—" for t in theirs]
        print(f"| {name} | {mine if mine is not None else '—'} | " + " | ".join(cells) +
              f" | {f'{ratio:.2f}' if ratio is not None else '—'} |", flush=True)
    print(f"\nmsum at or below CGAL's least-memory method on {at_or_below} of {compared} pairs; "
          f"largest msum / least CGAL {worst[0]:.2f} ({worst[1]}).")
    return 0


if __name__ == "__main__":
    sys.exit(main())
