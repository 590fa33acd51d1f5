# SPDX-License-Identifier: Apache-2.0
# Shared plumbing of the experiments: running msum and the helpers, caching generated inputs, CSV, tables, plots.
import csv
import json
import math
import os
import subprocess
import sys
import time

# Fields of `msum bench` copied into every CSV row (docs/cli.md, "msum bench A B").
BENCH_FIELDS = [
    "ms_median", "ms_min", "ms_max", "ms_decompose", "ms_convex_sums", "ms_union", "repeat",
    "input_vertices_p", "input_vertices_q", "pieces_p", "pieces_q", "convex_sums", "input_segments",
    "arrangement_vertices", "arrangement_edges", "arrangement_faces", "union_merges",
    "output_vertices", "holes", "predicates_filtered", "predicates_exact", "constructions",
]


def progress(message):
    print(f"experiments: {message}", file=sys.stderr, flush=True)


class Context:
    """Where the tools are, where results go, and how hard to try."""

    def __init__(self, msum, gen, cgal, out, quick, seed, repeat, timeout):
        self.msum, self.gen, self.cgal = msum, gen, cgal
        self.out, self.quick, self.seed = out, quick, seed
        self.repeat, self.timeout = repeat, timeout
        self.inputs = os.path.join(out, "inputs")
        os.makedirs(self.inputs, exist_ok=True)
        self.failures = []  # (what, status) of every msum call that did not give a result
        self.root = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))

    def path(self, relative):
        """A file of the source tree."""
        return os.path.join(self.root, relative)

    def generate(self, family, size, seed, scale=None):
        """A seeded polygon from msum_experiments_gen, written once under OUT/inputs."""
        name = f"{family}-{size}-s{seed}" + (f"-x{scale}" if scale else "") + ".dat"
        target = os.path.join(self.inputs, name)
        if not os.path.exists(target):
            if not os.access(self.gen, os.X_OK):
                raise SystemExit(f"run.py: no {self.gen} (configure with -DMSUM_BUILD_BENCH=ON and build "
                                 "msum_experiments_gen)")
            args = [self.gen, family, str(size), str(seed)] + ([str(scale)] if scale else [])
            done = subprocess.run(args, capture_output=True, text=True, check=True)
            with open(target, "w", encoding="utf-8") as f:
                f.write(done.stdout)
        return target

    def bench(self, a, b, dp, dq=None, union="divide-conquer", repeat=None, extra=()):
        """One `msum bench` line as a dict; on a failure or the time limit, {"status": ...}."""
        # --method decomposition: the decompositions asked for, whatever `auto` would choose.
        args = [self.msum, "bench", a, b, "--method", "decomposition", "--union", union,
                "--repeat", str(repeat or self.repeat)]
        args += ["--decomposition", dp] if dq is None else ["--decomposition-p", dp, "--decomposition-q", dq]
        return self._bench(args + ["--timeout", str(self.timeout)] + list(extra))

    def bench_method(self, a, b, method, repeat=None):
        """`msum bench --method METHOD` (auto, reduced-convolution, full-convolution); a method this
        msum build does not have gives {"status": "not in this build"}, not a failure."""
        args = [self.msum, "bench", a, b, "--method", method, "--repeat", str(repeat or self.repeat),
                "--timeout", str(self.timeout)]
        return self._bench(args, absent_ok=True)

    def _bench(self, args, absent_ok=False):
        done = subprocess.run(args, capture_output=True, text=True)
        if absent_ok and done.returncode == 2 and "not implemented" in done.stderr:
            return {"status": "not in this build"}
        if done.returncode != 0:
            status = (f"timeout {self.timeout:g} s" if done.returncode == 5
                      else f"exit {done.returncode}: {done.stderr.strip()[:200]}")
            self.failures.append((" ".join(args[1:]), status))
            progress(f"  -> {status}")
            return {"status": status}
        result = json.loads(done.stdout)
        result["status"] = "ok"
        return result

    def decompose(self, a, method, extra=()):
        """The metrics of `msum decompose --format json`."""
        args = [self.msum, "decompose", a, "--method", method, "--format", "json",
                "--timeout", str(self.timeout)] + list(extra)
        done = subprocess.run(args, capture_output=True, text=True)
        if done.returncode != 0:
            self.failures.append((" ".join(args[1:]), f"exit {done.returncode}"))
            return {"status": f"exit {done.returncode}"}
        metrics = json.loads(done.stdout)["metrics"]
        metrics["status"] = "ok"
        return metrics

    def cgal_time(self, a, b, method, repeat=None):
        """(median ms, "ok") of a CGAL method (msum_experiments_cgal), or (None, why) without the
        helper, past the time limit (which covers all repeats) or where CGAL does not take the input
        (holes for SSAB, several polygons): CGAL's limits, not failures of the experiment."""
        if not self.cgal:
            return None, "not timed"
        try:
            done = subprocess.run([self.cgal, a, b, method, str(repeat or self.repeat)], capture_output=True,
                                  text=True, timeout=self.timeout)
        except subprocess.TimeoutExpired:
            progress(f"  -> CGAL {method}: timeout {self.timeout:g} s")
            return None, f"timeout {self.timeout:g} s"
        if done.returncode != 0:
            why = done.stderr.strip().removeprefix("msum_experiments_cgal: ") or f"exit {done.returncode}"
            progress(f"  -> CGAL {method}: {why}")
            return None, why
        return json.loads(done.stdout)["ms_median"], "ok"


