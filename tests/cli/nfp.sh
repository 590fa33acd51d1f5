# SPDX-License-Identifier: Apache-2.0
# msum nfp: line counts, the same bytes for any --threads, exact NFPs and perfect fits of small instances, a rational rotation in the header, every bad input.
source "$(dirname "$0")/common.bash"
E="$DATA/esicup"

# Counts from the instance itself: n oriented items (an item without allowed_orientations has one, 0),
# then 1 header + n^2 NFP lines (a-major) + n inner-fit lines when there is a strip height.
for name in albano shirts trousers; do
  run nfp "$E/$name.json" --threads 2; expect_rc 0 "$name"
  python3 - "$E/$name.json" "$TMP/out" <<'PY' || fail "$name: lines do not match the instance's items and orientations"
import json, sys
from fractions import Fraction
inst = json.load(open(sys.argv[1]))
oriented = [(str(it["id"]), Fraction(o)) for it in inst["items"] for o in it.get("allowed_orientations", [0])]
n = len(oriented)
ifps = n if "strip_height" in inst else 0
lines = open(sys.argv[2]).read().splitlines()
assert len(lines) == 1 + n * n + ifps, f"{len(lines)} lines, expected 1 + {n}^2 + {ifps}"
rows = [json.loads(l) for l in lines]
assert [r["type"] for r in rows] == ["instance"] + ["nfp"] * (n * n) + ["ifp"] * ifps, "line types or their order"
h = rows[0]
assert h["name"] == inst["name"] and h["items"] == len(inst["items"]) and h["nfps"] == n * n, h
assert [(o["item"], Fraction(o["orientation"])) for o in h["oriented_items"]] == oriented
assert h["sums"] + h["from_cache"] == n * n, (h["sums"], h["from_cache"])
key = lambda o: (o["item"], Fraction(o["orientation"]))
for k, r in enumerate(rows[1:1 + n * n]):
    assert (key(r["a"]), key(r["b"])) == (oriented[k // n], oriented[k % n]), f"pair {k}: {r['a']} {r['b']}"
for k, r in enumerate(rows[1 + n * n:]):
    assert key(r["b"]) == oriented[k], f"ifp {k}"
PY
done

# The same bytes for 1, 2 and 0 (all cores) threads; -o writes the same bytes and a summary.
run nfp "$E/trousers.json" --threads 1; expect_rc 0 "trousers, 1 thread"
cp "$TMP/out" "$TMP/one.jsonl"
[ "$(wc -l <"$TMP/one.jsonl")" -eq 1191 ] || fail "trousers: 1 + 34^2 + 34 lines"
run nfp "$E/trousers.json" --threads 2; expect_rc 0 "trousers, 2 threads"
expect_out_file "$TMP/one.jsonl" "--threads 2 prints the bytes of --threads 1"
run nfp "$E/trousers.json" --threads 0; expect_rc 0 "trousers, --threads 0 (all cores)"
expect_out_file "$TMP/one.jsonl" "--threads 0 prints the bytes of --threads 1"
run nfp "$E/trousers.json" --threads 2 -o "$TMP/two.jsonl"; expect_rc 0 "-o"
cmp -s "$TMP/two.jsonl" "$TMP/one.jsonl" || fail "-o writes the bytes of stdout"
[ -s "$TMP/out" ] && fail "-o: nothing on stdout"
expect_err "34 oriented items, 1156 no-fit polygons .* 34 inner-fit polygons" "-o prints the summary"

# expect_lines SPEC WHAT: each entry of the JSON list SPEC ({"type", "a", "b" as "ITEM@DEGREES",
# "outer": [ring, ...] counter-clockwise from any vertex, "area", "points", "segments"}) matches
# its line in $TMP/out exactly: canonical exact strings, the same rings up to their start vertex.
expect_lines() {
  python3 - "$TMP/out" "$1" <<'PY' || fail "$2"
import json, sys
from fractions import Fraction
rows = [json.loads(l) for l in open(sys.argv[1]).read().splitlines()]
def exact(s):
    assert isinstance(s, str) and str(Fraction(s)) == s, f"not a canonical exact string: {s!r}"
    return Fraction(s)
def pt(p):
    return tuple(exact(c) for c in p) if isinstance(p[0], str) else tuple(Fraction(c) for c in p)
def same_cycle(got, want):
    if len(got) != len(want): return False
    return any(got[i:] + got[:i] == want for i in range(len(got)))
def oriented(o):
    return o["item"] + "@" + str(Fraction(o["orientation"]))
bad = []
for spec in json.loads(sys.argv[2]):
    hit = [r for r in rows if r["type"] == spec["type"] and oriented(r["b"]) == spec["b"]
           and (spec["type"] == "ifp" or oriented(r["a"]) == spec["a"])]
    if len(hit) != 1:
        bad.append(f"{spec.get('a')} {spec['b']}: {len(hit)} lines"); continue
    r = hit[0]
    got = [[pt(v) for v in p["outer"]] for p in r["polygons"]]
    want = [[pt(v) for v in ring] for ring in spec["outer"]]
    if len(got) != len(want) or not all(same_cycle(g, w) for g, w in zip(got, want)) or any(p["holes"] for p in r["polygons"]):
        bad.append(f"{spec.get('a')} {spec['b']}: polygons {r['polygons']}")
    if exact(r["area"]) != Fraction(spec["area"]) or r["area"] != spec["area"]:
        bad.append(f"{spec.get('a')} {spec['b']}: area {r['area']}, expected {spec['area']}")
    if [pt(p) for p in r["tight"]["points"]] != [pt(p) for p in spec.get("points", [])]:
        bad.append(f"{spec.get('a')} {spec['b']}: tight points {r['tight']['points']}")
    if [(pt(a), pt(b)) for a, b in r["tight"]["segments"]] != [(pt(a), pt(b)) for a, b in spec.get("segments", [])]:
        bad.append(f"{spec.get('a')} {spec['b']}: tight segments {r['tight']['segments']}")
assert not bad, "; ".join(bad)
PY
}

# Two rectangles. A = [0, 7/2] x [0, 3] (decimals, closed ring), reference (0, 0); B = [0, 2] x [0, 1]
# given clockwise and open, from (2, 0), its reference. NFP(X, Y) = X + -(Y - y0):
#   A, A: [-7/2, 7/2] x [-3, 3] = 42;  A, B: [0, 11/2] x [-1, 3] = 22;
#   B, A: [-7/2, 2] x [-3, 1] = 22;    B, B: [0, 4] x [-1, 1] = 8.
# Strip 3 high, 7/2 + 2 x 2 = 15/2 long: A fits the height exactly (a segment of x in [0, 4]),
# B's reference ranges over [2, 15/2] x [0, 2] (area 11).
cat >"$TMP/rects.json" <<'EOF'
{"name": "rects", "items": [
  {"id": "A", "demand": 1, "allowed_orientations": [0], "shape": {"type": "simple_polygon", "data": [[0, 0], [3.5, 0], [3.5, 3.0], [0, 3], [0, 0]]}},
  {"id": "B", "demand": 2, "allowed_orientations": [0], "shape": {"type": "simple_polygon", "data": [[2, 0], [0, 0], [0, 1], [2, 1]]}}],
 "strip_height": 3}
EOF
run nfp "$TMP/rects.json"; expect_rc 0 "rectangles"
[ "$(wc -l <"$TMP/out")" -eq 7 ] || fail "rectangles: 1 + 4 + 2 lines, got $(wc -l <"$TMP/out")"
grep -q '"oriented_items": \[{"item": "A", "orientation": "0", "cos": "1", "sin": "0", "exact": true, "error_degrees": 0, "reference": \["0","0"\]}, {"item": "B", "orientation": "0", "cos": "1", "sin": "0", "exact": true, "error_degrees": 0, "reference": \["2","0"\]}\]' "$TMP/out" \
  || fail "rectangles: header's references (B's first vertex, kept though B was clockwise): $(head -1 "$TMP/out")"
grep -q '"strip_length": "15/2", "strip_height": "3", "nfps": 4' "$TMP/out" || fail "rectangles: strip in the header: $(head -1 "$TMP/out")"
expect_lines '[
  {"type": "nfp", "a": "A@0", "b": "A@0", "outer": [[["-7/2","-3"],["7/2","-3"],["7/2","3"],["-7/2","3"]]], "area": "42"},
  {"type": "nfp", "a": "A@0", "b": "B@0", "outer": [[["0","-1"],["11/2","-1"],["11/2","3"],["0","3"]]], "area": "22"},
  {"type": "nfp", "a": "B@0", "b": "A@0", "outer": [[["-7/2","-3"],["2","-3"],["2","1"],["-7/2","1"]]], "area": "22"},
  {"type": "nfp", "a": "B@0", "b": "B@0", "outer": [[["0","-1"],["4","-1"],["4","1"],["0","1"]]], "area": "8"},
  {"type": "ifp", "b": "A@0", "outer": [], "area": "0", "segments": [[["0","0"],["4","0"]]]},
  {"type": "ifp", "b": "B@0", "outer": [[["2","0"],["15/2","0"],["15/2","2"],["2","2"]]], "area": "11"}]' "rectangles: exact NFPs and IFPs"
cp "$TMP/out" "$TMP/rects.jsonl"
# An open ring (no repeated first vertex) reads as the closed one.
sed 's/\[0, 3\], \[0, 0\]\]/[0, 3]]/' "$TMP/rects.json" >"$TMP/rects_open.json"
cmp -s "$TMP/rects.json" "$TMP/rects_open.json" && fail "the open copy differs from the closed file"
run nfp "$TMP/rects_open.json"; expect_rc 0 "rectangles, A's ring open"
expect_out_file "$TMP/rects.jsonl" "an open ring gives the bytes of the closed one"
run nfp "$TMP/rects.json" --strip-length 10; expect_rc 0 "--strip-length"
grep -q '"strip_length": "10"' "$TMP/out" || fail "--strip-length 10 in the header"
expect_lines '[{"type": "ifp", "b": "A@0", "outer": [], "area": "0", "segments": [[["0","0"],["13/2","0"]]]},
  {"type": "ifp", "b": "B@0", "outer": [[["2","0"],["10","0"],["10","2"],["2","2"]]], "area": "16"}]' "--strip-length 10: inner fits"

