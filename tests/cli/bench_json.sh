# SPDX-License-Identifier: Apache-2.0
# `msum bench` prints exactly one line of valid JSON with the fields that DESIGN.md requires.
source "$(dirname "$0")/common.bash"
printf '6\n0 0\n2 0\n2 1\n1 1\n1 2\n0 2\n' >"$TMP/l.dat"
printf '4\n0 0\n0.5 0\n0.5 0.5\n0 0.5\n' >"$TMP/half.dat"

check() {  # check REPEAT AREA WHAT
  python3 - "$TMP/out" "$1" "$2" <<'PY' || fail "$3"
import json, sys
lines = open(sys.argv[1]).read().splitlines()
assert len(lines) == 1, lines
d = json.loads(lines[0])
for k in ["method", "repeat", "ms_median", "ms_min", "pieces_p", "pieces_q", "arrangement_vertices",
          "output_vertices", "holes", "area", "predicates_filtered", "predicates_exact"]:
    assert k in d, k
assert d["repeat"] == int(sys.argv[2]), d["repeat"]
assert d["area"] == sys.argv[3], d["area"]
assert 0 <= d["ms_min"] <= d["ms_median"], d
assert d["method_run"] in ("decomposition", "reduced-convolution", "full-convolution"), d
if d["method_run"] == "decomposition":
    assert d["pieces_p"] >= 2 and d["pieces_q"] == 1, d
else:
    assert d["pieces_p"] == 0 and d["decomposition_p"] is None and d["union"] is None, d
    assert d["input_segments"] > 0 and d["arrangement_vertices"] > 0, d
PY
}

run bench "$TMP/l.dat" "$TMP/half.dat"; expect_rc 0 "bench"
check 5 21/4 "bench with the default repeat"
run bench "$TMP/l.dat" "$TMP/half.dat" --repeat 3 --method decomposition --decomposition slab; expect_rc 0 "bench --repeat 3"
check 3 21/4 "bench --repeat 3"
run bench "$DATA/cgal/bench/comb.dat:1" "$DATA/cgal/bench/comb.dat:2" --repeat 1 --decomposition-q slab
expect_rc 0 "bench on a CGAL two-polygon file"
python3 -c 'import json,sys; d=json.loads(open(sys.argv[1]).read()); assert d["area"]' "$TMP/out" || fail "bench comb"
for m in reduced-convolution full-convolution; do
  run bench "$TMP/l.dat" "$TMP/half.dat" --method $m --repeat 3; expect_rc 0 "bench --method $m"
  check 3 21/4 "bench --method $m"
done
# --heap: the computation's peak heap, larger for the larger pair, and absent without the flag.
heap_of() { python3 -c 'import json,sys; d=json.loads(open(sys.argv[1]).read()); print(d.get("heap_peak_bytes", -1))' "$TMP/out"; }
run bench "$TMP/l.dat" "$TMP/half.dat" --repeat 2 --heap; expect_rc 0 "bench --heap"
small=$(heap_of)
run bench "$DATA/cgal/bench/comb.dat:1" "$DATA/cgal/bench/comb.dat:2" --repeat 2 --heap --method decomposition; expect_rc 0 "bench --heap comb"
large=$(heap_of)
[ "$small" -gt 0 ] && [ "$large" -gt "$small" ] || fail "bench --heap: heap_peak_bytes $small (L + square), $large (comb)"
run bench "$TMP/l.dat" "$TMP/half.dat" --op union --heap --repeat 2; expect_rc 0 "bench --op union --heap"
[ "$(heap_of)" -gt 0 ] || fail "bench --op union --heap: no heap_peak_bytes"
run bench "$TMP/l.dat" "$TMP/half.dat" --repeat 1
[ "$(heap_of)" = -1 ] || fail "heap_peak_bytes without --heap"
run bench "$TMP/l.dat" "$TMP/half.dat" --decomposition none; expect_rc 2 "bench of a decomposition that cannot take the input"
[ -s "$TMP/out" ] && fail "no JSON when the bench fails"
finish
