# SPDX-License-Identifier: Apache-2.0
# Fig. 11: a large border + a small border; does min-convex win the union but lose overall to its decomposition time?
import common

NAME = "fig11"
TITLE = "Fig. 11: India (stand-in: IND mainland ring) + Israel, decomposition and union time per decomposition"
DECOMPOSITIONS = [
    "min-convex", "min-degree-squares-convex", "min-length-convex", "greedy-convex", "hertel-mehlhorn", "slab",
    "angle-bisector", "kd", "min-length-angle-bisector", "angle-bisector-kd", "improved-angle-bisector",
    "reflex-angle-bisector", "small-side-angle-bisector", "mixed",
]
UNIONS = ["incremental", "divide-conquer"]


def inputs(ctx):
    """[(label, P, Q)]: the large border (a smaller one with --quick) and Israel."""
    q = ctx.path("tests/data/countries/ISR.geojson")
    if ctx.quick:
        return [("AUT (244) + ISR (43)", ctx.path("tests/data/countries/AUT.geojson"), q)]
    return [("IND mainland (858) + ISR (43)", ctx.path("scripts/experiments/data/IND-mainland.geojson"), q)]


def run(ctx):
    [(label, p, q)] = inputs(ctx)
    decompositions = ["min-convex", "angle-bisector", "kd", "small-side-angle-bisector"] if ctx.quick \
        else DECOMPOSITIONS
    rows = []
    for d in decompositions:
        for u in UNIONS:
            common.progress(f"{NAME}: {label}: {d}, {u} union")
            row = {"pair": label, "decomposition": d, "union": u}
            row.update(common.bench_row(ctx.bench(p, q, d, union=u)))
            rows.append(row)
    cgal = common.cgal_rows(ctx, NAME, label, p, q, decompositions)
    body = []
    for d in decompositions:
        mine = {r["union"]: r for r in rows if r["decomposition"] == d}
        cells = [d, mine[UNIONS[0]]["pieces_p"], mine[UNIONS[0]]["pieces_q"]]
        for u in UNIONS:
            r = mine[u]
            cells += [r["ms_decompose"], r["ms_union"], r["ms_median"]] if r["status"] == "ok" else [r["status"], "", ""]
        body.append(cells)
    header = ["decomposition", "pieces P", "pieces Q"]
    for u in UNIONS:
        header += [f"{u}: decompose ms", f"{u}: union ms", f"{u}: total ms"]
    common.write_table(ctx, NAME, header, body, f"{label}; total = median of {ctx.repeat} runs, stages from the last."
                       + common.cgal_note(cgal))
    rows += cgal
    common.write_csv(ctx, NAME, rows)
    plt = common.pyplot()
    fig, axes = plt.subplots(1, len(UNIONS), figsize=(12, 4), sharey=True)
    for ax, u in zip(axes, UNIONS):
        mine = [r for r in rows if r["union"] == u and r["status"] == "ok"]
        names = [r["decomposition"] for r in mine]
        ax.bar(names, [r["ms_decompose"] for r in mine], color="black", alpha=0.6, label="decomposition")
        ax.bar(names, [r["ms_median"] - r["ms_decompose"] for r in mine], bottom=[r["ms_decompose"] for r in mine],
               label="convex sums + union")
        ax.set_title(f"{label}, {u} union", fontsize=9)
        ax.tick_params(axis="x", rotation=60, labelsize=7)
        ax.set_ylabel("ms")
        ax.legend(fontsize=8)
    common.save_plot(ctx, fig, NAME)
