#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Reproduces the table of the paper's Fig. 5(e) on examples/fig5.dat: now the fig05 experiment of
# scripts/experiments/run.py (docs/experiments.md), which writes the table, a CSV and a plot.
# For the naive triangulation, the minimum sum-of-squared-degrees triangulation and the minimum
# convex decomposition: the sum of squared degrees, the piece count, the maximum degree and the
# time of the sum with the convex 4-gon examples/fig5_q.dat under each union (msum bench, median
# of REPEAT runs, at least 21). Usage: scripts/fig5.sh [BUILD_DIR] [REPEAT]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
repeat=${2:-51}
if [[ ! -x "$build/msum" ]]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DMSUM_BUILD_TESTS=OFF >/dev/null
  cmake --build "$build" -j"$(nproc)" --target msum_cli >/dev/null
fi
python3 scripts/experiments/run.py fig05 --msum "$build/msum" --repeat "$repeat" --cgal none \
  --out "$build/experiments-fig5" 2>/dev/null
cat "$build/experiments-fig5/fig05.md"