# Perfect fits. U = [0, 6] x [0, 4] with a notch [2, 4] x [2, 4] open at the top, in orientations 0
# and 90 (notch open to the left); S = [0, 2]^2; K = [0, 6]^2 with a chamber [2, 4]^2 reached by a
# channel [5/2, 7/2] x [4, 6] too narrow for S. S slides in U's notch touching both walls: a tight
# segment, x = 2 for y in [2, 4] (at 90: y = 2 for x in [-6, -4]); S fits K's chamber at one point
# only, (2, 2). The NFPs are the rectangles X + [-2, 0]^2 (and the mirrors), their notches filled.
cat >"$TMP/fits.json" <<'EOF'
{"name": "fits", "items": [
  {"id": "U", "allowed_orientations": [0, 90], "shape": {"type": "simple_polygon", "data": [[0, 0], [6, 0], [6, 4], [4, 4], [4, 2], [2, 2], [2, 4], [0, 4], [0, 0]]}},
  {"id": "S", "shape": {"type": "simple_polygon", "data": [[0, 0], [2, 0], [2, 2], [0, 2], [0, 0]]}},
  {"id": "K", "allowed_orientations": [0], "shape": {"type": "simple_polygon", "data": [[0, 0], [6, 0], [6, 6], [3.5, 6], [3.5, 4], [4, 4], [4, 2], [2, 2], [2, 4], [2.5, 4], [2.5, 6], [0, 6], [0, 0]]}}]}
