# SPDX-License-Identifier: Apache-2.0
# Fig. 15: AB, KD and AB + KD on inputs with concave chains, teeth, or both (CGAL's chain, comb and random2 files).
import common

NAME = "fig15"
TITLE = "Fig. 15: angle-bisector, kd and angle-bisector-kd on chain (concave chains), comb (teeth), random2 (both)"
DECOMPOSITIONS = ["angle-bisector", "kd", "angle-bisector-kd"]
UNIONS = ["arrangement", "incremental", "divide-conquer"]
PAIRS = [("chain", "concave chains (82) + 30-gon"), ("comb", "teeth + teeth"),
         ("random2", "teeth (knife_part1) + concave chains (mchain)")]


def inputs(ctx):
    """[(label, P, Q)] as file specs (the two polygons of each bench file)."""
    f = lambda name: ctx.path(f"tests/data/cgal/bench/{name}.dat")  # noqa: E731
    return [(f"{name}.dat: {what}", f(name) + ":1", f(name) + ":2") for name, what in
            (PAIRS[:1] if ctx.quick else PAIRS)]


def run(ctx):
    pairs = PAIRS[:1] if ctx.quick else PAIRS
    unions = ["divide-conquer"] if ctx.quick else UNIONS
    rows = []
    for name, what in pairs:
        f = ctx.path(f"tests/data/cgal/bench/{name}.dat")
        for d in DECOMPOSITIONS:
            for u in unions:
                common.progress(f"{NAME}: {name}: {d}, {u} union")
                row = {"input": f"{name}.dat", "what": what, "decomposition": d, "union": u}
                row.update(common.bench_row(ctx.bench(f + ":1", f + ":2", d, union=u)))
                rows.append(row)
    common.write_csv(ctx, NAME, rows)
    body = []
    for name, what in pairs:
        for d in DECOMPOSITIONS:
            mine = {r["union"]: r for r in rows if r["input"] == f"{name}.dat" and r["decomposition"] == d}
            first = mine[unions[0]]
            body.append([name, d, first["pieces_p"], first["pieces_q"]]
                        + [mine[u]["ms_median"] if mine[u]["status"] == "ok" else mine[u]["status"] for u in unions]
                        + [mine[unions[0]]["arrangement_vertices"]])
    common.write_table(ctx, NAME, ["input", "decomposition", "pieces P", "pieces Q"]
                       + [f"{u} union (ms)" for u in unions] + [f"arr. vertices ({unions[0]})"], body,
                       f"tests/data/cgal/bench/NAME.dat:1 + :2; median of {ctx.repeat} runs.")
    plt = common.pyplot()
    fig, axes = plt.subplots(1, len(pairs), figsize=(4 * len(pairs), 3.6), squeeze=False)
    for ax, (name, what) in zip(axes[0], pairs):
        width = 0.8 / len(unions)
        for k, u in enumerate(unions):
            vals = [next((r["ms_median"] for r in rows if r["input"] == f"{name}.dat" and r["decomposition"] == d
                          and r["union"] == u and r["status"] == "ok"), 0) for d in DECOMPOSITIONS]
            ax.bar([i + (k - (len(unions) - 1) / 2) * width for i in range(len(DECOMPOSITIONS))], vals, width,
                   label=f"{u} union")
        ax.set_xticks(range(len(DECOMPOSITIONS)))
        ax.set_xticklabels(["AB", "KD", "AB+KD"])
        ax.set_yscale("log")
        ax.set_title(f"{name}: {what}", fontsize=8)
        ax.set_ylabel("ms (median)")
        ax.legend(fontsize=7)
    common.save_plot(ctx, fig, NAME)
