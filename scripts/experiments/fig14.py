# SPDX-License-Identifier: Apache-2.0
# Fig. 14: intersections per segment against average segment length (125 points, 500 segments, l = 1..15, 5 runs).
"""Each configuration: 125 random integer points in [0, 1000]^2 and 500 segments between distinct
pairs of them, each segment the longest (or the shortest) of l random candidates. I counts the
vertices of the arrangement A(S) that are not among the 125 points: the distinct points where
segments cross (a segment passing exactly through a point of T, which is rare, is not counted).
Every test is exact: orientations in 64-bit
integers (|coordinates| <= 1000), intersection points as reduced homogeneous integer triples."""
import math
import random

import common

NAME = "fig14"
TITLE = "Fig. 14: intersections per segment vs average segment length (exact count, 125 points, 500 segments)"


def numpy():
    try:
        import numpy as np
    except ImportError:
        import sys
        sys.path.append("/usr/lib/python3/dist-packages")
        import numpy as np
    return np


def configuration(rng, points, segments, l, longest):
    pts = set()
    while len(pts) < points:
        pts.add((rng.randint(0, 1000), rng.randint(0, 1000)))
    pts = sorted(pts)
    segs = []
    while len(segs) < segments:
        candidates = []
        while len(candidates) < l:
            a, b = rng.sample(pts, 2)
            candidates.append((a, b))
        pick = (max if longest else min)(candidates, key=lambda s: math.dist(s[0], s[1]))
        segs.append(pick)
    return segs


def orient(np, ax, ay, bx, by, cx, cy):
    return np.sign((bx - ax) * (cy - ay) - (by - ay) * (cx - ax))


def intersection_vertices(segs):
    """Distinct points, other than the endpoints, where two segments meet."""
    np = numpy()
    s = np.array([[a[0], a[1], b[0], b[1]] for a, b in segs], dtype=np.int64)
    n = len(segs)
    i, j = np.triu_indices(n, 1)
    a, b = s[i], s[j]
    o1 = orient(np, a[:, 0], a[:, 1], a[:, 2], a[:, 3], b[:, 0], b[:, 1])
    o2 = orient(np, a[:, 0], a[:, 1], a[:, 2], a[:, 3], b[:, 2], b[:, 3])
    o3 = orient(np, b[:, 0], b[:, 1], b[:, 2], b[:, 3], a[:, 0], a[:, 1])
    o4 = orient(np, b[:, 0], b[:, 1], b[:, 2], b[:, 3], a[:, 2], a[:, 3])
    meet = (o1 * o2 <= 0) & (o3 * o4 <= 0)
    endpoints = {p for seg in segs for p in seg}
    found = set()
    for k in np.nonzero(meet)[0]:
        p, q = segs[i[k]], segs[j[k]]
        if o1[k] == 0 and o2[k] == 0:  # collinear overlap: it meets only at points of T
            continue
        (x1, y1), (x2, y2) = p
        (x3, y3), (x4, y4) = q
        d = (x1 - x2) * (y3 - y4) - (y1 - y2) * (x3 - x4)
        if d == 0:
            continue
        t = x1 * y2 - y1 * x2
        u = x3 * y4 - y3 * x4
        x, y = t * (x3 - x4) - (x1 - x2) * u, t * (y3 - y4) - (y1 - y2) * u
        if d < 0:
            x, y, d = -x, -y, -d
        g = math.gcd(math.gcd(x, y), d)
        point = (x // g, y // g, d // g)
        if point[2] == 1 and (point[0], point[1]) in endpoints:
            continue  # segments sharing an endpoint, or one ending at another's endpoint
        found.add(point)
    return len(found)


def run(ctx):
    rng = random.Random(ctx.seed)
    ls = [1, 5, 15] if ctx.quick else list(range(1, 16))
    runs = 1 if ctx.quick else 5
    modes = [True] if ctx.quick else [False, True]
    rows = []
    for longest in modes:
        for l in ls:
            if l == 1 and not longest:
                continue  # the same as l = 1 longest
            for k in range(runs):
                segs = configuration(rng, 125, 500, l, longest)
                length = sum(math.dist(a, b) for a, b in segs) / len(segs)
                count = intersection_vertices(segs)
                common.progress(f"{NAME}: {'longest' if longest else 'shortest'} of l = {l}, run {k + 1}: "
                                f"average length {length:.0f}, I = {count}")
                rows.append({"l": l, "pick": "longest" if longest else "shortest", "run": k + 1, "points": 125,
                             "segments": 500, "average_length": length, "intersections": count,
                             "intersections_per_segment": count / 500})
    common.write_csv(ctx, NAME, rows)
    xs = [r["average_length"] for r in rows]
    ys = [r["intersections_per_segment"] for r in rows]
    slope, intercept, r2 = fit(xs, ys)
    positive = [(x, y) for x, y in zip(xs, ys) if y > 0]
    exponent, _, r2_log = fit([math.log(x) for x, _ in positive], [math.log(y) for _, y in positive])
    body = []
    for pick in ("shortest", "longest"):
        for l in ls:
            mine = [r for r in rows if r["l"] == l and r["pick"] == pick]
            if mine:
                body.append([pick, l, sum(r["average_length"] for r in mine) / len(mine),
                             sum(r["intersections_per_segment"] for r in mine) / len(mine), len(mine)])
    common.write_table(ctx, NAME, ["pick", "l", "average length", "I / S", "runs"], body,
                       f"Least-squares line: I/S = {slope:.4f} × length {intercept:+.2f}, R² = {r2:.3f}. "
                       f"Power law fitted on log-log axes: I/S ∝ length^{exponent:.2f}, R² = {r2_log:.3f}.")
    plt = common.pyplot()
    fig, ax = plt.subplots(figsize=(6, 4))
    for pick, marker in (("shortest", "v"), ("longest", "o")):
        mine = [r for r in rows if r["pick"] == pick]
        ax.scatter([r["average_length"] for r in mine], [r["intersections_per_segment"] for r in mine],
                   marker=marker, s=14, label=f"{pick} of l")
    lo, hi = min(xs), max(xs)
    ax.plot([lo, hi], [slope * lo + intercept, slope * hi + intercept], "k--", lw=1,
            label=f"fit, R² = {r2:.3f}")
    ax.set_xlabel("average segment length")
    ax.set_ylabel("intersections per segment")
    ax.set_title("Fig. 14: 125 points in [0,1000]², 500 segments")
    ax.legend(fontsize=8)
    common.save_plot(ctx, fig, NAME)


def fit(xs, ys):
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    syy = sum((y - my) ** 2 for y in ys)
    if sxx == 0 or syy == 0:
        return 0.0, my, 0.0
    slope = sxy / sxx
    return slope, my - slope * mx, sxy * sxy / (sxx * syy)
