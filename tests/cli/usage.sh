# SPDX-License-Identifier: Apache-2.0
# CLI usage: bad arguments exit 2, help and version exit 0, unimplemented methods say so, input files that cannot be opened or read exit 66.
source "$(dirname "$0")/common.bash"
square a.dat 0 0 1
square b.dat 0 0 2
A=$TMP/a.dat
B=$TMP/b.dat

run; expect_rc 2 "no command"
run frobnicate; expect_rc 2 "unknown command"
run sum "$A"; expect_rc 2 "sum with one input"
run sum "$A" "$B" --method bogus; expect_rc 2 "unknown --method"
run sum "$A" "$B" --format png; expect_rc 2 "unknown --format"
run sum "$A" "$B" --union bogus; expect_rc 2 "unknown --union"
run sum "$A" "$B" --decomposition bogus; expect_rc 2 "unknown --decomposition"
expect_err "bogus" "unknown --decomposition names the value"
run sum "$A" "$B" --decomposition-q bogus; expect_rc 2 "unknown --decomposition-q"
run sum "$A" "$B" --decomposition slab --decomposition-p slab; expect_rc 2 "--decomposition with --decomposition-p"
run sum "$A" "$B" --direction 0,0; expect_rc 2 "zero --direction"
run sum "$A" "$B" --direction east; expect_rc 2 "non-numeric --direction"
expect_err "direction" "bad --direction is named"
run sum "$A" "$B" --scale -1; expect_rc 2 "negative --scale"
run sum "$A" "$B" --no-such-option; expect_rc 2 "unknown option"
run decompose "$A"; expect_rc 2 "decompose without --method"
run decompose "$A" --method bogus; expect_rc 2 "decompose with an unknown method"
run bench "$A" "$B" --repeat 0; expect_rc 2 "bench --repeat 0"

for m in reduced-convolution full-convolution decomposition auto; do
  run sum "$A" "$B" --method $m; expect_rc 0 "--method $m"
done
run sum "$A" "$B" --method no-such-method; expect_rc 2 "an unknown --method"
for u in arrangement incremental divide-conquer; do
  run sum "$A" "$B" --union $u; expect_rc 0 "--union $u"
done

run sum "$TMP/missing.dat" "$B"; expect_rc 66 "missing input file"
expect_err "^msum: .*missing\.dat: cannot open the file: no such file" "missing file is named, with the reason"
run sum "$A" "$TMP/missing.wkt"; expect_rc 66 "missing second input file"
expect_err "missing\.wkt" "missing second file is named"
mkdir "$TMP/dir.dat"
run sum "$TMP/dir.dat" "$B"; expect_rc 66 "a directory as input"
expect_err "dir\.dat: cannot open the file: it is a directory" "directory input is named"
run decompose "$TMP/missing.dat" --method slab; expect_rc 66 "decompose, missing input"
run bench "$A" "$TMP/missing.dat" --repeat 1; expect_rc 66 "bench, missing input"
cp "$A" "$TMP/locked.dat"; chmod 000 "$TMP/locked.dat"
if [ ! -r "$TMP/locked.dat" ]; then  # root reads it anyway; then there is nothing to test
  run sum "$TMP/locked.dat" "$B"; expect_rc 66 "unreadable input file"
  expect_err "locked\.dat: cannot open the file: permission denied" "unreadable file is named"
fi
run sum "$A" "$B" -o "$TMP/no/such/dir/out.dat"; expect_rc 2 "unwritable -o"
expect_err "cannot write" "unwritable -o message"

# `none` cannot take a hole that the other operand does not fill: exit 2, naming the file.
printf '4\n0 0 100 0 100 100 0 100\n1\n4\n10 10 10 90 90 90 90 10\n' > "$TMP/frame.dat"
run sum "$A" "$TMP/frame.dat" --decomposition none; expect_rc 2 "none with a hole"
expect_err "frame\.dat: polygon 0: decomposition 'none' takes only convex polygons; this one has 4 reflex vertices and 1 hole" \
  "the error names the operand's file"

run --help; expect_rc 0 "--help"
grep -q "sum" "$TMP/out" || fail "--help lists the sum command"
grep -q "bench" "$TMP/out" || fail "--help lists the bench command"
run --version; expect_rc 0 "--version"
grep -Eq "^msum [0-9]+\.[0-9]+\.[0-9]+" "$TMP/out" || fail "--version prints 'msum X.Y.Z': $(cat "$TMP/out")"
for c in sum decompose bench; do
  run "$c" --help; expect_rc 0 "$c --help"
  grep -q -- "--method" "$TMP/out" || fail "$c --help explains --method"
done
run sum --help
for o in --decomposition --direction --union --format --svg --summary --scale --snap --feature; do
  grep -q -- "$o" "$TMP/out" || fail "sum --help explains $o"
done
finish
