# SPDX-License-Identifier: Apache-2.0
# The convolution methods beside the decompositions, on the inputs of Figs. 7-11, 15 and 16 (and CGAL's, side by side).
"""The paper's system had only decompositions; msum adds Behar & Lien's reduced convolution and the
full convolution (`msum sum --method reduced-convolution|full-convolution`) and `auto`, which picks
a method per pair. For every input pair of Figs. 7-11, 15 and 16 this times them beside msum's
decomposition method with its default union (small-side AB and min-convex, the best of the first
round), and CGAL 5.5's reduced and full convolution. An msum build without the convolution
engines reports "not in this build" for them (a result, not a failure)."""
import common
import fig07_10
import fig11
import fig15
import fig16

NAME = "convolution"
TITLE = "The convolution methods (msum and CGAL) beside the decompositions, on the inputs of Figs. 7-11, 15, 16"
MSUM_METHODS = ["reduced-convolution", "full-convolution", "auto"]
DECOMPOSITIONS = ["small-side-angle-bisector", "min-convex"]
CGAL_METHODS = ["cgal-reduced-convolution", "cgal-full-convolution"]


def input_pairs(ctx):
    pairs = [(f"{fig}: {label}", p, q) for fig, label, p, q in fig07_10.inputs(ctx)]
    pairs += [(f"fig11: {label}", p, q) for label, p, q in fig11.inputs(ctx)]
    pairs += [(f"fig15: {label}", p, q) for label, p, q in fig15.inputs(ctx)]
    pairs += [(f"fig16: {label}", p, q) for label, p, q in fig16.inputs(ctx)]
    return pairs


def run(ctx):
    rows = []
    pairs = input_pairs(ctx)
    for label, p, q in pairs:
        for m in MSUM_METHODS:
            common.progress(f"{NAME}: {label}: msum {m}")
            r = ctx.bench_method(p, q, m)
            row = {"pair": label, "method": m, "ran": r.get("decomposition_p") or r.get("method_run") or ""}
            row.update(common.bench_row(r))
            row["collision_tests"] = r.get("collision_tests", "")
            rows.append(row)
        for d in DECOMPOSITIONS:
            common.progress(f"{NAME}: {label}: msum decomposition {d}")
            row = {"pair": label, "method": f"decomposition {d}", "ran": d}
            row.update(common.bench_row(ctx.bench(p, q, d)))
            rows.append(row)
        for m in CGAL_METHODS:
            if ctx.cgal:
                common.progress(f"{NAME}: {label}: {m}")
                ms, status = ctx.cgal_time(p, q, m)
                rows.append({"pair": label, "method": m, "status": status, "ms_median": "" if ms is None else ms})
    common.write_csv(ctx, NAME, rows)
    methods = MSUM_METHODS + [f"decomposition {d}" for d in DECOMPOSITIONS] + (CGAL_METHODS if ctx.cgal else [])
    body = []
    for label, _, _ in pairs:
        line = [label]
        for m in methods:
            r = next(r for r in rows if r["pair"] == label and r["method"] == m)
            line.append(r["ms_median"] if r["status"] == "ok" else r["status"])
        body.append(line)
    short = {"reduced-convolution": "msum reduced conv.", "full-convolution": "msum full conv.",
             "auto": "msum auto", "decomposition small-side-angle-bisector": "msum small-side AB",
             "decomposition min-convex": "msum min-convex", "cgal-reduced-convolution": "CGAL reduced conv.",
             "cgal-full-convolution": "CGAL full conv."}
    common.write_table(ctx, NAME, ["pair"] + [f"{short[m]} (ms)" for m in methods], body,
                       f"Whole sum, median of {ctx.repeat} runs; msum's decompositions with the divide-conquer union.")
    plt = common.pyplot()
    fig, ax = plt.subplots(figsize=(13, 4))
    width = 0.8 / len(methods)
    for k, m in enumerate(methods):
        vals = [next((r["ms_median"] for r in rows if r["pair"] == label and r["method"] == m and r["status"] == "ok"),
                     0) for label, _, _ in pairs]
        ax.bar([i + (k - (len(methods) - 1) / 2) * width for i in range(len(pairs))], vals, width, label=short[m])
    ax.set_xticks(range(len(pairs)))
    ax.set_xticklabels([label.replace(": ", "\n", 1) for label, _, _ in pairs], fontsize=6)
    ax.set_yscale("log")
    ax.set_ylabel("ms (median)")
    ax.set_title("Convolutions and decompositions, msum and CGAL")
    ax.legend(fontsize=7, ncol=2)
    common.save_plot(ctx, fig, NAME)
