#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The main job: builds msum and sums the paper's knife with a star polygon (bundled data),
# writing the exact result, a picture and a one-screen summary to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DMSUM_BUILD_TESTS=OFF >/dev/null
cmake --build build/release -j"$(nproc)" --target msum_cli
mkdir -p out
./build/release/msum sum examples/knife.dat examples/star.dat --decomposition angle-bisector \
  -o out/knife+star.dat --svg out/knife+star.svg --summary
echo "wrote out/knife+star.dat (exact) and out/knife+star.svg"
