# SPDX-License-Identifier: Apache-2.0
# msum sum --tight: the tight set in JSON (exact, input units), WKT, GeoJSON and SVG, and in the summary; not in dat.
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
# JSON carries the tight set by default (issue 8); --no-tight leaves it out; other formats need --tight.
run sum "$TMP/u.dat" "$TMP/sq.dat" --format json; expect_rc 0 "json without --tight"
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert len(d["tight"]["segments"]) == 1, d["tight"]' "$TMP/out" ||
  fail "--format json has the tight set by default"
run sum "$TMP/u.dat" "$TMP/sq.dat" --format json --no-tight; expect_rc 0 "--no-tight"
grep -q '"tight"' "$TMP/out" && fail "--no-tight: the JSON has no tight set"
run sum "$TMP/u.dat" "$TMP/sq.dat" --format wkt; expect_rc 0 "wkt without --tight"
grep -q "LINESTRING" "$TMP/out" && fail "wkt without --tight has no tight set"

# Every format but dat carries the tight set (DESIGN.md).
run sum "$TMP/u.dat" "$TMP/sq.dat" --tight --format wkt; expect_rc 0 "--tight --format wkt"
grep -Eq '^GEOMETRYCOLLECTION \(MULTIPOLYGON \(\(\(.*\)\)\), LINESTRING \(1\.5 1\.5, 1\.5 2\.5\)\)$' "$TMP/out" \
  || fail "wkt: a GEOMETRYCOLLECTION of the MULTIPOLYGON and the tight LINESTRING: $(cat "$TMP/out")"
run sum "$TMP/u.dat" "$TMP/sq.dat" --format wkt; expect_rc 0 "--format wkt without --tight"
grep -q '^MULTIPOLYGON' "$TMP/out" || fail "wkt without --tight stays a MULTIPOLYGON: $(cat "$TMP/out")"
run sum "$TMP/u.dat" "$TMP/sq.dat" --tight --format geojson; expect_rc 0 "--tight --format geojson"
python3 - "$TMP/out" <<'PY' || fail "geojson: the MultiPolygon first, then one LineString feature marked msum:tight"
import json, sys
fc = json.load(open(sys.argv[1]))
kinds = [(f["geometry"]["type"], f["properties"].get("msum:tight")) for f in fc["features"]]
assert kinds == [("MultiPolygon", None), ("LineString", True)], kinds
assert fc["features"][1]["geometry"]["coordinates"] == [[1.5, 1.5], [1.5, 2.5]]
PY
run sum "$TMP/u.dat" "$TMP/sq.dat" --tight --format svg; expect_rc 0 "--tight --format svg"
grep -q '<g id="tight"' "$TMP/out" || fail "svg draws the tight set"
grep -q 'tight set: 0 points, 1 segment<' "$TMP/out" || fail "svg legend counts the tight set"
run sum "$TMP/u.dat" "$TMP/sq.dat" --tight -o "$TMP/sum.wkt" --svg "$TMP/sum.svg" --no-summary; expect_rc 0 "--tight -o .wkt --svg"
grep -q 'LINESTRING' "$TMP/sum.wkt" || fail "-o sum.wkt carries the tight set"
grep -q '<g id="tight"' "$TMP/sum.svg" || fail "--svg draws the tight set"
run sum "$TMP/u.dat" "$TMP/sq.dat" --tight; expect_rc 0 "--tight --format dat"
grep -q '^1$' "$TMP/out" || fail "dat holds the polygons: $(head -3 "$TMP/out")"
expect_err "dat holds polygons only, so the tight set is not written" "dat says where the tight set went"
finish