EOF
run nfp "$TMP/fits.json" --threads 2; expect_rc 0 "perfect fits"
[ "$(wc -l <"$TMP/out")" -eq 17 ] || fail "perfect fits: 1 + 4^2 lines (no strip height, no inner fits), got $(wc -l <"$TMP/out")"
expect_lines '[
  {"type": "nfp", "a": "U@0", "b": "S@0", "outer": [[["-2","-2"],["6","-2"],["6","4"],["-2","4"]]], "area": "48", "segments": [[["2","2"],["2","4"]]]},
  {"type": "nfp", "a": "U@90", "b": "S@0", "outer": [[["-6","-2"],["0","-2"],["0","6"],["-6","6"]]], "area": "48", "segments": [[["-6","2"],["-4","2"]]]},
  {"type": "nfp", "a": "S@0", "b": "U@0", "outer": [[["-6","-4"],["2","-4"],["2","2"],["-6","2"]]], "area": "48", "segments": [[["-2","-4"],["-2","-2"]]]},
  {"type": "nfp", "a": "S@0", "b": "U@90", "outer": [[["0","-6"],["6","-6"],["6","2"],["0","2"]]], "area": "48", "segments": [[["4","-2"],["6","-2"]]]},
  {"type": "nfp", "a": "S@0", "b": "S@0", "outer": [[["-2","-2"],["2","-2"],["2","2"],["-2","2"]]], "area": "16"},
  {"type": "nfp", "a": "K@0", "b": "S@0", "outer": [[["-2","-2"],["6","-2"],["6","6"],["-2","6"]]], "area": "64", "points": [["2","2"]]},
  {"type": "nfp", "a": "S@0", "b": "K@0", "outer": [[["-6","-6"],["2","-6"],["2","2"],["-6","2"]]], "area": "64", "points": [["-2","-2"]]}]' \
  "perfect fits: a notch's segment and a chamber's point"

