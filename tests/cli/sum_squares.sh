# SPDX-License-Identifier: Apache-2.0
# `msum sum` on small exact inputs prints the exact expected .dat; outputs are in input units and canonical.
source "$(dirname "$0")/common.bash"
square a.dat 0 0 1
square b.dat 2 3 2
printf '1\n4\n2 3\n5 3\n5 6\n2 6\n0\n' >"$TMP/a+b.dat"

run sum "$TMP/a.dat" "$TMP/b.dat"; expect_rc 0 "sum of two squares"
expect_out_file "$TMP/a+b.dat" "unit square + 2-square at (2,3)"
[ -s "$TMP/err" ] && fail "no summary on stderr without -o: $(cat "$TMP/err")"
run sum "$TMP/b.dat" "$TMP/a.dat"; expect_rc 0 "B + A"
expect_out_file "$TMP/a+b.dat" "B + A prints the same bytes as A + B"
for d in slab angle-bisector greedy-convex; do
  run sum "$TMP/a.dat" "$TMP/b.dat" --method decomposition --decomposition "$d"
  expect_out_file "$TMP/a+b.dat" "decomposition $d"
done

# Decimal and rational input: one common grid, output back in input units.
printf '4\n0 0\n0.5 0\n0.5 0.5\n0 0.5\n' >"$TMP/half.dat"
printf '4\n0 0\n1/4 0\n1/4 1/4\n0 1/4\n' >"$TMP/quarter.dat"
printf '1\n4\n0 0\n3/4 0\n3/4 3/4\n0 3/4\n0\n' >"$TMP/half+quarter.dat"
run sum "$TMP/half.dat" "$TMP/quarter.dat"; expect_rc 0 "decimal + rational squares"
expect_out_file "$TMP/half+quarter.dat" "0.5-square + 1/4-square = 3/4-square, in input units"

# --scale fixes the grid: a finer one gives the same result; on one too coarse the sum is exact on
# the rational path (same bytes), or rounded with --snap.
run sum "$TMP/half.dat" "$TMP/quarter.dat" --scale 3; expect_rc 0 "--scale 3"
expect_out_file "$TMP/half+quarter.dat" "--scale 3 gives the same result in input units"
run sum "$TMP/half.dat" "$TMP/quarter.dat" --scale 1; expect_rc 0 "1/4 at --scale 1: the rational path"
expect_err "snap.*exact rational path" "an inexact coordinate suggests --snap and goes exact"
expect_out_file "$TMP/half+quarter.dat" "--scale 1 without --snap: the exact result"
run sum "$TMP/half.dat" "$TMP/quarter.dat" --scale 1 --snap; expect_rc 0 "--scale 1 --snap"
expect_err "snapped to the grid of 1/10\^1 input units: 3 vertices moved" "--snap reports what moved"

# An L shape (with a reflex vertex) plus a unit square: the same bytes from every decomposition.
printf '6\n0 0\n2 0\n2 1\n1 1\n1 2\n0 2\n' >"$TMP/l.dat"
printf '1\n6\n0 0\n3 0\n3 2\n2 2\n2 3\n0 3\n0\n' >"$TMP/l+a.dat"
for d in slab angle-bisector greedy-convex; do
  run sum "$TMP/l.dat" "$TMP/a.dat" --decomposition-p "$d"; expect_rc 0 "L + square ($d)"
  expect_out_file "$TMP/l+a.dat" "L + square ($d)"
done
run sum "$TMP/l.dat" "$TMP/a.dat" --decomposition slab --direction 1,0
expect_out_file "$TMP/l+a.dat" "L + square (horizontal slabs)"

# -o writes the file and prints the summary on stderr; --no-summary silences it.
run sum "$TMP/a.dat" "$TMP/b.dat" -o "$TMP/out.dat"; expect_rc 0 "sum -o"
cmp -s "$TMP/out.dat" "$TMP/a+b.dat" || fail "-o file content"
[ -s "$TMP/out" ] && fail "-o: nothing on stdout"
for field in "a\.dat" "vertices" "method +auto: decomposition \(P: none, Q: none" "pieces +P 1, Q 1; 1 convex sum" "arrangement" "output" "area +9 = 9" "time \(ms\)"; do
  expect_err "$field" "summary shows $field (two squares: one convex sum)"
done
run sum "$TMP/l.dat" "$TMP/a.dat" -o "$TMP/out.dat"; expect_rc 0 "sum -o of an L and a square"
for field in "method +auto: reduced-convolution" "convolution +[0-9]+ segments; 0 collision tests" "time \(ms\) +read [0-9.]+, convolution"; do
  expect_err "$field" "summary shows $field (an L: reduced convolution)"
done
run sum "$TMP/a.dat" "$TMP/b.dat" -o "$TMP/out.dat" --decomposition slab; expect_rc 0 "sum -o --decomposition slab"
for field in "method +decomposition \(P: slab, Q: slab; union: divide-conquer\)" "pieces +P 1, Q 1"; do
  expect_err "$field" "summary shows $field"
done
run sum "$TMP/a.dat" "$TMP/b.dat" -o "$TMP/out.dat" --no-summary; expect_rc 0 "sum -o --no-summary"
[ -s "$TMP/err" ] && fail "--no-summary prints nothing: $(cat "$TMP/err")"
run sum "$TMP/half.dat" "$TMP/quarter.dat" --summary; expect_rc 0 "sum --summary"
expect_err "area +9/16 = 0\.5625" "summary area is exact and in input units"

# -o with an extension picks the format; --format overrides it.
run sum "$TMP/a.dat" "$TMP/b.dat" -o "$TMP/out.wkt" --no-summary
grep -q "^MULTIPOLYGON (((2 3, 5 3, 5 6, 2 6, 2 3)))$" "$TMP/out.wkt" || fail "-o out.wkt writes WKT: $(cat "$TMP/out.wkt")"
run sum "$TMP/a.dat" "$TMP/b.dat" -o "$TMP/out.wkt" --format dat --no-summary
cmp -s "$TMP/out.wkt" "$TMP/a+b.dat" || fail "--format dat overrides the extension"
finish
