# SPDX-License-Identifier: Apache-2.0
# First-run rough edges: messages name what is wrong, usage errors carry "msum:", the summary stays
# short, -o with an unknown extension is refused, closed .dat rings and unclosed WKT rings, grid notes.
source "$(dirname "$0")/common.bash"
square a.dat 0 0 1
square b.dat 0 0 2
A=$TMP/a.dat
B=$TMP/b.dat
STAR=$DATA/../../examples/star.dat

# An unknown command names itself; every usage error starts with "msum: ".
run frobnicate "$A"; expect_rc 2 "unknown command"
expect_err "^msum: unknown command 'frobnicate'" "unknown command names itself"
expect_err "sum, decompose, bench" "unknown command lists the commands"
for args in "sum $A" "sum $A $B --no-such-option" "sum $A $B --format png" "decompose $A" "bench $A $B --repeat 0" ""; do
  # shellcheck disable=SC2086
  run $args
  expect_rc 2 "usage error: msum $args"
  head -1 "$TMP/err" | grep -q '^msum: ' || fail "usage error 'msum $args' starts with 'msum: ': $(head -3 "$TMP/err")"
done

# The summary prints a long exact area as a double and its digit count; --exact-area prints it all.
run sum "$STAR" "$STAR" --summary; expect_rc 0 "star + star"
area_line=$(grep '^  area' "$TMP/err")
[ "${#area_line}" -lt 160 ] || fail "summary area line is short: ${#area_line} characters"
echo "$area_line" | grep -Eq 'area +[0-9.e+-]+ \(exact: p/q of [0-9,]+ digits / [0-9,]+ digits; --exact-area prints it\)$' \
  || fail "summary area gives a double and the digit counts: $area_line"
run sum "$STAR" "$STAR" --summary --exact-area; expect_rc 0 "star + star --exact-area"
long_line=$(grep '^  area' "$TMP/err")
[ "${#long_line}" -gt 200 ] || fail "--exact-area prints the whole fraction: ${#long_line} characters"
echo "$long_line" | grep -Eq '^  area +[0-9]+/[0-9]+ = [0-9.e+-]+$' || fail "--exact-area prints p/q = double"
run sum "$A" "$B" --summary; expect_rc 0 "short area"
expect_err "area +9 = 9$" "a short exact area is printed as before"

# -o with an extension that names no format is an error, not silent dat; no extension still means dat.
run sum "$A" "$B" -o "$TMP/x.txt"; expect_rc 2 "-o x.txt"
expect_err "^msum: cannot tell the output format .*x\.txt.*\.txt.*--format" "-o x.txt says to give --format"
[ -e "$TMP/x.txt" ] && fail "-o x.txt writes nothing"
run sum "$A" "$B" -o "$TMP/x.txt" --format wkt --no-summary; expect_rc 0 "-o x.txt --format wkt"
grep -q '^MULTIPOLYGON' "$TMP/x.txt" || fail "--format wkt wins over the extension"
run sum "$A" "$B" -o "$TMP/X.WKT" --no-summary; expect_rc 0 "-o X.WKT"
grep -q '^MULTIPOLYGON' "$TMP/X.WKT" || fail "the extension is matched in any case"
run sum "$A" "$B" -o "$TMP/noext" --no-summary; expect_rc 0 "-o without an extension"
head -1 "$TMP/noext" | grep -qx 1 || fail "-o without an extension writes dat"
run decompose "$A" --method slab -o "$TMP/p.png"; expect_rc 2 "decompose -o p.png"

# A .dat ring written closed (last vertex = first) gets a hint.
printf '5\n0 0\n4 0\n4 4\n0 4\n0 0\n' >"$TMP/closed.dat"
run sum "$TMP/closed.dat" "$B"; expect_rc 3 "closed .dat ring"
expect_err "closed\.dat: polygon 0, ring 0, vertex 4: zero-length edge.*\.dat rings are not closed.*drop the last vertex" \
  "closed .dat ring: the hint"
run sum "$DATA/bad/zero-length-edge.dat" "$B"; expect_rc 3 "zero-length edge elsewhere"
grep -q "not closed" "$TMP/err" && fail "no closing hint for a zero-length edge in the middle: $(cat "$TMP/err")"

# A WKT ring that does not repeat its first vertex is closed, with a note.
run sum "$DATA/lenient/unclosed-ring.wkt" "$B"; expect_rc 0 "unclosed WKT ring"
expect_err "^msum: note: .*unclosed-ring\.wkt: polygon 0, ring 0: ring 0 is not closed.*closed it" "unclosed WKT: the note"
printf 'POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0))\n' >"$TMP/closed.wkt"
cmp -s "$TMP/out" <("$MSUM" sum "$TMP/closed.wkt" "$B" 2>/dev/null) || fail "unclosed and closed WKT give the same sum"

# Grid notes: the error in one input is told on its own grid, not at the other input's scale.
printf '4\n0 0\n4 0\n4 0\n0 4\n' >"$TMP/int-bad.dat"
printf '4\n0 0\n0.25 0\n0.25 0.25\n0 0.25\n' >"$TMP/quarter.dat"
run sum "$TMP/int-bad.dat" "$TMP/quarter.dat"; expect_rc 3 "integer input with a defect, decimal partner"
expect_err "int-bad\.dat: .*\(4, 0\)" "the defect is told in the file's own coordinates"
grep -q "10\^2" "$TMP/err" && fail "the other input's scale is not mentioned: $(cat "$TMP/err")"
printf '4\n0 0\n0.4 0\n0.4 0\n0 0.4\n' >"$TMP/tenth-bad.dat"
run sum "$TMP/tenth-bad.dat" "$TMP/quarter.dat"; expect_rc 3 "decimal input with a defect, finer partner"
expect_err "\(4, 0\).*input multiplied by 10\^1\)" "the defect at the file's own scale 10^1"

# "--snap would round to a coarser grid" only when it would help.
printf '3\n0 0\n2147483.6475 0\n0 1\n' >"$TMP/fine.dat"
# Out of range on every grid: computed exactly on the rational path (no exit 4), with a note that
# says why, and the snap hint only where snapping would help.
run sum "$TMP/fine.dat" "$B"; expect_rc 0 "fine grid out of range: the rational path"
expect_err "outside the exact range.*--snap would round to a coarser grid.*exact rational path" "the snap hint where snapping helps"
run sum "$TMP/fine.dat" "$B" --snap; expect_rc 0 "--snap helps"
printf '3\n0 0\n3000000000.5 0\n0 1\n' >"$TMP/huge.dat"
run sum "$TMP/huge.dat" "$B"; expect_rc 0 "out of range at every scale: the rational path"
grep -q -- "--snap would" "$TMP/err" && fail "no snap hint when snapping cannot help: $(cat "$TMP/err")"
expect_err "outside the range even unscaled" "says why snapping cannot help"

# Plural grammar.
printf '4\n0 0 100 0 100 100 0 100\n1\n4\n10 10 10 90 90 90 90 10\n' >"$TMP/frame.dat"
run sum "$A" "$TMP/frame.dat" --decomposition none; expect_rc 2 "none with one hole"
expect_err "has 4 reflex vertices and 1 hole$" "one hole, not 1 holes"
printf '{"type":"FeatureCollection","features":[{"type":"Feature","properties":{},"geometry":{"type":"Polygon","coordinates":[[[0,0],[1,0],[0,1],[0,0]]]}}]}\n' >"$TMP/one.geojson"
run sum "$TMP/one.geojson" "$B" --feature 3; expect_rc 2 "feature beyond the collection"
expect_err "has 1 feature$" "one feature, not 1 features"
finish
