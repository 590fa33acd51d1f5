# SPDX-License-Identifier: Apache-2.0
# Fig. 5(e): sum of squared degrees, piece count and sum time of three decompositions of P, summed with a 4-gon.
import common

NAME = "fig05"
TITLE = "Fig. 5(e): naive triangulation, min sum-d^2 triangulation and min-convex of P, P + a 4-gon"
METHODS = ["naive-triangulation", "min-degree-squares-triangulation", "min-convex"]
UNIONS = ["arrangement", "incremental", "divide-conquer"]


def run(ctx):
    p, q = ctx.path("examples/fig5.dat"), ctx.path("examples/fig5_q.dat")
    repeat = ctx.repeat if ctx.quick else max(ctx.repeat, 21)  # sub-millisecond: more runs for a stable median
    rows = []
    for m in METHODS:
        metrics = ctx.decompose(p, m)
        for u in UNIONS:
            common.progress(f"{NAME}: {m}, {u} union")
            r = ctx.bench(p, q, m, "none", union=u, repeat=repeat)
            row = {"decomposition": m, "union": u, "degree_squares": metrics.get("degree_squares"),
                   "max_degree": metrics.get("max_degree"), "decompose_pieces": metrics.get("pieces")}
            row.update(common.bench_row(r))
            rows.append(row)
    common.write_csv(ctx, NAME, rows)
    body = []
    for m in METHODS:
        mine = {r["union"]: r for r in rows if r["decomposition"] == m}
        first = mine[UNIONS[0]]
        body.append([m, first["degree_squares"], first["decompose_pieces"], first["max_degree"]]
                    + [mine[u]["ms_median"] for u in UNIONS])
    common.write_table(ctx, NAME, ["decomposition of P", "Σ d²", "pieces", "max degree"]
                       + [f"P + Q, {u} union (ms)" for u in UNIONS], body,
                       f"examples/fig5.dat + examples/fig5_q.dat (Q not decomposed); median of {repeat} runs.")
    plt = common.pyplot()
    fig, ax = plt.subplots(figsize=(7, 3.8))
    width = 0.27
    for k, u in enumerate(UNIONS):
        ax.bar([i + (k - 1) * width for i in range(len(METHODS))],
               [next((r["ms_median"] for r in rows if r["decomposition"] == m and r["union"] == u
                      and r["status"] == "ok"), 0) for m in METHODS],
               width, label=f"{u} union")
    ax.set_xticks(range(len(METHODS)))
    ax.set_xticklabels([f"{m}\nΣd²={b[1]}, {b[2]} pieces" for m, b in zip(METHODS, body)], fontsize=8)
    ax.set_ylabel("ms, P + Q (median)")
    ax.set_title("Fig. 5(e): decompositions of P, summed with a 4-gon")
    ax.legend(fontsize=8)
    common.save_plot(ctx, fig, NAME)
