# SPDX-License-Identifier: Apache-2.0
# Fig. 12-13: the knife P decomposed short (min-length AB) or long (min-convex), Q fixed, as Q is scaled.
import common

NAME = "fig12_13"
TITLE = "Fig. 12-13: knife + comb and knife + random scaled: short (min-length AB) vs long (min-convex) P"
DECOMPOSITIONS = {"short": "min-length-angle-bisector", "long": "min-convex"}
UNIONS = ["arrangement", "divide-conquer"]
KNIFE_WIDTH = 1000  # the knife's base; its apex is 10 widths above it


def measure(ctx, experiment, p, q, scale, rows):
    for kind, d in DECOMPOSITIONS.items():
        for u in UNIONS:
            common.progress(f"{NAME}: {experiment}, Q radius {scale}: {kind} ({d}), {u} union")
            row = {"experiment": experiment, "q_scale": scale, "q_scale_over_knife_width": scale / KNIFE_WIDTH,
                   "kind": kind, "decomposition_p": d, "decomposition_q": "angle-bisector", "union": u}
            row.update(common.bench_row(ctx.bench(p, q, d, "angle-bisector", union=u)))
            rows.append(row)


def run(ctx):
    rows = []
    # Fig. 12(e): P has 20 teeth (42 vertices), Q 34 vertices of horizontal and vertical teeth (a comb).
    teeth = 8 if ctx.quick else 20
    p = ctx.generate("paper-knife", teeth, ctx.seed, KNIFE_WIDTH)
    q = ctx.generate("comb", 8, ctx.seed, KNIFE_WIDTH)
    measure(ctx, f"fig12: knife {teeth} teeth + comb 32", p, q, KNIFE_WIDTH, rows)
    # Fig. 13: P has 10 teeth (22 vertices), Q is a random 40-gon of growing radius.
    p = ctx.generate("paper-knife", 6 if ctx.quick else 10, ctx.seed, KNIFE_WIDTH)
    scales = [50, 500, 5000] if ctx.quick else [20, 50, 100, 200, 500, 1000, 2000, 5000, 10000, 20000, 50000, 100000, 200000]
    for s in scales:
        q = ctx.generate("random", 20 if ctx.quick else 40, ctx.seed + 1, s)
        measure(ctx, "fig13", p, q, s, rows)
    common.write_csv(ctx, NAME, rows)
    tables(ctx, rows)
    plot(ctx, rows)


def cell(rows, **match):
    r = next((r for r in rows if all(r[k] == v for k, v in match.items())), None)
    return r if r and r["status"] == "ok" else None


def tables(ctx, rows):
    header = ["experiment", "Q radius / knife width", "P pieces short / long"]
    for u in UNIONS:
        header += [f"{u}: arr. vertices short / long", f"{u}: ms short / long"]
    body = []
    for key in dict.fromkeys((r["experiment"], r["q_scale"]) for r in rows):
        mine = [r for r in rows if (r["experiment"], r["q_scale"]) == key]
        s, l = cell(mine, kind="short", union=UNIONS[0]), cell(mine, kind="long", union=UNIONS[0])
        line = [key[0], key[1] / KNIFE_WIDTH, f"{s['pieces_p'] if s else '—'} / {l['pieces_p'] if l else '—'}"]
        for u in UNIONS:
            s, l = cell(mine, kind="short", union=u), cell(mine, kind="long", union=u)
            line += [f"{s['arrangement_vertices'] if s else '—'} / {l['arrangement_vertices'] if l else '—'}",
                     f"{common.fmt(s['ms_median']) if s else '—'} / {common.fmt(l['ms_median']) if l else '—'}"]
        body.append(line)
    common.write_table(ctx, NAME, header, body,
                       f"Q decomposed by angle-bisector throughout; median of {ctx.repeat} runs. Arrangement "
                       "vertices: the whole arrangement for the arrangement union, the largest merge's cut for "
                       "divide-conquer.")


def plot(ctx, rows):
    plt = common.pyplot()
    fig13 = [r for r in rows if r["experiment"] == "fig13" and r["status"] == "ok"]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4))
    for kind, style in (("short", "o-"), ("long", "s--")):
        for u, colour in zip(UNIONS, ("#4c72b0", "#55a868")):
            mine = sorted((r for r in fig13 if r["kind"] == kind and r["union"] == u), key=lambda r: r["q_scale"])
            xs = [r["q_scale_over_knife_width"] for r in mine]
            a1.plot(xs, [r["ms_median"] for r in mine], style, color=colour, label=f"{kind} P, {u} union")
            if u == "arrangement":
                a2.plot(xs, [r["arrangement_vertices"] for r in mine], style, color=colour, label=f"{kind} P")
    for ax in (a1, a2):
        ax.set_xscale("log")
        ax.set_xlabel("radius of Q / base width of the knife P")
        ax.legend(fontsize=8)
    a1.set_ylabel("ms (median)")
    a1.set_yscale("log")
    a2.set_ylabel("vertices of the underlying arrangement")
    fig.suptitle("Fig. 13: knife P (short = min-length AB, long = min-convex) + random Q, Q scaled")
    common.save_plot(ctx, fig, NAME)
