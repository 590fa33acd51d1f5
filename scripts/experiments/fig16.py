# SPDX-License-Identifier: Apache-2.0
# Fig. 16: union time of border + star with AB, min-length AB, improved, reflex and small-side AB.
import common

NAME = "fig16"
TITLE = "Fig. 16: Chile + star 24 and Norway + star 16 with the AB variants (union time)"
DECOMPOSITIONS = ["angle-bisector", "min-length-angle-bisector", "improved-angle-bisector", "reflex-angle-bisector",
                  "small-side-angle-bisector"]
UNIONS = ["incremental", "divide-conquer"]


def inputs(ctx):
    """[(label, P, Q)]: the borders and their stars (a small border with --quick)."""
    if ctx.quick:
        return [("SVN (69) + star 16", ctx.path("tests/data/countries/SVN.geojson"), ctx.generate("star", 8, ctx.seed))]
    return [("CHL mainland (510) + star 24", ctx.path("scripts/experiments/data/CHL-mainland.geojson"),
             ctx.generate("star", 12, ctx.seed)),
            ("NOR mainland (1063) + star 16", ctx.path("scripts/experiments/data/NOR-mainland.geojson"),
             ctx.generate("star", 8, ctx.seed + 1))]


def run(ctx):
    pairs = inputs(ctx)
    rows = []
    for label, p, q in pairs:
        for d in DECOMPOSITIONS:
            for u in UNIONS:
                common.progress(f"{NAME}: {label}: {d}, {u} union")
                row = {"pair": label, "decomposition": d, "union": u}
                row.update(common.bench_row(ctx.bench(p, q, d, union=u)))
                rows.append(row)
    cgal = []
    for label, p, q in pairs:
        cgal += common.cgal_rows(ctx, NAME, label, p, q, DECOMPOSITIONS)
    body = []
    for label, _, _ in pairs:
        base = {u: next(r for r in rows if r["pair"] == label and r["decomposition"] == "angle-bisector"
                        and r["union"] == u) for u in UNIONS}
        for d in DECOMPOSITIONS:
            line = [label, d]
            for u in UNIONS:
                r = next(r for r in rows if r["pair"] == label and r["decomposition"] == d and r["union"] == u)
                if r["status"] != "ok":
                    line += [r["status"], "", "", ""]
                    continue
                rel = r["ms_union"] / base[u]["ms_union"] if base[u]["status"] == "ok" else float("nan")
                line += [r["pieces_p"], r["ms_decompose"], r["ms_union"], f"{rel:.2f}"]
            body.append(line)
    header = ["pair", "decomposition"]
    for u in UNIONS:
        header += [f"{u}: pieces P", f"{u}: decompose ms", f"{u}: union ms", f"{u}: union / AB's"]
    common.write_table(ctx, NAME, header, body, f"Stage times of the last of {ctx.repeat} runs." + common.cgal_note(cgal))
    rows += cgal
    common.write_csv(ctx, NAME, rows)
    plt = common.pyplot()
    fig, axes = plt.subplots(1, len(pairs), figsize=(6 * len(pairs), 3.8), squeeze=False)
    short = ["AB", "min-length AB", "improved AB", "reflex AB", "small-side AB"]
    for ax, (label, _, _) in zip(axes[0], pairs):
        width = 0.38
        for k, u in enumerate(UNIONS):
            vals = [next((r["ms_union"] for r in rows if r["pair"] == label and r["decomposition"] == d
                          and r["union"] == u and r["status"] == "ok"), 0) for d in DECOMPOSITIONS]
            ax.bar([i + (k - 0.5) * width for i in range(len(DECOMPOSITIONS))], vals, width, label=f"{u} union")
        ax.set_xticks(range(len(DECOMPOSITIONS)))
        ax.set_xticklabels(short, fontsize=8, rotation=20)
        ax.set_ylabel("union ms")
        ax.set_title(label, fontsize=9)
        ax.legend(fontsize=8)
    common.save_plot(ctx, fig, NAME)
