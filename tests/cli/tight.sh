# SPDX-License-Identifier: Apache-2.0
# msum sum --tight: the exact tight set in JSON (input units) and in the summary.
source "$(dirname "$0")/common.bash"

# A U whose slot is exactly as wide as the square, in decimal units (scale 10^1).
printf '8\n0 0\n3 0\n3 2\n2 2\n2 1\n1 1\n1 2\n0 2\n' > "$TMP/u.dat"
printf '4\n-0.5 -0.5\n0.5 -0.5\n0.5 0.5\n-0.5 0.5\n' > "$TMP/sq.dat"
for d in slab angle-bisector greedy-convex; do
  run sum "$TMP/u.dat" "$TMP/sq.dat" --tight --format json --decomposition $d --summary; expect_rc 0 "--tight ($d)"
  grep -q '"tight": {"points": \[\], "segments": \[\[\["3/2","3/2"\],\["3/2","5/2"\]\]\]}' "$TMP/out" \
    || fail "tight segment from (3/2,3/2) to (3/2,5/2) in input units ($d): $(grep tight "$TMP/out")"
  expect_err "tight set +0 points, 1 segment" "summary counts the tight set ($d)"
done
run sum "$TMP/u.dat" "$TMP/sq.dat" --format json; expect_rc 0 "no --tight"
grep -q '"tight"' "$TMP/out" && fail "without --tight the JSON has no tight set"
finish
