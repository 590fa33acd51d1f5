# SPDX-License-Identifier: Apache-2.0
# Every output format of `sum` and `decompose` is well formed (JSON and SVG parsed by python3) and exact where promised.
source "$(dirname "$0")/common.bash"
printf '6\n0 0\n2 0\n2 1\n1 1\n1 2\n0 2\n' >"$TMP/l.dat"
printf '4\n0 0\n0.5 0\n0.5 0.5\n0 0.5\n' >"$TMP/half.dat"

run sum "$TMP/l.dat" "$TMP/half.dat" --format json; expect_rc 0 "json"
python3 - "$TMP/out" <<'PY' || fail "json output"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["area"] == "21/4", d["area"]
assert d["polygons"][0]["outer"][0] == ["0", "0"], d["polygons"][0]["outer"]
assert ["5/2", "0"] in d["polygons"][0]["outer"], d["polygons"][0]["outer"]
for k in ["pieces_p", "pieces_q", "convex_sums", "arrangement_vertices", "arrangement_edges", "output_vertices",
          "holes", "ms_union", "predicates_filtered", "predicates_exact"]:
    assert k in d["stats"], k
PY

run sum "$TMP/l.dat" "$TMP/half.dat" --format geojson; expect_rc 0 "geojson"
python3 - "$TMP/out" <<'PY' || fail "geojson output"
import json, sys
d = json.load(open(sys.argv[1]))
g = d["features"][0]["geometry"]
assert g["type"] == "MultiPolygon"
ring = g["coordinates"][0][0]
assert ring[0] == ring[-1] == [0, 0], ring
assert [2.5, 0] in ring, ring
PY

run sum "$TMP/l.dat" "$TMP/half.dat" --format wkt; expect_rc 0 "wkt"
grep -q "^MULTIPOLYGON (((0 0, 2.5 0, " "$TMP/out" || fail "wkt output: $(cat "$TMP/out")"

run sum "$TMP/l.dat" "$TMP/half.dat" --format svg --union arrangement; expect_rc 0 "svg"
python3 - "$TMP/out" <<'PY' || fail "svg output (the arrangement layer needs --union arrangement)"
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
ns = "{http://www.w3.org/2000/svg}"
ids = {p.get("id") for p in root.iter(ns + "path")}
assert {"sum", "p", "q", "arrangement"} <= ids, ids
assert next(p for p in root.iter(ns + "path") if p.get("id") == "sum").get("fill-rule") == "evenodd"
text = " ".join(t.text for t in root.iter(ns + "text"))
assert "P + Q: 1 polygon" in text, text
PY
run sum "$TMP/l.dat" "$TMP/half.dat" --svg "$TMP/pic.svg"; expect_rc 0 "--svg"
grep -q "</svg>" "$TMP/pic.svg" || fail "--svg writes a picture"
run sum "$TMP/l.dat" "$TMP/half.dat" --format svg
cp "$TMP/out" "$TMP/svg1"
run sum "$TMP/l.dat" "$TMP/half.dat" --format svg
expect_out_file "$TMP/svg1" "svg output is deterministic"

# decompose: dat is the piece count then each piece; json carries the metrics; metrics go to stderr.
run decompose "$TMP/l.dat" --method greedy-convex; expect_rc 0 "decompose dat"
[ "$(head -1 "$TMP/out")" = 2 ] || fail "decompose dat starts with the piece count 2: $(cat "$TMP/out")"
expect_err "^pieces: 2$" "decompose prints the piece count on stderr"
expect_err "^reflex_vertices: 1$" "decompose prints metrics on stderr"
run decompose "$TMP/l.dat" --method slab -o "$TMP/pieces.json"; expect_rc 0 "decompose -o json"
grep -q "^pieces: 2$" "$TMP/out" || fail "decompose -o prints the metrics on stdout"
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert len(d["pieces"]) == d["metrics"]["pieces"] == 2' \
  "$TMP/pieces.json" || fail "decompose json"
for f in wkt svg geojson; do
  run decompose "$TMP/half.dat" --method angle-bisector --format $f; expect_rc 0 "decompose --format $f"
done
run decompose "$TMP/half.dat" --method angle-bisector
printf '1\n4\n0 0\n1/2 0\n1/2 1/2\n0 1/2\n' >"$TMP/half-pieces.dat"
expect_out_file "$TMP/half-pieces.dat" "a convex input is one piece, in input units"
finish
