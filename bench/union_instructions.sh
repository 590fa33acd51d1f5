#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Instructions executed in the union stage (callgrind), of two msum builds on the same pairs: a count that machine load
# does not change, for comparing union engines on a busy machine.
#
# Usage: bench/union_instructions.sh OLD_MSUM NEW_MSUM [--union NAME]
# Runs `msum bench A B --method decomposition --repeat 1` (auto would run the reduced convolution on
# most pairs, which has no union stage) under valgrind --tool=callgrind, collecting only inside union_divide_conquer,
# union_incremental and union_of_convex, on CGAL's bench pairs and three more (the README's examples and a border).
# Prints a markdown table of millions of instructions and OLD / NEW. Needs valgrind (Debian package).
set -euo pipefail
old=$1
new=$2
shift 2
here="$(cd "$(dirname "$0")/.." && pwd)"
B="$here/tests/data/cgal/bench"
E="$here/examples"
pairs=()
for n in chain comb fork knife random random2; do pairs+=("$B/$n.dat:1 $B/$n.dat:2"); done
pairs+=("$E/knife.dat $E/star.dat" "$E/star.dat $E/star.dat" "$here/tests/data/countries/ISR.geojson $E/star.dat")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

instructions() {  # MSUM A B [args]: millions of instructions in the union stage
  local m=$1
  shift
  local method=()  # builds before --method (1929c74) always decompose
  if "$m" bench --help 2>&1 | grep -q -- "--method"; then method=(--method decomposition); fi
  valgrind --tool=callgrind --callgrind-out-file="$tmp/cg.out" --toggle-collect='msum::union_divide_conquer*' \
    --toggle-collect='msum::union_incremental*' --toggle-collect='msum::union_of_convex*' \
    "$m" bench "$@" "${method[@]}" --repeat 1 >/dev/null 2>"$tmp/cg.err"
  grep -o "Collected : [0-9]*" "$tmp/cg.err" | awk '{printf "%.1f", $3 / 1e6}'
}

echo "| pair | old M instructions | new M instructions | old / new |"
echo "| --- | ---: | ---: | ---: |"
for p in "${pairs[@]}"; do
  read -r a b <<<"$p"
  o=$(instructions "$old" "$a" "$b" "$@")
  n=$(instructions "$new" "$a" "$b" "$@")
  echo "| $(basename "$a") + $(basename "$b") | $o | $n | $(awk -v o="$o" -v n="$n" 'BEGIN { printf "%.2f", o / n }') |"
done
