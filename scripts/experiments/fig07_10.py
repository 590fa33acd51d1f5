# SPDX-License-Identifier: Apache-2.0
# Fig. 7-10: every decomposition with each union algorithm on star+star, border+star, random+random, fork+fork.
import os

import common
import polyfile

NAME = "fig07_10"
TITLE = "Fig. 7-10: every decomposition x each union on star+star, border+star, random+random, fork+fork"
DECOMPOSITIONS = [
    "naive-triangulation", "min-max-degree-triangulation", "min-degree-squares-triangulation", "greedy-convex",
    "hertel-mehlhorn", "min-convex", "min-degree-squares-convex", "min-length-convex", "slab", "angle-bisector",
    "kd", "min-length-angle-bisector", "angle-bisector-kd", "improved-angle-bisector", "reflex-angle-bisector",
    "small-side-angle-bisector", "mixed",
]
UNIONS = ["arrangement", "incremental", "divide-conquer"]
CGAL_COUNTERPARTS = common.CGAL_COUNTERPARTS


def inputs(ctx):
    """(figure, label, P, Q) with the paper's sizes (smaller with --quick)."""
    s = ctx.seed
    quick = ctx.quick
    fork_p = ctx.generate("fork", 4 if quick else 8, s)
    fork_q = os.path.join(ctx.inputs, f"fork-{4 if quick else 8}-s{s + 1}-rot90.dat")
    polyfile.write_dat(fork_q, polyfile.rotated(polyfile.read_dat(ctx.generate("fork", 4 if quick else 8, s + 1))))
    return [
        ("fig07", f"star {'12' if quick else '20'} + star", ctx.generate("star", 6 if quick else 10, s),
         ctx.generate("star", 6 if quick else 10, s + 1)),
        ("fig08", "ISR (43) + star 16", ctx.path("tests/data/countries/ISR.geojson"), ctx.generate("star", 8, s)),
        ("fig09", f"random {'16' if quick else '30'} + random", ctx.generate("random", 16 if quick else 30, s),
         ctx.generate("random", 16 if quick else 30, s + 1)),
        ("fig10", f"fork {'4' if quick else '8'} teeth + fork turned 90°", fork_p, fork_q),
    ]


def run(ctx):
    decompositions = DECOMPOSITIONS
    rows = []
    for fig, label, p, q in inputs(ctx):
        for d in decompositions:
            for u in UNIONS:
                common.progress(f"{NAME}: {label}: {d}, {u} union")
                r = ctx.bench(p, q, d, union=u)
                row = {"figure": fig, "pair": label, "p": os.path.basename(p), "q": os.path.basename(q),
                       "decomposition": d, "union": u}
                row.update(common.bench_row(r))
                rows.append(row)
            if d in CGAL_COUNTERPARTS and ctx.cgal:
                ms, status = ctx.cgal_time(p, q, CGAL_COUNTERPARTS[d])
                rows.append({"figure": fig, "pair": label, "p": os.path.basename(p), "q": os.path.basename(q),
                             "decomposition": CGAL_COUNTERPARTS[d], "union": "cgal", "status": status,
                             "ms_median": ms if ms is not None else ""})
        if ctx.cgal:
            ms, status = ctx.cgal_time(p, q, "cgal-reduced-convolution")
            rows.append({"figure": fig, "pair": label, "p": os.path.basename(p), "q": os.path.basename(q),
                         "decomposition": "cgal-reduced-convolution", "union": "cgal", "status": status,
                         "ms_median": ms if ms is not None else ""})
    common.write_csv(ctx, NAME, rows)
    tables(ctx, rows, decompositions)
    plot(ctx, rows, decompositions)


def ok(r):
    return r.get("status") == "ok" and r.get("ms_median") not in ("", None)


def tables(ctx, rows, decompositions):
    for fig in sorted({r["figure"] for r in rows}):
        mine = [r for r in rows if r["figure"] == fig]
        body = []
        for d in decompositions:
            cells = [d, next((r["pieces_p"] for r in mine if r["decomposition"] == d and ok(r)), ""),
                     next((r["pieces_q"] for r in mine if r["decomposition"] == d and ok(r)), "")]
            for u in UNIONS:
                r = next((r for r in mine if r["decomposition"] == d and r["union"] == u), None)
                cells += [f"{r['ms_decompose']:.2f} + {r['ms_union']:.1f}" if r and ok(r) else (r or {}).get("status", "")]
            cgal = next((r for r in mine if r["decomposition"] == CGAL_COUNTERPARTS.get(d)), None)
            cells.append(f"{cgal['ms_median']:.1f} ({cgal['decomposition'][5:]})" if cgal and ok(cgal) else "")
            body.append(cells)
        rc = next((r for r in mine if r["decomposition"] == "cgal-reduced-convolution" and ok(r)), None)
        note = f"{mine[0]['pair']}. Cells: ms decomposition + ms union (last of {ctx.repeat} runs)."
        if rc:
            note += f" CGAL reduced convolution: {rc['ms_median']:.1f} ms."
        common.write_table(ctx, fig, ["decomposition", "pieces P", "pieces Q"] + [f"{u} union" for u in UNIONS]
                           + ["CGAL counterpart (ms)"], body, note)


def plot(ctx, rows, decompositions):
    plt = common.pyplot()
    from matplotlib import patches
    for fig in sorted({r["figure"] for r in rows}):
        mine = [r for r in rows if r["figure"] == fig and r["union"] in UNIONS]
        figure, ax = plt.subplots(figsize=(12, 4.2))
        width = 0.27
        colours = {"arrangement": "#4c72b0", "incremental": "#dd8452", "divide-conquer": "#55a868"}
        for k, u in enumerate(UNIONS):
            xs, dec, uni = [], [], []
            for i, d in enumerate(decompositions):
                r = next((r for r in mine if r["decomposition"] == d and r["union"] == u), None)
                if r and ok(r):
                    xs.append(i + (k - 1) * width)
                    dec.append(r["ms_decompose"])
                    uni.append(r["ms_median"] - r["ms_decompose"])
            ax.bar(xs, dec, width, color="black", alpha=0.55)
            ax.bar(xs, uni, width, bottom=dec, color=colours[u], label=f"{u} union")
        handles, labels = ax.get_legend_handles_labels()
        handles.append(patches.Patch(color="black", alpha=0.55))
        labels.append("decomposition")
        ax.set_xticks(range(len(decompositions)))
        ax.set_xticklabels(decompositions, rotation=40, ha="right", fontsize=8)
        ax.set_yscale("log")
        ax.set_ylabel("ms (median total; dark: decomposition)")
        ax.set_title(f"{fig}: {mine[0]['pair']}")
        ax.legend(handles, labels, fontsize=8)
        common.save_plot(ctx, figure, fig)
