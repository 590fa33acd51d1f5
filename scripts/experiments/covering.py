# SPDX-License-Identifier: Apache-2.0
# Open question 3: sums from a convex covering (overlapping convex pieces) against the decomposition it grew from.
"""The covering: start from a decomposition's pieces (msum decompose --format json, exact) and, for
each pair of pieces, replace them by the convex hull of both when that hull lies inside the polygon
(decided exactly by `msum boolean HULL P --op difference` having area 0), until no pair merges. The
hull may overlap other pieces, so the result covers the polygon but does not partition it; it has
at most as many pieces as the decomposition. Both piece lists are written as multi-polygon .dat
files and summed by msum with `--decomposition-p none --decomposition-q none`, so the two sums differ
only in their pieces. The covering's cost (one boolean per pair tried) is reported separately: it is
a Python loop over msum processes, an upper bound on what a library implementation would cost."""
import json
import os
import subprocess
from fractions import Fraction

import common

NAME = "covering"
TITLE = "Open question 3: convex covering (greedy hull merging) against the decomposition it starts from"
BASES = ["min-convex", "angle-bisector"]
UNIONS = ["arrangement", "divide-conquer"]


def pieces(ctx, path, method):
    done = subprocess.run([ctx.msum, "decompose", path, "--method", method, "--format", "json"],
                          capture_output=True, text=True, check=True)
    return [[(Fraction(x), Fraction(y)) for x, y in piece] for piece in json.loads(done.stdout)["pieces"]]


def hull(points):
    pts = sorted(set(points))
    if len(pts) < 3:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def write_pieces(path, rings):
    with open(path, "w", encoding="utf-8") as f:
        f.write(f"{len(rings)}\n")
        for ring in rings:
            f.write(f"{len(ring)}\n" + "".join(f"{x} {y}\n" for x, y in ring) + "0\n")


def inside(ctx, ring, polygon, scratch):
    """Whether the convex ring lies in the polygon file: area(ring minus polygon) is 0."""
    write_pieces(scratch, [ring])
    done = subprocess.run([ctx.msum, "boolean", scratch, polygon, "--op", "difference", "--format", "json"],
                          capture_output=True, text=True, check=True)
    return json.loads(done.stdout)["area"] == "0"


def cover(ctx, polygon, base, scratch):
    """Greedy hull merging; returns (rings, containment tests run)."""
    rings = [hull(p) for p in base]
    tests = 0
    merged = True
    while merged:
        merged = False
        for i in range(len(rings)):
            for j in range(i + 1, len(rings)):
                candidate = hull(rings[i] + rings[j])
                tests += 1
                if inside(ctx, candidate, polygon, scratch):
                    rings[i] = candidate
                    del rings[j]
                    merged = True
                    break
            if merged:
                break
    return rings, tests


def run(ctx):
    s, g = ctx.seed, ctx.generate
    pairs = [("star 20 + star 20", g("star", 10, s), g("star", 10, s + 1)),
             ("random 30 + random 30", g("random", 30, s), g("random", 30, s + 1)),
             ("ISR + star 16", ctx.path("tests/data/countries/ISR.geojson"), g("star", 8, s)),
             ("knife 10 + random 40", g("paper-knife", 10, s, 1000), g("random", 40, s + 1, 500))]
    if ctx.quick:
        pairs = pairs[:1]
    bases = BASES[:1] if ctx.quick else BASES
    scratch = os.path.join(ctx.inputs, "covering-candidate.dat")
    rows = []
    for label, p, q in pairs:
        for base in bases:
            files = {}
            info = {}
            for side, path in (("p", p), ("q", q)):
                dec = pieces(ctx, path, base)
                timer = common.Timer()
                cov, tests = cover(ctx, path, dec, scratch)
                info[side] = (len(dec), len(cov), tests, timer.seconds())
                stem = os.path.join(ctx.inputs, f"{os.path.basename(path)}-{base}")
                files[("decomposition", side)] = stem + "-pieces.dat"
                files[("covering", side)] = stem + "-cover.dat"
                write_pieces(files[("decomposition", side)], dec)
                write_pieces(files[("covering", side)], cov)
            for kind in ("decomposition", "covering"):
                for u in UNIONS:
                    common.progress(f"{NAME}: {label}: {base} {kind}, {u} union")
                    r = ctx.bench(files[(kind, "p")], files[(kind, "q")], "none", "none", union=u)
                    row = {"pair": label, "base": base, "pieces": kind, "union": u,
                           "base_pieces_p": info["p"][0], "cover_pieces_p": info["p"][1],
                           "base_pieces_q": info["q"][0], "cover_pieces_q": info["q"][1],
                           "cover_tests": info["p"][2] + info["q"][2],
                           "cover_seconds": info["p"][3] + info["q"][3]}
                    row.update(common.bench_row(r))
                    row["area"] = r.get("area", "")
                    rows.append(row)
    common.write_csv(ctx, NAME, rows)
    body = []
    for label, _, _ in pairs:
        for base in bases:
            mine = [r for r in rows if r["pair"] == label and r["base"] == base]
            first = mine[0]
            line = [label, base, f"{first['base_pieces_p']} + {first['base_pieces_q']}",
                    f"{first['cover_pieces_p']} + {first['cover_pieces_q']}", first["cover_seconds"]]
            for u in UNIONS:
                d = next(r for r in mine if r["pieces"] == "decomposition" and r["union"] == u)
                c = next(r for r in mine if r["pieces"] == "covering" and r["union"] == u)
                line += [d["ms_median"], c["ms_median"], d["arrangement_vertices"], c["arrangement_vertices"]]
            same = all(r["area"] == mine[0]["area"] and r["area"] != "" for r in mine)
            body.append(line + ["yes" if same else "**no**"])
    header = ["pair", "base", "pieces P + Q (decomposition)", "pieces P + Q (covering)", "covering s (Python)"]
    for u in UNIONS:
        header += [f"{u}: ms decomposition", f"{u}: ms covering", f"{u}: arr. v. dec.", f"{u}: arr. v. cov."]
    header.append("same exact area")
    common.write_table(ctx, NAME, header, body, f"Sum times: median of {ctx.repeat} runs, pieces given (none).")
    plt = common.pyplot()
    fig, ax = plt.subplots(figsize=(13, 4))
    labels = [f"{b[0]}\nfrom {b[1]}" for b in body]
    width = 0.2
    k = 0
    for u in UNIONS:
        for kind in ("decomposition", "covering"):
            vals = [next(r["ms_median"] for r in rows if r["pair"] == b[0] and r["base"] == b[1] and r["union"] == u
                         and r["pieces"] == kind) or 0 for b in body]
            ax.bar([i + (k - 1.5) * width for i in range(len(body))], vals, width, label=f"{kind}, {u} union")
            k += 1
    ax.set_xticks(range(len(body)))
    ax.set_xticklabels(labels, fontsize=7)
    ax.set_yscale("log")
    ax.set_ylabel("ms (median)")
    ax.set_title("Open question 3: covering vs decomposition")
    ax.legend(fontsize=7)
    common.save_plot(ctx, fig, NAME)
