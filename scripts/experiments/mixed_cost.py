# SPDX-License-Identifier: Apache-2.0
# Section 5.2 / Appendix A: does the mixed cost c(D_PQ) rank pairs of decompositions as their measured time does?
"""c(D_PQ) = k_Q (2 Δ_P + π_P) + k_P (2 Δ_Q + π_Q), with k the piece counts, Δ the total chord length
(msum decompose's chord_length) and π the perimeters, all in grid units (the generated inputs are
integer, scale 0). For each input pair, every pair (decomposition of P, decomposition of Q) from
a set of methods, plus msum's `mixed` (which minimises c exactly without Steiner points), is timed
with the arrangement union (whose O(I + k log k) the cost models) and with divide-conquer. Per
input pair we report Spearman's rank correlation of c with time and where the pair of least c
ranks by time."""
import common
import polyfile

NAME = "mixed_cost"
TITLE = "Section 5.2: rank correlation of the mixed cost c(D_PQ) with measured time over decomposition pairs"
METHODS = ["angle-bisector", "kd", "min-convex", "min-length-convex", "small-side-angle-bisector",
           "min-length-angle-bisector"]
UNIONS = ["arrangement", "divide-conquer"]


def input_pairs(ctx):
    s = ctx.seed
    g = ctx.generate
    pairs = [("star 20 + star 20", g("star", 10, s), g("star", 10, s + 1)),
             ("knife 10 + random 40 (r 500)", g("paper-knife", 10, s, 1000), g("random", 40, s + 1, 500)),
             ("random 30 + random 30", g("random", 30, s), g("random", 30, s + 1)),
             ("knife 10 + random 40 (r 20000)", g("paper-knife", 10, s, 1000), g("random", 40, s + 1, 20000)),
             ("comb 8 + star 16", g("comb", 8, s), g("star", 8, s + 2)),
             ("fork 4 + random 20", g("fork", 4, s), g("random", 20, s + 3)),
             ("knife (generator) 12 + star 20", g("knife", 12, s), g("star", 10, s + 4)),
             ("random 40 + comb 6", g("random", 40, s + 5), g("comb", 6, s + 6))]
    return pairs[:2] if ctx.quick else pairs


def ranks(values):
    order = sorted(range(len(values)), key=lambda i: values[i])
    r = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            r[order[k]] = (i + j) / 2 + 1
        i = j + 1
    return r


def spearman(xs, ys):
    rx, ry = ranks(xs), ranks(ys)
    n = len(xs)
    mx, my = sum(rx) / n, sum(ry) / n
    num = sum((a - mx) * (b - my) for a, b in zip(rx, ry))
    den = (sum((a - mx) ** 2 for a in rx) * sum((b - my) ** 2 for b in ry)) ** 0.5
    return num / den if den else float("nan")


ABBREVIATIONS = {"angle-bisector": "AB", "kd": "KD", "min-convex": "min-convex", "min-length-convex": "min-length",
                 "small-side-angle-bisector": "small-side AB", "min-length-angle-bisector": "min-length AB",
                 "mixed": "mixed"}


def short(row):
    return f"{ABBREVIATIONS[row['decomposition_p']]} / {ABBREVIATIONS[row['decomposition_q']]}"


def run(ctx):
    methods = METHODS[:3] if ctx.quick else METHODS
    rows = []
    metrics = {}

    def side(path, method, other):
        key = (path, method, other if method == "mixed" else None)
        if key not in metrics:
            extra = ("--with", other) if method == "mixed" else ()
            metrics[key] = ctx.decompose(path, method, extra)
        return metrics[key]

    for label, p, q in input_pairs(ctx):
        pi_p, pi_q = polyfile.perimeter(polyfile.read_dat(p)), polyfile.perimeter(polyfile.read_dat(q))
        combos = [(a, b) for a in methods for b in methods] + [("mixed", "mixed")]
        for dp, dq in combos:
            mp, mq = side(p, dp, q), side(q, dq, p)
            cost = mq["pieces"] * (2 * mp["chord_length"] + pi_p) + mp["pieces"] * (2 * mq["chord_length"] + pi_q)
            for u in UNIONS:
                common.progress(f"{NAME}: {label}: P {dp}, Q {dq}, {u} union")
                r = ctx.bench(p, q, dp, dq, union=u, repeat=max(ctx.repeat, 3) if not ctx.quick else 1)
                row = {"pair": label, "decomposition_p": dp, "decomposition_q": dq, "union": u, "cost": cost,
                       "k_p": mp["pieces"], "k_q": mq["pieces"], "delta_p": mp["chord_length"],
                       "delta_q": mq["chord_length"], "perimeter_p": pi_p, "perimeter_q": pi_q}
                row.update(common.bench_row(r))
                rows.append(row)
    common.write_csv(ctx, NAME, rows)
    body = []
    summary = {u: [] for u in UNIONS}
    for label, _, _ in input_pairs(ctx):
        line = [label]
        for u in UNIONS:
            mine = [r for r in rows if r["pair"] == label and r["union"] == u and r["status"] == "ok"]
            rho = spearman([r["cost"] for r in mine], [r["ms_median"] for r in mine])
            rho_v = spearman([r["cost"] for r in mine], [r["arrangement_vertices"] for r in mine])
            best_cost = min(mine, key=lambda r: r["cost"])
            by_time = sorted(mine, key=lambda r: r["ms_median"])
            rank = by_time.index(best_cost) + 1
            fastest = by_time[0]
            summary[u].append(rho)
            line += [f"{rho:.2f}"] + ([f"{rho_v:.2f}"] if u == "arrangement" else [])
            line += [f"{short(best_cost)}: rank {rank} of {len(mine)},"
                     f" {best_cost['ms_median'] / fastest['ms_median']:.2f}× the fastest"]
            mixed = next((r for r in mine if r["decomposition_p"] == "mixed"), None)
            by_cost = sorted(mine, key=lambda r: r["cost"])
            line += [f"{short(fastest)}", f"c rank {by_cost.index(mixed) + 1}, time rank {by_time.index(mixed) + 1}"
                     if mixed else "—"]
        body.append(line)
    header = ["input pair"]
    for u in UNIONS:
        header += [f"{u}: ρ(c, time)"] + ([f"{u}: ρ(c, arr. vertices)"] if u == "arrangement" else [])
        header += [f"{u}: least-c pair by time", f"{u}: fastest pair", f"{u}: mixed / mixed"]
    note = "; ".join(f"{u} union: median ρ(c, time) = {sorted(v)[len(v) // 2]:.2f}" for u, v in summary.items())
    common.write_table(ctx, NAME, header, body, note + f". {len(methods)}² + 1 decomposition pairs per input pair.")
    plt = common.pyplot()
    fig, axes = plt.subplots(1, len(UNIONS), figsize=(11, 4))
    for ax, u in zip(axes, UNIONS):
        for label, _, _ in input_pairs(ctx):
            mine = [r for r in rows if r["pair"] == label and r["union"] == u and r["status"] == "ok"]
            ax.scatter([r["cost"] for r in mine], [r["ms_median"] for r in mine], s=10, label=label)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("mixed cost c(D_PQ) (grid units)")
        ax.set_ylabel("ms (median)")
        ax.set_title(f"{u} union", fontsize=9)
    axes[0].legend(fontsize=6)
    common.save_plot(ctx, fig, NAME)
