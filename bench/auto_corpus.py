#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# The corpus that `--method auto` is fitted on: every msum method timed on each pair (msum bench).
"""Usage: bench/auto_corpus.py MSUM [--repeat K] [--out FILE.csv] [--quick]
       bench/auto_corpus.py --pairs-out DIR [--quick]

Pairs: CGAL's bench and test pairs, country borders (tests/data/countries) with a star, a square and
a small robot, pairs of neighbouring borders, and no-fit-polygon pairs A + (-B) of the ESICUP items
(tests/data/esicup). Each pair is timed with every method (msum bench, median of K runs, --timeout
per run) and one CSV row per pair and method is written with the statistics that bench prints.
With --pairs-out, nothing is timed: the pairs' files are written to DIR and their list, one
"NAME FILE_A FILE_B" per line, to DIR/pairs.txt (for msum_compare_cgal --pairs).
"""
import csv
import itertools
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "tests", "data")
METHODS = [
    ("slab", ["--method", "decomposition", "--decomposition", "slab"]),
    ("angle-bisector", ["--method", "decomposition", "--decomposition", "angle-bisector"]),
    ("small-side-angle-bisector", ["--method", "decomposition", "--decomposition", "small-side-angle-bisector"]),
    ("reduced-convolution", ["--method", "reduced-convolution"]),
    ("full-convolution", ["--method", "full-convolution"]),
    ("auto", ["--method", "auto"]),
]
FIELDS = ["pair", "method", "ms_median", "input_vertices_p", "input_vertices_q", "pieces_p", "pieces_q",
          "convex_sums", "input_segments", "arrangement_vertices", "collision_tests", "output_vertices", "holes",
          "ms_decompose", "ms_convex_sums", "ms_union", "method_run", "decomposition_p_run",
          "auto_cost_convolution", "auto_cost_decomposition", "error"]


def esicup_pairs(tmp, limit):
    """No-fit-polygon pairs A + (-B) of each instance's items (first `limit` items)."""
    out = []
    for inst in ("albano", "shirts", "trousers"):
        d = json.load(open(os.path.join(DATA, "esicup", inst + ".json")))
        items = d["items"][:limit]
        files = {}
        for it in items:
            pts = it["shape"]["data"][:-1]
            for sign, tag in ((1, ""), (-1, "neg")):
                name = os.path.join(tmp, f"{inst}_{it['id']}{tag}.dat")
                with open(name, "w") as f:
                    f.write(f"{len(pts)}\n")
                    for x, y in pts:
                        # -(x, y) keeps the ring's orientation (a point reflection is a rotation)
                        f.write(f"{sign * x!r} {sign * y!r}\n" if sign < 0 else f"{x!r} {y!r}\n")
                files[(it["id"], tag)] = name
        for a, b in itertools.combinations_with_replacement([it["id"] for it in items], 2):
            out.append((f"nfp/{inst}/{a}-{b}", files[(a, "")], files[(b, "neg")]))
    return out


def corpus(tmp, quick):
    cg = os.path.join(DATA, "cgal")
    pairs = [(f"cgal/bench/{f}", f"{cg}/bench/{f}.dat:1", f"{cg}/bench/{f}.dat:2")
             for f in ("chain", "comb", "fork", "knife", "random", "random2")]
    for a, b in [("comb_part1", "comb_part2"), ("fork_part1", "fork_part2"), ("knife_part1", "knife_part2"),
                 ("random_part1", "random_part2"), ("star_50_1", "star_50_2"), ("star_100_1", "star_100_2"),
                 ("pwh1", "pwh2"), ("pwh3", "pwh1"), ("mchain_part1", "small_robot"), ("comb_100", "small_robot"),
                 ("l_shape", "small_convex_robot")]:
        pairs.append((f"cgal/{a}+{b}", f"{cg}/test/{a}.dat", f"{cg}/test/{b}.dat"))
    star = os.path.join(ROOT, "examples", "star.dat")
    square = os.path.join(tmp, "square.dat")
    with open(square, "w") as f:
        f.write("4\n0 0\n1 0\n1 1\n0 1\n")
    robot = f"{cg}/test/small_robot.dat"
    # CHL.geojson is kept invalid on purpose (tests/data/countries: a touching ring), so it is left out.
    countries = sorted(c[:-8] for c in os.listdir(os.path.join(DATA, "countries")) if c.endswith(".geojson") and c != "CHL.geojson")
    if quick:
        countries = countries[:3]
    for c in countries:
        g = os.path.join(DATA, "countries", c + ".geojson")
        pairs += [(f"border/{c}+star", g, star), (f"border/{c}+square", g, square), (f"border/{c}+robot", g, robot)]
    for a, b in [("ISR", "JOR"), ("SYR", "LBN"), ("AUT", "SVN"), ("RWA", "BDI"), ("ZAF", "LSO"), ("SYR", "JOR")]:
        pairs.append((f"borders/{a}+{b}", os.path.join(DATA, "countries", a + ".geojson"),
                      os.path.join(DATA, "countries", b + ".geojson")))
    pairs += esicup_pairs(tmp, 3 if quick else 8)
    return pairs


def main():
    args = sys.argv[1:]
    if not args:
        print(__doc__, file=sys.stderr)
        return 2
    msum = args.pop(0)
    repeat, out, quick, pairs_out = "3", "build/auto_corpus.csv", False, None
    if msum == "--pairs-out":
        pairs_out = args.pop(0)
    while args:
        a = args.pop(0)
        if a == "--repeat":
            repeat = args.pop(0)
        elif a == "--out":
            out = args.pop(0)
        elif a == "--quick":
            quick = True
        else:
            print(__doc__, file=sys.stderr)
            return 2
    if pairs_out:
        os.makedirs(pairs_out, exist_ok=True)
        with open(os.path.join(pairs_out, "pairs.txt"), "w") as f:
            for name, a, b in corpus(pairs_out, quick):
                f.write(f"{name} {a} {b}\n")
        return 0
    with tempfile.TemporaryDirectory() as tmp, open(out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        pairs = corpus(tmp, quick)
        for i, (name, a, b) in enumerate(pairs):
            print(f"[{i + 1}/{len(pairs)}] {name}", file=sys.stderr)
            for method, opts in METHODS:
                r = subprocess.run([msum, "bench", a, b, "--repeat", repeat, "--timeout", "30"] + opts,
                                   capture_output=True, text=True)
                if r.returncode != 0:
                    w.writerow({"pair": name, "method": method, "ms_median": "",
                                "error": f"exit {r.returncode}: {r.stderr.strip()[:80]}"})
                    continue
                d = json.loads(r.stdout)
                row = {k: d.get(k, "") for k in FIELDS}
                row["pair"], row["method"] = name, method
                w.writerow(row)
            f.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
