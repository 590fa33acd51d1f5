# SPDX-License-Identifier: Apache-2.0
# Every file in tests/data/bad/ fails with its documented exit status and a message naming the file and the defect (sum, decompose, boolean, bench --op).
source "$(dirname "$0")/common.bash"
square good.dat 0 0 1
shopt -s nullglob
files=("$DATA"/bad/*)
[ ${#files[@]} -gt 0 ] || fail "no files in $DATA/bad"

for f in "${files[@]}"; do
  name=$(basename "$f")
  # Documented status and a pattern the message must contain (docs/cli.md, "Exit status").
  case "$name" in
    empty-outer-ring*) want=3 pattern="no vertices|empty" ;;
    self-intersection*) want=3 pattern="cross|intersect|overlap" ;;
    spike* | t-junction*) want=3 pattern="touches|lies on" ;;
    truncated*) want=3 pattern="ends|end of|unexpected end" ;;
    trailing-token*) want=3 pattern="unexpected .* after" ;;
    non-numeric* | string-coordinate*) want=3 pattern="not a number|expected a number" ;;
    zero-denominator*) want=3 pattern="zero denominator" ;;
    wkt-missing-comma*) want=3 pattern="expected ','" ;;
    too-few*) want=3 pattern="at least 3|distinct vertices" ;;
    repeated-vertex*) want=3 pattern="repeats vertex" ;;
    zero-length*) want=3 pattern="zero-length edge" ;;
    zero-area* | collinear*) want=3 pattern="zero area|collinear" ;;
    hole-outside*) want=3 pattern="not inside the outer ring" ;;
    hole-inside-hole*) want=3 pattern="inside hole|nest" ;;
    hole-crossing* | hole-through*) want=3 pattern="crosses" ;;
    hole-sharing-edge*) want=3 pattern="overlaps" ;;
    number-too-long*) want=4 pattern="more than 10000 digits" ;;
    *) want="" pattern="." ;;  # undocumented: must still be 3 or 4 with a message
  esac
  run sum "$f" "$TMP/good.dat"
  if [ -n "$want" ]; then
    expect_rc "$want" "$name"
  elif [ "$rc" -ne 3 ] && [ "$rc" -ne 4 ]; then
    fail "$name: exit status $rc, expected 3 or 4"
  fi
  expect_err "$pattern" "$name names the defect"
  expect_err "${name//./\\.}" "$name is named in the message"
  if grep -q "internal error" "$TMP/err"; then fail "$name: reported as an internal error"; fi
  # The same file as the second input and under decompose fails the same way.
  status=$rc
  run sum "$TMP/good.dat" "$f"; expect_rc "$status" "$name as second input"
  run decompose "$f" --method slab; expect_rc "$status" "decompose $name"
  # msum boolean reads its inputs the same way: same status, same message, either side.
  run boolean "$f" "$TMP/good.dat" --op intersection; expect_rc "$status" "boolean $name"
  expect_err "${name//./\\.}" "boolean: $name is named in the message"
  run boolean "$TMP/good.dat" "$f" --op union; expect_rc "$status" "boolean $name as second input"
  run bench "$f" "$TMP/good.dat" --op xor --repeat 1; expect_rc "$status" "bench --op $name"
done

# What the grid cannot hold is summed exactly (issue 7 item 5): translated onto the grid, or on the
# exact rational path; --snap rounds instead and reports how far the input moved. msum decompose
# has the rational slab there and refuses (4) every other method, naming slab.
R="$DATA/regress"
run sum "$R/integer-beyond-2-31-translated.dat" "$TMP/good.dat"; expect_rc 0 "3000000000 fits translated"
run sum "$R/third-not-a-decimal.dat" "$TMP/good.dat"; expect_rc 0 "1/3 on the rational path"
expect_err "exact rational path" "1/3 tells the rational path"
run sum "$R/third-not-a-decimal.dat" "$TMP/good.dat" --snap; expect_rc 0 "1/3 --snap"
expect_err "snapped" "1/3 --snap reports the snapping"
run decompose "$R/third-not-a-decimal.dat" --method slab --format json; expect_rc 0 "decompose 1/3 --method slab"
grep -qF '["1/3","0"]' "$TMP/out" || fail "decompose 1/3 keeps the exact vertex: $(head -c 300 "$TMP/out")"
expect_err "exact rational path" "decompose 1/3 tells the rational path"
run decompose "$R/third-not-a-decimal.dat" --method angle-bisector; expect_rc 4 "decompose 1/3 angle-bisector needs a grid"
expect_err "method slab" "decompose 1/3 angle-bisector names slab"
finish
