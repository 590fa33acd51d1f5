# SPDX-License-Identifier: Apache-2.0
# msum boolean: every op on squares (exact output in input units), degenerate parts, results fed back, errors.
source "$(dirname "$0")/common.bash"

square a.dat 0 0 2
square b.dat 1 1 2
square c.dat 2 0 2   # shares the edge x = 2 with a
run boolean "$TMP/a.dat" "$TMP/b.dat" --op intersection; expect_rc 0 "intersection"
printf '1\n4\n1 1\n2 1\n2 2\n1 2\n0\n' > "$TMP/expect"
expect_out_file "$TMP/expect" "intersection of overlapping squares"
for op in union difference xor; do
  run boolean "$TMP/a.dat" "$TMP/b.dat" --op $op --format json; expect_rc 0 "$op"
done
run boolean "$TMP/a.dat" "$TMP/b.dat" --op union --format json
grep -q '"area": "7"' "$TMP/out" || fail "union area 7: $(grep area "$TMP/out")"
run boolean "$TMP/a.dat" "$TMP/c.dat" --op intersection --format json; expect_rc 0 "edge contact"
grep -q '"polygons": \[\]' "$TMP/out" || fail "edge contact: no polygons"
grep -q '"segments": \[\[\["2","0"\],\["2","2"\]\]\]' "$TMP/out" || fail "edge contact: the shared segment: $(cat "$TMP/out")"
# Decimal units: the result comes back in input units, exactly.
printf '4\n0 0\n0.5 0\n0.5 0.5\n0 0.5\n' > "$TMP/h.dat"
run boolean "$TMP/a.dat" "$TMP/h.dat" --op difference --format json; expect_rc 0 "decimal input"
grep -q '"area": "15/4"' "$TMP/out" || fail "difference area 15/4: $(grep area "$TMP/out")"
# A result is an input: union written as dat, read back.
run boolean "$TMP/a.dat" "$TMP/b.dat" --op union -o "$TMP/u.dat"; expect_rc 0 "union to file"
run boolean "$TMP/u.dat" "$TMP/c.dat" --op union --format json; expect_rc 0 "result fed back"
grep -q '"area": "10"' "$TMP/out" || fail "fed-back union area 10: $(grep area "$TMP/out")"
# Errors as for sum.
run boolean "$TMP/a.dat" "$TMP/b.dat" --op minus; expect_rc 2 "unknown op"
expect_err "unknown --op 'minus'" "unknown op named"
printf '4\n0 0\n2 2\n2 0\n0 2\n' > "$TMP/bow.dat"
run boolean "$TMP/bow.dat" "$TMP/b.dat" --op union; expect_rc 3 "self-intersecting input"
run bench "$TMP/a.dat" "$TMP/b.dat" --op xor --repeat 2; expect_rc 0 "bench --op"
grep -q '"op":"xor"' "$TMP/out" || fail "bench --op prints the op"
grep -q '"area":"6"' "$TMP/out" || fail "bench --op xor area 6: $(cat "$TMP/out")"
finish
