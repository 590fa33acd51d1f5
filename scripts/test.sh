#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Builds everything with -O2 (library, CLI, unit/property tests, CGAL oracle), runs the concurrency tests under TSan, then every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh --with-cgal
cmake -S . -B build/test -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMSUM_CGAL_ORACLE=ON -DMSUM_BUILD_BENCH=ON >/dev/null
cmake --build build/test -j"$(nproc)"
# Thread safety: the concurrency tests under ThreadSanitizer. Only the library and
# msum_concurrency_tests are built (no CLI, bench or oracle); any reported race fails the run.
cmake -S . -B build/tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS=-fsanitize=thread -DMSUM_BUILD_CLI=OFF >/dev/null
cmake --build build/tsan -j"$(nproc)" --target msum_concurrency_tests
TSAN_OPTIONS=halt_on_error=1 build/tsan/tests/msum_concurrency_tests
# Every other test last, so that ctest's summary closes the output.
ctest --test-dir build/test --output-on-failure -j"$(nproc)" --timeout 1800
