# SPDX-License-Identifier: Apache-2.0
# --feature SEL picks a feature of a GeoJSON FeatureCollection by 0-based index or by KEY=VALUE (a
# property); a selector that matches none, or several, or is malformed exits 2 and says why.
source "$(dirname "$0")/common.bash"
SHAPES=$DATA/../../examples/shapes.geojson
B=$DATA/../../examples/fig5_q.dat

# area SPEC... : the exact area msum sum prints for the arguments.
area() { "$MSUM" sum "$@" --format json | sed -n 's/^  "area": "\(.*\)",$/\1/p'; }

[ "$(area "$SHAPES" "$B")" = "$(area "$SHAPES" "$B" --feature 0)" ] || fail "feature 0 is the default"
for sel in name=square code=SQR n=4; do
  [ "$(area "$SHAPES" "$B" --feature "$sel")" = "$(area "$SHAPES" "$B" --feature 1)" ] || fail "--feature $sel is feature 1"
done
[ "$(area "$SHAPES" "$B" --feature 1)" != "$(area "$SHAPES" "$B" --feature 2)" ] || fail "features 1 and 2 differ"
# A selector applies to GeoJSON inputs only: a .dat input beside it is read as always.
[ "$(area "$B" "$SHAPES" --feature name=ell)" = "$(area "$B" "$SHAPES" --feature 2)" ] || fail "--feature with a .dat first"

run decompose "$SHAPES" --method slab --feature name=ell --format json
expect_rc 0 "decompose --feature name=ell"
grep -q '"pieces": 2' "$TMP/out" || fail "decompose --feature name=ell: the ell has 2 slab pieces: $(head -c 300 "$TMP/out")"

run sum "$SHAPES" "$B" --feature name=circle
expect_rc 2 "a feature that no feature has"
expect_err 'shapes.geojson: no feature has name=circle \(the collection has 3 features\)$' "no such feature"
printf '{"type":"FeatureCollection","features":[%s,%s]}\n' \
  '{"type":"Feature","properties":{"kind":"a"},"geometry":{"type":"Polygon","coordinates":[[[0,0],[1,0],[0,1],[0,0]]]}}' \
  '{"type":"Feature","properties":{"kind":"a"},"geometry":{"type":"Polygon","coordinates":[[[0,0],[2,0],[0,2],[0,0]]]}}' \
  >"$TMP/twice.geojson"
run sum "$TMP/twice.geojson" "$B" --feature kind=a
expect_rc 2 "a selector two features match"
expect_err 'features 0 and 1 both have kind=a; select one by index' "ambiguous selector"
run sum "$SHAPES" "$B" --feature triangle
expect_rc 2 "a malformed selector"
expect_err "feature selector 'triangle' is neither an index N \(0-based\) nor KEY=VALUE" "malformed selector"
run sum "$B" "$B" --feature =x
expect_rc 2 "a malformed selector with no GeoJSON input"
run sum "$DATA/countries/ISR.geojson" "$B" --feature name=Israel
expect_rc 2 "a property the file does not have"
expect_err 'ISR.geojson: no feature has name=Israel \(the collection has 1 feature\)$' "one feature, not 1 features"
printf '{"type":"Feature","properties":{"name":"t"},"geometry":{"type":"Polygon","coordinates":[[[0,0],[1,0],[0,1],[0,0]]]}}\n' \
  >"$TMP/single.geojson"
run sum "$TMP/single.geojson" "$B" --feature name=t
expect_rc 2 "KEY=VALUE on a single Feature"
expect_err 'single.geojson: feature name=t was asked for, but the file is not a GeoJSON FeatureCollection' "not a collection"
finish