# A rotation that is not a multiple of 90 degrees: rational, within --tolerance, recorded in the header.
cat >"$TMP/rot.json" <<'EOF'
{"name": "rot", "items": [{"id": "R", "allowed_orientations": [0, 30, 90], "shape": {"type": "simple_polygon", "data": [[0, 0], [4, 0], [4, 1], [0, 1]]}}], "strip_height": 10}
EOF
for tol in 0.5 1e-06; do
  run nfp "$TMP/rot.json" --tolerance $tol; expect_rc 0 "rotation by 30, --tolerance $tol"
  python3 - "$TMP/out" $tol <<'PY' || fail "rotation by 30 within $tol: $(head -1 "$TMP/out")"
import json, math, sys
from fractions import Fraction
lines = [json.loads(l) for l in open(sys.argv[1]).read().splitlines()]
h, tol = lines[0], float(sys.argv[2])
assert h["tolerance_degrees"] == tol, h["tolerance_degrees"]
o = h["oriented_items"]
assert [x["orientation"] for x in o] == ["0", "30", "90"]
assert (o[0]["cos"], o[0]["sin"], o[0]["exact"], o[0]["error_degrees"]) == ("1", "0", True, 0)
assert (o[2]["cos"], o[2]["sin"], o[2]["exact"], o[2]["error_degrees"]) == ("0", "1", True, 0)
r = o[1]
c, s = Fraction(r["cos"]), Fraction(r["sin"])
assert r["exact"] is False and c * c + s * s == 1, r  # a rotation, exactly
assert 0 < r["error_degrees"] <= tol, r["error_degrees"]
# Its angle is within the tolerance of 30 degrees: s/c between tan(30 - tol) and tan(30 + tol).
lo, hi = Fraction(math.tan(math.radians(30 - tol))), Fraction(math.tan(math.radians(30 + tol)))
assert c > 0 and lo <= s / c <= hi, (c, s)
# The exact rotation keeps areas: the 4 x 1 rectangle's NFP with itself is 8 x 2 in every orientation.
n = len(o)
assert [l["area"] for l in lines[1:1 + n * n:n + 1]] == ["16"] * n, [l["area"] for l in lines[1:1 + n * n:n + 1]]
PY
done

