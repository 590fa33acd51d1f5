#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Builds everything with -O2 (library, CLI, unit/property tests, CGAL oracle) and runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh --with-cgal
cmake -S . -B build/test -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMSUM_CGAL_ORACLE=ON -DMSUM_BUILD_BENCH=ON >/dev/null
cmake --build build/test -j"$(nproc)"
ctest --test-dir build/test --output-on-failure -j"$(nproc)" --timeout 1800