# msum decomposition -> the CGAL 5.5 decomposition strategy that does the same job.
CGAL_COUNTERPARTS = {
    "slab": "cgal-vertical", "small-side-angle-bisector": "cgal-ssab", "hertel-mehlhorn": "cgal-hertel-mehlhorn",
    "naive-triangulation": "cgal-triangulation",
}


def cgal_rows(ctx, name, label, p, q, decompositions):
    """CSV rows of CGAL's whole-sum times for the counterparts of `decompositions`, plus CGAL's
    reduced convolution (no msum counterpart yet); none without the CGAL helper."""
    rows = []
    if not ctx.cgal:
        return rows
    methods = [CGAL_COUNTERPARTS[d] for d in decompositions if d in CGAL_COUNTERPARTS] + ["cgal-reduced-convolution"]
    for method in methods:
        progress(f"{name}: {label}: CGAL {method}")
        ms, status = ctx.cgal_time(p, q, method)
        rows.append({"pair": label, "decomposition": method, "union": "cgal", "status": status,
                     "ms_median": "" if ms is None else ms})
    return rows


def cgal_note(rows):
    """One sentence of CGAL's times for a table's note."""
    if not rows:
        return ""
    parts = [f"{r['decomposition'][5:]} {fmt(r['ms_median']) if r['status'] == 'ok' else r['status']}" for r in rows]
    return f" CGAL 5.5, whole sum (ms, median): {', '.join(parts)}."


def bench_row(result):
    """The common fields of a bench result, for a CSV row."""
    row = {"status": result.get("status", "ok")}
    for field in BENCH_FIELDS:
        row[field] = result.get(field, "")
    return row


def write_csv(ctx, name, rows):
    path = os.path.join(ctx.out, f"{name}.csv")
    fields = []
    for row in rows:
        fields += [k for k in row if k not in fields]
    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        writer.writerows(rows)
    progress(f"wrote {path}")
    return path


def fmt(value):
    if isinstance(value, float):
        if math.isnan(value):
            return "—"
        return f"{value:.2f}" if abs(value) < 100 else f"{value:.0f}"
    return "—" if value in ("", None) else str(value)


def write_table(ctx, name, header, rows, note=""):
    """A markdown table OUT/NAME.md (pasted into docs/experiments.md), also returned as text."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(fmt(v) for v in row) + " |" for row in rows]
    text = "\n".join(lines) + "\n" + (f"\n{note}\n" if note else "")
    with open(os.path.join(ctx.out, f"{name}.md"), "w", encoding="utf-8") as f:
        f.write(text)
    return text


def pyplot():
    """matplotlib.pyplot on the Agg backend. Debian's python3-matplotlib lives in
    /usr/lib/python3/dist-packages, which another python3 first on PATH (pyenv, a venv) does not
    search: add it then."""
    try:
        import matplotlib
    except ImportError:
        sys.path.append("/usr/lib/python3/dist-packages")
        import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save_plot(ctx, fig, name):
    path = os.path.join(ctx.out, f"{name}.png")
    fig.savefig(path, dpi=110, bbox_inches="tight")
    pyplot().close(fig)
    progress(f"wrote {path}")
    return path


class Timer:
    def __init__(self):
        self.start = time.monotonic()

    def seconds(self):
        return time.monotonic() - self.start
