# SPDX-License-Identifier: Apache-2.0
# --timeout and --max-memory on every command: exit 5 with the limit and the stage in the message, generous limits change no
# byte of the output; also inputs that must fail cleanly however deep or large they claim to be (GeoJSON nesting, .dat counts).
#
# Not timing-flaky: every limit that must trip is far below the work (--timeout 0.001 while reading a 200,000-vertex file;
# --timeout 0.3 in a union that takes seconds and in a min-convex decomposition of 3000 reflex vertices (1.2 s on the
# -O2 build), --timeout 2 in a planar map of two crossing combs of 900 teeth 1800 long (3.2 million crossings, 4 s on
# the -O2 build), after a reading stage that takes 0.02 s there and 0.3 s under ASan (0.3 s was too close: a loaded ASan
# run reached it while still reading, regression: limits-stage-under-asan-load; teeth 1000 long (half of them
# crossing) and 1500 reflex vertices became too few once the map and the decompositions got faster, regression: limits-work-outgrown); --max-memory 1, below any process; a memory limit 20 MB above
# this machine's own baseline, in a union that grows to hundreds of MB), and every limit that must not trip is far above it.
source "$(dirname "$0")/common.bash"
T="$DATA/cgal/test"
# Under ASan (scripts/test.sh sets ASAN_OPTIONS for that run) reading and validating the inputs is
# about ten times slower: the limits that must trip after the reading stage are 5 times longer
# there (the work grows by about as much), so the reading cannot reach them first (regression:
# limits-reading-under-asan, a min-convex limit of 0.3 s reached while reading 6003 vertices).
slow=1
[ -n "${ASAN_OPTIONS:-}" ] && slow=5
after_reading() { awk -v t="$1" -v k="$slow" 'BEGIN { print t * k }'; }

# zigzag NAME TEETH: a simple polygon whose top edge zigzags TEETH times (2 TEETH + 3 vertices, TEETH reflex).
zigzag() {
  awk -v n="$2" 'BEGIN {
    print 2 * n + 3; print "0 0"; print 2 * n " 0"
    for (i = n; i >= 1; i--) { print 2 * i " 10"; print 2 * i - 1 " 5" }
    print "0 10" }' >"$TMP/$1"
}
# comb_dat NAME TEETH SWAP: a comb of TEETH unit-wide teeth 2 TEETH long on a unit-high spine (4 TEETH vertices); with SWAP 1
# mirrored in the diagonal (x and y swapped, order reversed to stay counter-clockwise). Two such combs cross 4 TEETH^2 times.
comb_dat() {
  awk -v n="$2" -v swap="$3" 'function pt(x, y) { xs[k] = x; ys[k] = y; k++ }
    BEGIN {
    k = 0; len = 2 * n; pt(0, 0); pt(2 * n - 1, 0)
    for (i = n - 1; i >= 0; i--) { pt(2 * i + 1, len); pt(2 * i, len); if (i > 0) { pt(2 * i, 1); pt(2 * i - 1, 1) } }
    print k
    for (j = 0; j < k; j++) if (swap) print ys[k - 1 - j], xs[k - 1 - j]; else print xs[j], ys[j] }' >"$TMP/$1"
}
zigzag big.dat 100000
zigzag teeth.dat 3000
square sq.dat 0 0 1
comb_dat combv.dat 900 0
comb_dat combh.dat 900 1
sq="$TMP/sq.dat"
big="$TMP/big.dat"

# Every command with a limit certain to trip while reading the big file (reading 200,000 vertices takes far more than 1 ms).
for cmd in "sum $big $sq" "bench $big $sq --repeat 1" "bench $big $sq --op union --repeat 1" "boolean $big $sq" \
  "decompose $big --method slab"; do
  # shellcheck disable=SC2086
  run $cmd --timeout 0.001
  expect_rc 5 "$cmd --timeout 0.001"
  expect_err "^msum: time limit of 0.001 s reached \([0-9.e-]+ s elapsed\) while reading .*big\.dat" "$cmd: limit and stage"
  # shellcheck disable=SC2086
  run $cmd --max-memory 1
  expect_rc 5 "$cmd --max-memory 1"
  expect_err "^msum: memory limit of 1 MB reached \([0-9.]+ MB in use\) while reading .*big\.dat" "$cmd: memory limit and stage"
  [ ! -s "$TMP/out" ] || fail "$cmd: a limit reached writes nothing on stdout"
done

# Inside the computation: stages deep in the library, where the work takes seconds.
run sum "$T/star_100_1.dat" "$T/star_100_2.dat" --union arrangement --timeout 0.3
expect_rc 5 "sum in the union"
expect_err "time limit of 0.3 s reached .* while computing P \+ Q: taking the union \(arrangement\)$" "sum: union stage"
run bench "$T/star_100_1.dat" "$T/star_100_2.dat" --union arrangement --repeat 3 --timeout 0.3
expect_rc 5 "bench in the union"
expect_err "while timing \(run 1 of 3\): computing P \+ Q: taking the union \(arrangement\)$" "bench: run and stage"
run boolean "$TMP/combv.dat" "$TMP/combh.dat" --timeout "$(after_reading 2)"
expect_rc 5 "boolean of two crossing combs"
expect_err "while computing A union B: building the planar map$" "boolean: stage"
run bench "$TMP/combv.dat" "$TMP/combh.dat" --op intersection --timeout "$(after_reading 2)"
expect_rc 5 "bench --op of two crossing combs"
expect_err "while timing \(run 1 of 5\): computing A intersection B: building the planar map$" "bench --op: stage"
run decompose "$TMP/teeth.dat" --method min-convex --timeout "$(after_reading 0.3)"
expect_rc 5 "decompose min-convex of 3000 reflex vertices"
expect_err "while decomposing .*teeth\.dat: min-convex decomposition \(polygon 1 of 1\)$" "decompose: stage"