# Errors: the exit status of docs/cli.md ("Exit status") and a message naming the file and the defect.
item() {  # item FILE ORIENTATIONS TYPE DATA: a good square first, then item "bad" (item 1).
  printf '{"name": "bad", "items": [{"id": "ok", "shape": {"type": "simple_polygon", "data": [[0, 0], [1, 0], [1, 1], [0, 1]]}}, {"id": "bad", "demand": 1, "allowed_orientations": %s, "shape": {"type": "%s", "data": %s}}], "strip_height": 10}' \
    "$2" "$3" "$4" >"$TMP/$1"
}
run nfp "$TMP/missing.json"; expect_rc 66 "missing file"
expect_err "missing.json: cannot open the file" "missing file named"
run nfp "$TMP"; expect_rc 66 "a directory"
printf '{"name": "cut", "items": [' >"$TMP/cut.json"
run nfp "$TMP/cut.json"; expect_rc 3 "truncated JSON"
expect_err "cut.json: invalid JSON.*unexpected end" "truncated JSON message"
printf '{"items": [], }' >"$TMP/comma.json"
run nfp "$TMP/comma.json"; expect_rc 3 "invalid JSON"
expect_err "comma.json: invalid JSON" "invalid JSON message"
item bow.json '[0]' simple_polygon '[[0, 0], [2, 2], [2, 0], [0, 2], [0, 0]]'
run nfp "$TMP/bow.json"; expect_rc 3 "self-intersecting ring"
expect_err "bow.json: polygon 1, vertex 0: item bad: edge 0-1 crosses edge 2-3" "self-intersection names the item and vertex"
item short.json '[0]' simple_polygon '[[0, 0], [2, 2], [0, 0]]'
run nfp "$TMP/short.json"; expect_rc 3 "too-short ring"
expect_err "short.json: polygon 1: item bad: ring has 2 distinct vertices; a polygon needs at least 3" "too-short ring names the item"
item two.json '[0]' simple_polygon '[[0, 0], [2, 2]]'
run nfp "$TMP/two.json"; expect_rc 3 "two vertices"
expect_err "polygon 1: item bad: .*at least 3" "two vertices names the item"
item flat.json '[0]' simple_polygon '[[0, 0], [1, 0], [2, 0], [0, 0]]'
run nfp "$TMP/flat.json"; expect_rc 3 "collinear ring"
expect_err "polygon 1: item bad: .*zero area" "collinear ring names the item"
item dup.json '[0]' simple_polygon '[[0, 0], [2, 0], [2, 0], [0, 2]]'
run nfp "$TMP/dup.json"; expect_rc 3 "zero-length edge"
expect_err "polygon 1, vertex 2: item bad: zero-length edge 1-2" "zero-length edge names the item and vertex"
item coord.json '[0]' simple_polygon '[[0, 0], [2, "x"], [0, 2]]'
run nfp "$TMP/coord.json"; expect_rc 3 "string coordinate"
expect_err "polygon 1, vertex 1: expected a number at \\\$\.items\[1\]\.shape\.data\[1\]\[1\], found" "string coordinate named"
item word.json '[0, "quarter"]' simple_polygon '[[0, 0], [2, 0], [0, 2]]'
run nfp "$TMP/word.json"; expect_rc 3 "string orientation"
expect_err 'unknown orientation value at \$\.items\[1\]\.allowed_orientations\[1\]: expected a number of degrees, found "quarter"' "string orientation message"
item null.json '[null]' simple_polygon '[[0, 0], [2, 0], [0, 2]]'
run nfp "$TMP/null.json"; expect_rc 3 "null orientation"
expect_err 'unknown orientation value at \$\.items\[1\]\.allowed_orientations\[0\]' "null orientation message"
item noorient.json '[]' simple_polygon '[[0, 0], [2, 0], [0, 2]]'
run nfp "$TMP/noorient.json"; expect_rc 3 "empty orientations"
expect_err 'no allowed orientation at \$\.items\[1\]' "empty orientations message"
item circle.json '[0]' circle '[[0, 0], [2, 0], [0, 2]]'
run nfp "$TMP/circle.json"; expect_rc 2 "a shape that is not a simple_polygon (unsupported)"
expect_err "circle.json: polygon 1: \\\$\.items\[1\]\.shape is a 'circle'; msum reads simple_polygon shapes" "shape type named"
printf '{"name": "t", "items": [{"id": "a", "demand": 1, "allowed_orientations": [0], "shape": {"data": [[0, 0], [2, 0], [0, 2]]}}]}' >"$TMP/nfp-shape-without-type.json"
run nfp "$TMP/nfp-shape-without-type.json"; expect_rc 3 "a shape without a type"
expect_err 'nfp-shape-without-type.json: polygon 0: missing \$\.items\[0\]\.shape\.type' "missing shape type named"
printf '{"name": "none", "items": [], "strip_height": 3}' >"$TMP/empty.json"
run nfp "$TMP/empty.json"; expect_rc 3 "no items"
expect_err "empty.json: the instance has no items" "no items message"
printf '{"name": "x", "strip_height": 3}' >"$TMP/noitems.json"
run nfp "$TMP/noitems.json"; expect_rc 3 "no items member"
expect_err 'missing \$\.items' "no items member message"
run nfp "$TMP/rects.json" --threads -1; expect_rc 2 "--threads -1"
expect_err "--threads" "--threads -1 named"
run nfp "$TMP/rects.json" --threads 1025; expect_rc 2 "--threads 1025"
run nfp "$TMP/rects.json" --threads two; expect_rc 2 "--threads two"
run nfp "$TMP/rects.json" --tolerance 0; expect_rc 2 "--tolerance 0"
expect_err "--tolerance must be at least 1e-12" "--tolerance 0 message"
run nfp "$TMP/rects.json" --tolerance 1e-17; expect_rc 2 "--tolerance below what doubles can meet"
run nfp "$TMP/rot.json" --tolerance 1e-12; expect_rc 0 "--tolerance 1e-12"
python3 -c "import json,sys; h=json.loads(open(sys.argv[1]).readline()); assert all(o['error_degrees'] <= 1e-12 for o in h['oriented_items']), h" "$TMP/out" || fail "1e-12 is met"
run nfp "$TMP/rects.json" --strip-length -1; expect_rc 2 "--strip-length -1"
expect_err "--strip-length must be positive" "--strip-length message"
run nfp; expect_rc 2 "no instance"
[ -s "$TMP/out" ] && fail "errors print nothing on stdout"
finish
