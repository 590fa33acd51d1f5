#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Builds everything with -O2 (library, CLI, unit/property tests, CGAL oracle), runs the concurrency tests under TSan,
# the tests and fuzz replays under ASan+UBSan, each fuzz target for a bounded time, then every test.
# MSUM_ASAN=0 skips the ASan+UBSan build and the fuzzing; MSUM_FUZZ_SECONDS (default 30) is the time
# per fuzz target, 0 skips fuzzing. Each step prints its wall time (README, "Testing").
set -euo pipefail
cd "$(dirname "$0")/.."
asan=${MSUM_ASAN:-1}
deps=(--with-cgal --with-browser)  # the browser: tests/cli/serve_page.sh (headless Chromium)
[[ "$asan" == 0 ]] || deps+=(--with-fuzz)
bash scripts/deps.sh "${deps[@]}"
step_start=$SECONDS
step() {  # step NAME: closes the previous step's timing
  echo "test.sh: $1 took $((SECONDS - step_start)) s" >&2
  step_start=$SECONDS
}
cmake -S . -B build/test -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMSUM_CGAL_ORACLE=ON -DMSUM_BUILD_BENCH=ON >/dev/null
cmake --build build/test -j"$(nproc)"
step "build/test (gcc -O2, CGAL oracle, bench)"
# Thread safety: the concurrency tests under ThreadSanitizer. Only the library and
# msum_concurrency_tests are built (no CLI, bench or oracle); any reported race fails the run.
cmake -S . -B build/tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS=-fsanitize=thread -DMSUM_BUILD_CLI=OFF >/dev/null
cmake --build build/tsan -j"$(nproc)" --target msum_concurrency_tests
TSAN_OPTIONS=halt_on_error=1 build/tsan/tests/msum_concurrency_tests
step "build/tsan and the concurrency tests"
if [[ "$asan" != 0 ]]; then
  # Memory errors, leaks and undefined behaviour: clang with ASan+UBSan, every report fatal. The same
  # build links the libFuzzer targets (-fsanitize=fuzzer-no-link adds only coverage hooks), so
  # one build serves both; no bench or CGAL oracle. It runs the unit/property tests, the CLI
  # scripts and the fuzz corpus and regression replays (docs/testing.md).
  san="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  cmake -S . -B build/asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
        -DCMAKE_CXX_FLAGS="$san -fsanitize=fuzzer-no-link" -DMSUM_BUILD_FUZZ=ON >/dev/null
  cmake --build build/asan -j"$(nproc)"
  step "build/asan (clang, ASan+UBSan, fuzz targets)"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build/asan --output-on-failure -j"$(nproc)" --timeout 1800
  step "tests under ASan+UBSan"
  bash scripts/fuzz.sh build/asan
  step "fuzzing (MSUM_FUZZ_SECONDS=${MSUM_FUZZ_SECONDS:-30} per target)"
fi
# Every other test last, so that ctest's summary closes the output.
ctest --test-dir build/test --output-on-failure -j"$(nproc)" --timeout 1800
step "tests (build/test)"
# The paper's experiments on small inputs (docs/experiments.md), so that their code cannot rot.
bash scripts/experiments/deps.sh
python3 scripts/experiments/run.py all --quick --msum build/test/msum --out build/test/experiments
step "experiments --quick (docs/experiments.md)"
