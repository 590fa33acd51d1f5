# SPDX-License-Identifier: Apache-2.0
# Reruns the experiments of Agarwal, Flato & Halperin (2002) with msum: one CSV, one PNG and one table per experiment.
"""Usage: python3 scripts/experiments/run.py NAME|all [--out DIR] [--quick] [--msum PATH] [--seed N]
                                          [--repeat K] [--timeout S] [--cgal PATH|none]

NAME is one of the experiments listed by --list (or several, comma-separated; a figure number
such as fig13 names the experiment that contains it). Results go to DIR
(default out/experiments): NAME.csv (raw measurements), NAME.png (the plot) and NAME.md (the table
of docs/experiments.md), generated inputs under DIR/inputs. --quick runs small inputs with one
repeat, for CI. msum_experiments_gen (and msum_experiments_cgal, if it was built with
MSUM_CGAL_ORACLE) are looked up in bench/experiments/ next to the msum binary. Progress goes to
stderr. See docs/experiments.md.
"""
import argparse
import os
import sys

import common
import convolution
import covering
import fig05
import fig07_10
import fig11
import fig12_13
import fig14
import fig15
import fig16
import mixed_cost

EXPERIMENTS = {m.NAME: m for m in [fig05, fig07_10, fig11, fig12_13, fig14, fig15, fig16, mixed_cost, covering, convolution]}
# The paper's figure numbers, for those who ask for one figure of a combined experiment.
ALIASES = {"fig5": "fig05", "fig7": "fig07_10", "fig8": "fig07_10", "fig9": "fig07_10", "fig10": "fig07_10",
           "fig07": "fig07_10", "fig08": "fig07_10", "fig09": "fig07_10", "fig12": "fig12_13", "fig13": "fig12_13",
           "mixed": "mixed_cost", "question3": "covering"}


def main():
    parser = argparse.ArgumentParser(usage=__doc__)
    parser.add_argument("name", nargs="?", default="all")
    parser.add_argument("--out", default="out/experiments")
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--msum", default="build/release/msum")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--repeat", type=int, default=None, help="runs per measurement (default 5, 1 with --quick)")
    parser.add_argument("--timeout", type=float, default=None, help="seconds per msum call (default 120, 20 quick)")
    parser.add_argument("--cgal", default=None, help="msum_experiments_cgal, or 'none' to skip CGAL")
    parser.add_argument("--list", action="store_true")
    args = parser.parse_args()
    if args.list:
        for name, module in EXPERIMENTS.items():
            print(f"{name}: {module.TITLE}")
        return 0
    names = list(EXPERIMENTS) if args.name == "all" else [ALIASES.get(n, n) for n in args.name.split(",")]
    names = list(dict.fromkeys(names))
    unknown = [n for n in names if n not in EXPERIMENTS]
    if unknown:
        print(f"run.py: unknown experiment {', '.join(unknown)} (the experiments: {', '.join(EXPERIMENTS)})",
              file=sys.stderr)
        return 2
    msum = os.path.abspath(args.msum)
    if not os.access(msum, os.X_OK):
        print(f"run.py: no msum binary at {msum} (build it, or pass --msum PATH)", file=sys.stderr)
        return 2
    tools = os.path.join(os.path.dirname(msum), "bench", "experiments")
    gen = os.path.join(tools, "msum_experiments_gen")  # checked when first needed (fig05 does without)
    cgal = args.cgal if args.cgal else os.path.join(tools, "msum_experiments_cgal")
    if cgal == "none" or not os.access(cgal, os.X_OK):
        cgal = None
    repeat = args.repeat or (1 if args.quick else 5)
    timeout = args.timeout or (20 if args.quick else 120)
    ctx = common.Context(msum, gen, cgal, os.path.abspath(args.out), args.quick, args.seed, repeat, timeout)
    common.progress(f"msum {msum}; CGAL {'helper ' + cgal if cgal else 'not timed'}; seed {args.seed}; "
                    f"repeat {repeat}; out {ctx.out}")
    total = common.Timer()
    for name in names:
        timer = common.Timer()
        common.progress(f"{name}: start")
        EXPERIMENTS[name].run(ctx)
        common.progress(f"{name}: done in {timer.seconds():.1f} s")
    common.progress(f"all done in {total.seconds():.1f} s")
    # Timeouts are results of a full run (a slow dynamic program); with --quick, or any other
    # failure, something broke.
    broken = [f for f in ctx.failures if args.quick or not f[1].startswith("timeout")]
    for what, status in ctx.failures:
        common.progress(f"{'FAILED' if (what, status) in broken else 'timed out'}: msum {what}: {status}")
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main())
