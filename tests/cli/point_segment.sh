# SPDX-License-Identifier: Apache-2.0
# `msum sum` with a point or a segment operand (WKT POINT / two-point LINESTRING, GeoJSON Point /
# LineString): exact results in input units, the rod's tight set, and the errors around them.
source "$(dirname "$0")/common.bash"
printf 'MULTIPOLYGON (((0 0, 2 0, 2 2, 0 2, 0 0)), ((3 0, 5 0, 5 2, 3 2, 3 0)))\n' >"$TMP/gap.wkt"
printf 'LINESTRING (0 0, 1 0)\n' >"$TMP/rod.wkt"
printf '{"type": "Feature", "geometry": {"type": "LineString", "coordinates": [[0, 0], [0.5, 0]]}}\n' >"$TMP/short.geojson"
printf 'POINT (1.5 -2)\n' >"$TMP/pt.wkt"
printf '{"type": "Point", "coordinates": [1.5, -2]}\n' >"$TMP/pt.geojson"

# A rod exactly as long as the gap: one rectangle, and the gap's line is tight.
run sum "$TMP/gap.wkt" "$TMP/rod.wkt" --format json; expect_rc 0 "gap + rod"
python3 - "$TMP/out" <<'PY' || fail "gap + rod: json"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["polygons"] == [{"outer": [["0", "0"], ["6", "0"], ["6", "2"], ["0", "2"]], "holes": []}], d["polygons"]
assert d["area"] == "12", d["area"]
assert d["tight"] == {"points": [], "segments": [[["3", "0"], ["3", "2"]]]}, d["tight"]
PY
# Either order, any format; the rod first gives the same polygons.
run sum "$TMP/rod.wkt" "$TMP/gap.wkt" --format wkt; expect_rc 0 "rod + gap"
grep -qx 'MULTIPOLYGON (((0 0, 6 0, 6 2, 0 2, 0 0)))' "$TMP/out" || fail "rod + gap: $(cat "$TMP/out")"
# A shorter rod (GeoJSON, decimals): two rectangles, nothing tight.
run sum "$TMP/gap.wkt" "$TMP/short.geojson" --format wkt --tight; expect_rc 0 "gap + short rod"
grep -qx 'GEOMETRYCOLLECTION (MULTIPOLYGON (((0 0, 2.5 0, 2.5 2, 0 2, 0 0)), ((3 0, 5.5 0, 5.5 2, 3 2, 3 0))))' "$TMP/out" ||
  fail "gap + short rod: $(cat "$TMP/out")"
# A point translates, exactly, from WKT and from GeoJSON alike.
for p in pt.wkt pt.geojson; do
  run sum "$TMP/gap.wkt" "$TMP/$p" --format dat; expect_rc 0 "gap + $p"
  grep -q '^3/2 -2$' "$TMP/out" || fail "gap + $p: $(cat "$TMP/out")"
done
# The summary and the SVG picture.
run sum "$TMP/gap.wkt" "$TMP/rod.wkt" -o "$TMP/sum.svg"; expect_rc 0 "svg"
expect_err 'the segment 0 0 to 1 0' "summary names the segment"
grep -q '<svg' "$TMP/sum.svg" || fail "no svg written"

# Errors: three points, two operands without interior, EMPTY, other commands.
printf 'LINESTRING (0 0, 1 0, 2 2)\n' >"$TMP/three.wkt"
run sum "$TMP/gap.wkt" "$TMP/three.wkt"; expect_rc 2 "a three-point LINESTRING"
expect_err 'three.wkt: a LINESTRING operand is a segment: exactly two points, found 3' "three points"
run sum "$TMP/rod.wkt" "$TMP/pt.wkt"; expect_rc 2 "rod + point"
expect_err 'at least one must be a polygon set' "rod + point"
printf 'POINT EMPTY\n' >"$TMP/empty.wkt"
run sum "$TMP/gap.wkt" "$TMP/empty.wkt"; expect_rc 3 "POINT EMPTY"
expect_err 'empty.wkt: the geometry is EMPTY' "POINT EMPTY"
run boolean "$TMP/gap.wkt" "$TMP/rod.wkt" --op union; expect_rc 2 "boolean with a rod"
expect_err 'rod.wkt: a point or a segment .* only summed with a polygon set' "boolean with a rod"
run decompose "$TMP/rod.wkt" --method slab; expect_rc 2 "decompose a rod"
finish