# Memory inside the union: 20 MB above what this process needs anyway (the figure --max-memory 1 reports).
run sum "$sq" "$sq" --max-memory 1
baseline=$(grep -Eo '[0-9.]+ MB in use' "$TMP/err" | grep -Eo '^[0-9]+' || echo 0)
[ "$baseline" -gt 0 ] || fail "no baseline memory figure: $(cat "$TMP/err")"
limit=$((baseline + 20))
run sum "$T/star_100_1.dat" "$T/star_100_2.dat" --union arrangement --max-memory "$limit"
expect_rc 5 "sum --max-memory $limit"
expect_err "memory limit of $limit MB reached \([0-9.]+ MB in use\) while computing P \+ Q: taking the union \(arrangement\)$" \
  "sum: memory in the union"

# Generous limits: the same bytes as without.
for cmd in "sum $T/star_50_1.dat $T/star_50_2.dat --format json" "boolean $T/star_50_1.dat $T/star_50_2.dat --op xor" \
  "decompose $T/star_50_1.dat --method min-convex" "sum $T/pwh1.dat $T/l_shape.dat --tight --format wkt"; do
  # shellcheck disable=SC2086
  run $cmd
  expect_rc 0 "$cmd"
  grep -v '"ms_' "$TMP/out" >"$TMP/free"  # the json stats' timings, one a line, differ from run to run
  # shellcheck disable=SC2086
  run $cmd --timeout 600 --max-memory 65536
  expect_rc 0 "$cmd with generous limits"
  grep -v '"ms_' "$TMP/out" >"$TMP/limited"
  cmp -s "$TMP/free" "$TMP/limited" || fail "$cmd: generous limits changed the output: $(diff "$TMP/free" "$TMP/limited" | head -5)"
done
run bench "$T/star_50_1.dat" "$T/star_50_2.dat" --repeat 2 --timeout 600 --max-memory 65536
expect_rc 0 "bench with generous limits"
grep -q '"area":"' "$TMP/out" || fail "bench with generous limits: no JSON line"

# The limits' own values.
for bad in "--timeout 0" "--timeout -1" "--timeout abc" "--max-memory 0" "--max-memory -5"; do
  # shellcheck disable=SC2086
  run sum "$sq" "$sq" $bad
  expect_rc 2 "sum $bad"
done

# Inputs that claim to be deep or large fail cleanly and at once: GeoJSON nested 100,000 deep (no stack overflow in the
# parser, the tree or its destructor), a .dat ring declaring 10^15 vertices (nothing reserved for them).
awk 'BEGIN { for (i = 0; i < 100000; i++) printf "["; for (i = 0; i < 100000; i++) printf "]"; print "" }' >"$TMP/deep.geojson"
run sum "$TMP/deep.geojson" "$sq" --max-memory 256
expect_rc 3 "GeoJSON nested 100000 deep"
expect_err "nesting deeper than 256 levels" "deep GeoJSON: message"
printf '999999999999999\n0 0\n1 0\n' >"$TMP/huge-count.dat"
run sum "$TMP/huge-count.dat" "$sq" --max-memory 256 --timeout 10
expect_rc 3 "a .dat ring declaring 10^15 vertices"
expect_err "file ends after 2 of 999999999999999 vertices" "huge count: message"

# Progress: a line on stderr (a terminal, or MSUM_PROGRESS=always) once the work passes
# MSUM_PROGRESS_AFTER seconds (1 by default), erased before the summary; --quiet silences it.
STAR="$DATA/cgal/test/star_50_1.dat"
MSUM_PROGRESS=always MSUM_PROGRESS_AFTER=0 run sum "$STAR" "$STAR" -o "$TMP/sum.dat"; expect_rc 0 "sum with progress"
expect_err "msum: [0-9.]+ s  (reading|computing P \+ Q)" "the progress line names the stage"
python3 -c 'import sys; e = open(sys.argv[1], "rb").read(); assert e.rsplit(b"\r\x1b[K", 1)[1].startswith(b"msum sum ")' "$TMP/err" ||
  fail "the progress line is erased before the summary"
MSUM_PROGRESS=always MSUM_PROGRESS_AFTER=0 run sum "$STAR" "$STAR" -o "$TMP/sum.dat" --quiet; expect_rc 0 "sum --quiet"
grep -aq "computing P" "$TMP/err" && fail "--quiet: no progress line"
MSUM_PROGRESS=always run sum "$STAR" "$STAR" -o "$TMP/sum.dat"; expect_rc 0 "sum shorter than a second"
grep -aq "computing P" "$TMP/err" && fail "no progress line for work shorter than a second"

if grep -q "internal error" "$TMP/err"; then fail "internal error reported"; fi
finish
