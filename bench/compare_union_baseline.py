#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# The union stage of two msum builds side by side: `msum bench` of each, interleaved, on the same pairs.
#
# Usage: compare_union_baseline.py OLD_MSUM NEW_MSUM [--rounds R] [--union dc|arrangement|incremental]
#        [--decomposition NAME] [PAIR ...]
# A PAIR is "A B" (two file specs separated by a space); by default CGAL's bench pairs and a few
# seeded-family files from tests/data. Each round runs OLD then NEW (`--repeat 3`, the median of
# which each reports), alternating which goes first, so machine noise falls on both alike. Prints
# a markdown table of median ms_union per pair and OLD / NEW (> 1: NEW faster), then the median
# of the ratios. Both must report the same exact area, or the row says so.
import argparse
import json
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "tests", "data")


def default_pairs():
    bench = os.path.join(DATA, "cgal", "bench")
    pairs = [(f"{bench}/{n}.dat:1", f"{bench}/{n}.dat:2") for n in ("chain", "comb", "fork", "knife", "random", "random2")]
    star = os.path.join(HERE, "..", "examples", "star.dat")
    knife = os.path.join(HERE, "..", "examples", "knife.dat")
    if os.path.exists(star) and os.path.exists(knife):
        pairs.append((knife, star))
        pairs.append((star, star))
    isr = os.path.join(DATA, "countries", "ISR.geojson")
    if os.path.exists(isr) and os.path.exists(star):
        pairs.append((isr, star))
    return pairs


def run(msum, a, b, args):
    cmd = [msum, "bench", a, b, "--repeat", "3", "--union", args.union]
    if args.decomposition:
        cmd += ["--decomposition", args.decomposition]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    j = json.loads(out)
    return j["ms_union"], j["area"]


def peak_kb(msum, a, b, args):
    cmd = ["/usr/bin/time", "-f", "%M", msum, "bench", a, b, "--repeat", "1", "--union", args.union]
    if args.decomposition:
        cmd += ["--decomposition", args.decomposition]
    err = subprocess.run(cmd, capture_output=True, text=True, check=True).stderr
    return int(err.strip().splitlines()[-1])


def main():
    p = argparse.ArgumentParser()
    p.add_argument("old")
    p.add_argument("new")
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--union", default="divide-conquer")
    p.add_argument("--decomposition", default="")
    p.add_argument("--memory", action="store_true")
    p.add_argument("pairs", nargs="*")
    args = p.parse_args()
    pairs = [tuple(s.split(" ", 1)) for s in args.pairs] if args.pairs else default_pairs()
    mem_head = " old peak KB | new peak KB |" if args.memory else ""
    print(f"| pair | old ms_union | new ms_union | old / new |{mem_head}")
    print(f"| --- | ---: | ---: | ---: |" + (" ---: | ---: |" if args.memory else ""))
    ratios = []
    for a, b in pairs:
        old, new = [], []
        areas = set()
        for r in range(args.rounds):
            order = [(args.old, old), (args.new, new)]
            if r % 2:
                order.reverse()
            for msum, sink in order:
                ms, area = run(msum, a, b, args)
                sink.append(ms)
                areas.add(area)
        mem = ""
        if args.memory:
            ko = min(peak_kb(args.old, a, b, args) for _ in range(args.rounds))
            kn = min(peak_kb(args.new, a, b, args) for _ in range(args.rounds))
            mem = f" {ko} | {kn} |"
        mo, mn = statistics.median(old), statistics.median(new)
        ratio = mo / mn if mn > 0 else float("inf")
        ratios.append(ratio)
        name = f"{os.path.basename(a)} + {os.path.basename(b)}"
        note = "" if len(areas) == 1 else " (AREAS DIFFER)"
        print(f"| {name}{note} | {mo:.3f} | {mn:.3f} | {ratio:.2f} |{mem}")
        sys.stdout.flush()
    print(f"\nmedian old / new: {statistics.median(ratios):.2f} over {len(ratios)} pairs ({args.union})")


if __name__ == "__main__":
    main()
