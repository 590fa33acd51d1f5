#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Runs every libFuzzer target of tests/fuzz for a bounded time (docs/testing.md); a crash, leak, sanitizer report or hang fails.
# Usage: scripts/fuzz.sh [BUILD_DIR [TARGET...]]. BUILD_DIR (default build/asan) must be configured
# with clang and -DMSUM_BUILD_FUZZ=ON, as scripts/test.sh does. MSUM_FUZZ_SECONDS (default 30) is
# the time per target; 0 skips fuzzing. New inputs go to BUILD_DIR/fuzz/corpus/TARGET (kept between
# runs), crashes to BUILD_DIR/fuzz/artifacts/TARGET/: copy one into tests/fuzz/regress/TARGET/
# under a name that says what broke, once it is fixed.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/asan}
shift || true
seconds=${MSUM_FUZZ_SECONDS:-30}
if [[ "$seconds" == 0 ]]; then
  echo "fuzz: skipped (MSUM_FUZZ_SECONDS=0)"
  exit 0
fi
targets=("$@")
((${#targets[@]})) || targets=(read_dat read_wkt read_geojson validate decompose sum boolean)
status=0
for t in "${targets[@]}"; do
  bin="$build/tests/fuzz/msum_fuzz_$t"
  [[ -x "$bin" ]] || { echo "fuzz: $bin is missing (configure with clang and -DMSUM_BUILD_FUZZ=ON)" >&2; exit 2; }
  work="$build/fuzz/corpus/$t"
  artifacts="$build/fuzz/artifacts/$t/"
  mkdir -p "$work" "$artifacts"
  inputs=("$work" tests/fuzz/corpus/"$t")
  [[ -d tests/fuzz/regress/$t ]] && inputs+=(tests/fuzz/regress/"$t")
  # Readers take up to 2 KB of text (read_target.hpp); the binary targets read under 160 bytes.
  opts=(-max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$artifacts")
  case "$t" in
    read_*) opts+=(-max_len=2048 -dict=tests/fuzz/dict/"$t".dict) ;;
    *) opts+=(-max_len=160) ;;
  esac
  log="$build/fuzz/$t.log"
  start=$SECONDS
  if "$bin" "${opts[@]}" "${inputs[@]}" >"$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
    echo "fuzz: $t ok ($runs runs in $((SECONDS - start)) s)"
  else
    echo "fuzz: $t FAILED after $((SECONDS - start)) s; the input is in $artifacts; log $log:" >&2
    grep -v '^#[0-9]' "$log" | tail -40 >&2
    status=1
  fi
done
exit $status
