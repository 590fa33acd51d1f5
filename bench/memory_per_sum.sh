#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# Peak heap of one sum, old binary against new, on the union comparison's nine pairs: valgrind
# massif's peak mem_heap_B of `msum bench A B --repeat 1 ...` minus the same binary's peak for
# `msum --version` (the CLI's own heap), and the new binary's `--heap` (heap_peak_bytes).
# Usage: bash bench/memory_per_sum.sh OLD_MSUM NEW_MSUM [extra options for both benches]
# (from the repository root; e.g. OLD options none, NEW `--method decomposition` when OLD's
# default was the decomposition method).
set -euo pipefail
old=$1 new=$2
shift 2
D=tests/data/cgal/bench
peak() { valgrind --tool=massif --massif-out-file=/tmp/msum_massif.out "$@" >/dev/null 2>&1; grep mem_heap_B /tmp/msum_massif.out | sed 's/mem_heap_B=//' | sort -n | tail -1; }
base_old=$(peak "$old" --version)
base_new=$(peak "$new" --version)
echo "msum --version: old $base_old B, new $base_new B"
echo "| pair | old | new | new --heap | new / old |"
echo "| --- | ---: | ---: | ---: | ---: |"
for pair in "$D/chain.dat:1 $D/chain.dat:2" "$D/comb.dat:1 $D/comb.dat:2" "$D/fork.dat:1 $D/fork.dat:2" \
  "$D/knife.dat:1 $D/knife.dat:2" "$D/random.dat:1 $D/random.dat:2" "$D/random2.dat:1 $D/random2.dat:2" \
  "examples/knife.dat examples/star.dat" "examples/star.dat examples/star.dat" \
  "tests/data/countries/ISR.geojson examples/star.dat"; do
  # shellcheck disable=SC2086
  o=$(( $(peak "$old" bench $pair --repeat 1) - base_old ))
  # shellcheck disable=SC2086
  n=$(( $(peak "$new" bench $pair --repeat 1 "$@") - base_new ))
  # shellcheck disable=SC2086
  h=$("$new" bench $pair --repeat 1 --heap "$@" | python3 -c 'import json,sys; print(json.load(sys.stdin)["heap_peak_bytes"])')
  echo "| $pair | $o | $n | $h | $(python3 -c "print(f'{$n / $o:.2f}')") |"
done
