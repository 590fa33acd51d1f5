# SPDX-License-Identifier: Apache-2.0
# msum contain and msum separate: exact answers on squares, exact fits as the tight set in every
# format, --one, --direction, and errors.
source "$(dirname "$0")/common.bash"

square box.dat 0 0 4
square small.dat 0 0 2
square inner.dat 1 1 2
square far.dat 5 0 1
printf 'POLYGON ((0 0, 4 0, 4 1, 0 1, 0 0))\n' > "$TMP/bar.wkt"
run contain "$TMP/box.dat" "$TMP/small.dat" --format json; expect_rc 0 "contain"
grep -q '"outer":\[\["0","0"\],\["2","0"\],\["2","2"\],\["0","2"\]\]' "$TMP/out" || fail "contain region: $(cat "$TMP/out")"
run contain "$TMP/box.dat" "$TMP/box.dat" --format json; expect_rc 0 "exact fit"
grep -q '"points": \[\["0","0"\]\]' "$TMP/out" || fail "exact fit is the point (0, 0): $(cat "$TMP/out")"
run contain "$TMP/box.dat" "$TMP/bar.wkt" --format wkt; expect_rc 0 "exact fit wkt"
grep -q 'LINESTRING (0 0, 0 3)' "$TMP/out" || fail "bar fits along a segment: $(cat "$TMP/out")"
run contain "$TMP/box.dat" "$TMP/bar.wkt" --format geojson; expect_rc 0 "exact fit geojson"
grep -q '"msum:tight": *true' "$TMP/out" || fail "geojson tight feature"
run contain "$TMP/box.dat" "$TMP/small.dat" --format svg; expect_rc 0 "contain svg"
grep -q 'inner-fit region' "$TMP/out" || fail "contain svg legend"
run contain "$TMP/box.dat" "$TMP/small.dat"; expect_rc 0 "contain dat"
run contain "$TMP/small.dat" "$TMP/box.dat" --one; expect_rc 0 "contain --one, no fit"
grep -q '{"fits": false}' "$TMP/out" || fail "no fit: $(cat "$TMP/out")"
run contain "$TMP/box.dat" "$TMP/inner.dat" --one; expect_rc 0 "contain --one"
grep -q '{"fits": true, "placement": \["-1","-1"\]}' "$TMP/out" || fail "one placement: $(cat "$TMP/out")"
run contain "$TMP/box.dat" "$TMP/inner.dat" --one --format wkt; expect_rc 2 "contain --one --format wkt"
expect_err "--one writes json or svg, not wkt" "contain --one names the formats"
run separate "$TMP/box.dat" "$TMP/inner.dat"; expect_rc 0 "separate"
grep -q '"vector": \["-3","0"\]' "$TMP/out" || fail "separate vector: $(cat "$TMP/out")"
grep -q '"length2": "9"' "$TMP/out" || fail "separate length2"
run separate "$TMP/box.dat" "$TMP/inner.dat" --direction 1,1/2; expect_rc 0 "separate --direction"
grep -q '"vector": \["3","3/2"\]' "$TMP/out" || fail "separate along (1, 1/2): $(cat "$TMP/out")"
run separate "$TMP/box.dat" "$TMP/far.dat"; expect_rc 0 "apart"
grep -q '"overlapping": false' "$TMP/out" || fail "apart: $(cat "$TMP/out")"
run separate "$TMP/box.dat" "$TMP/inner.dat" --format svg; expect_rc 0 "separate svg"
run separate "$TMP/box.dat" "$TMP/inner.dat" --direction 0,0; expect_rc 2 "zero direction"
run separate "$TMP/box.dat" "$TMP/inner.dat" --format dat; expect_rc 2 "separate dat"
run contain "$TMP/box.dat" "$TMP/missing.dat"; expect_rc 66 "missing file"
printf '4\n0 0\n2 2\n2 0\n0 2\n' > "$TMP/bow.dat"
run separate "$TMP/box.dat" "$TMP/bow.dat"; expect_rc 3 "self-intersecting Q"
expect_err "bow.dat" "names the file"
finish
