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
        self.root = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))

    def path(self, relative):
        """A file of the source tree."""
        return os.path.join(self.root, relative)

    def generate(self, family, size, seed, scale=None):
        """A seeded polygon from msum_experiments_gen, written once under OUT/inputs."""
        name = f"{family}-{size}-s{seed}" + (f"-x{scale}" if scale else "") + ".dat"
        target = os.path.join(self.inputs, name)
        if not os.path.exists(target):
            args = [self.gen, family, str(size), str(seed)] + ([str(scale)] if scale else [])
            done = subprocess.run(args, capture_output=True, text=True, check=True)
            with open(target, "w", encoding="utf-8") as f:
                f.write(done.stdout)
        return target

    def bench(self, a, b, dp, dq=None, union="divide-conquer", repeat=None, extra=()):
        """One `msum bench` line as a dict; on a failure or the time limit, {"status": ...}."""
        args = [self.msum, "bench", a, b, "--union", union, "--repeat", str(repeat or self.repeat)]
        args += ["--decomposition", dp] if dq is None else ["--decomposition-p", dp, "--decomposition-q", dq]
        args += ["--timeout", str(self.timeout)] + list(extra)
        done = subprocess.run(args, capture_output=True, text=True)
        if done.returncode == 5:
            return {"status": f"timeout {self.timeout} s"}
        if done.returncode != 0:
            return {"status": f"exit {done.returncode}: {done.stderr.strip()[:200]}"}
        result = json.loads(done.stdout)
        result["status"] = "ok"
        return result

    def decompose(self, a, method, extra=()):
        """The metrics of `msum decompose --format json`."""
        args = [self.msum, "decompose", a, "--method", method, "--format", "json",
                "--timeout", str(self.timeout)] + list(extra)
        done = subprocess.run(args, capture_output=True, text=True)
        if done.returncode != 0:
            return {"status": f"exit {done.returncode}"}
        metrics = json.loads(done.stdout)["metrics"]
        metrics["status"] = "ok"
        return metrics

    def cgal_time(self, a, b, method, repeat=None):
        """Median ms of a CGAL method (msum_experiments_cgal), or None without the helper."""
        if not self.cgal:
            return None
        done = subprocess.run([self.cgal, a, b, method, str(repeat or self.repeat)], capture_output=True, text=True,
                              timeout=max(60, 20 * self.timeout))
        if done.returncode != 0:
            return None
        return json.loads(done.stdout)["ms_median"]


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
