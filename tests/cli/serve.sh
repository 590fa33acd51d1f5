# SPDX-License-Identifier: Apache-2.0
# msum serve on loopback: every route and error status (the API answers the CLI's --format json),
# --feature, the per-request memory limit, then a bounded load of mixed good and bad requests
# after which the servers still answer right.
source "$(dirname "$0")/common.bash"
command -v curl >/dev/null || { echo "FAIL: curl is needed (scripts/deps.sh installs it)" >&2; exit 1; }
CGAL=$DATA/cgal/test
SERVERS=()
URL_main="" URL_slow="" URL_mem=""
# Every server started is stopped at the end, whatever happened.
cleanup() {
  local server
  for server in "${SERVERS[@]}"; do
    kill "$server" 2>/dev/null
    wait "$server" 2>/dev/null
  done
  rm -rf "$TMP"
}
trap cleanup EXIT

# start NAME ARGS...: starts msum serve --port 0 on 127.0.0.1; sets URL_<NAME> from the line it prints.
start() {
  local name=$1
  shift
  "$MSUM" serve --port 0 --quiet "$@" >"$TMP/$name.out" 2>"$TMP/$name.err" &
  SERVERS+=($!)
  local url=""
  for _ in $(seq 100); do
    url=$(grep -o 'http://127\.0\.0\.1:[0-9]*/' "$TMP/$name.out" 2>/dev/null)
    [ -n "$url" ] && break
    sleep 0.05
  done
  [ -n "$url" ] || { echo "FAIL: msum serve $* did not print its URL: $(cat "$TMP/$name.err")" >&2; exit 1; }
  printf -v "URL_$name" '%s' "$url"
}

# json_string FILE: the file's text as a JSON string.
json_string() {
  awk 'BEGIN { printf "\"" } { gsub(/\\/, "\\\\"); gsub(/"/, "\\\""); gsub(/\t/, "\\t"); gsub(/\r/, "\\r"); printf "%s\\n", $0 } END { printf "\"" }' "$1"
}

# request OUT FILE... -- OPTIONS_JSON: writes a request body with the files as inputs.
request() {
  local out=$1 sep="" options="{}"
  shift
  printf '{"inputs": [' >"$out"
  while [ $# -gt 0 ]; do
    if [ "$1" = "--" ]; then options=$2; break; fi
    printf '%s{"name": "%s", "text": %s}' "$sep" "$(basename "$1")" "$(json_string "$1")" >>"$out"
    sep=", "
    shift
  done
  printf '], "options": %s}' "$options" >>"$out"
}

# post URL BODY_FILE: POSTs; sets status, leaves the answer in $TMP/answer.
post() {
  status=$(curl -s -o "$TMP/answer" -w '%{http_code}' -X POST -H 'Content-Type: application/json' \
    --data-binary "@$2" "$1")
}

expect_status() {
  [ "$status" = "$1" ] || fail "$2: HTTP $status, expected $1: $(head -c 400 "$TMP/answer")"
}

# same_json_but_times CLI_FILE WHAT: the answer equals the CLI's output but for lines of timings.
same_json_but_times() {
  if ! diff <(grep -Ev '"(ms_[a-z_]+|milliseconds)":' "$1") <(grep -Ev '"(ms_[a-z_]+|milliseconds)":' "$TMP/answer") \
    >"$TMP/diff"; then
    fail "$2: the API's JSON differs from the CLI's: $(head -20 "$TMP/diff")"
  fi
}

# same_json_but_times_of A B: the two files are equal but for lines of timings.
same_json_but_times_of() {
  diff <(grep -Ev '"(ms_[a-z_]+|milliseconds)":' "$1") <(grep -Ev '"(ms_[a-z_]+|milliseconds)":' "$2") >/dev/null
}

start main --max-body 200000
start slow --request-timeout 0.001
start mem --max-memory 2
U=$URL_main

# ---- GET routes ----
status=$(curl -s -o "$TMP/answer" -w '%{http_code}' "$U")
expect_status 200 "GET /"
grep -q '<script src="/assets/app.js">' "$TMP/answer" || fail "GET / is the page"
for asset in app.js style.css examples/knife.dat; do
  status=$(curl -s -o "$TMP/answer" -w '%{http_code}' "${U}assets/$asset")
  expect_status 200 "GET /assets/$asset"
done
cmp -s "$TMP/answer" "$DATA/../../examples/knife.dat" || fail "GET /assets/examples/knife.dat is the file"
status=$(curl -s -o "$TMP/answer" -w '%{http_code}' "${U}api/examples")
expect_status 200 "GET /api/examples"
grep -q '"fig5.dat"' "$TMP/answer" || fail "/api/examples lists fig5.dat: $(cat "$TMP/answer")"
status=$(curl -s -o "$TMP/answer" -w '%{http_code}' "${U}api/options")
expect_status 200 "GET /api/options"
grep -q '"reduced-convolution"' "$TMP/answer" || fail "/api/options lists the methods: $(cat "$TMP/answer")"
for path in nowhere assets/none.js api/plan; do
  status=$(curl -s -o "$TMP/answer" -w '%{http_code}' "${U}$path")
  expect_status 404 "GET /$path"
  grep -q '"error"' "$TMP/answer" || fail "404 has a JSON error: $(cat "$TMP/answer")"
done

# ---- 200: the CLI's bytes (timings aside) ----
P=$DATA/../../examples/fig5.dat
Q=$DATA/../../examples/fig5_q.dat
request "$TMP/fig5.json" "$P" "$Q" -- '{"tight": true}'
post "${U}api/sum" "$TMP/fig5.json"
expect_status 200 "sum fig5 --tight"
"$MSUM" sum "$P" "$Q" --tight --format json >"$TMP/cli.json"
same_json_but_times "$TMP/cli.json" "sum fig5 --tight"

request "$TMP/req.json" "$CGAL/comb_part1.dat" "$CGAL/comb_part2.dat" -- \
  '{"method": "decomposition", "decomposition-p": "slab", "decomposition-q": "hertel-mehlhorn", "union": "arrangement"}'
post "${U}api/sum" "$TMP/req.json"
expect_status 200 "sum comb with options"
"$MSUM" sum "$CGAL/comb_part1.dat" "$CGAL/comb_part2.dat" --method decomposition --decomposition-p slab \
  --decomposition-q hertel-mehlhorn --union arrangement --format json >"$TMP/cli.json"
same_json_but_times "$TMP/cli.json" "sum comb with options"

# "details": true adds one last top-level key; the rest is the CLI's text.
request "$TMP/req.json" "$CGAL/comb_part1.dat" "$CGAL/comb_part2.dat" -- \
  '{"method": "decomposition", "union": "arrangement", "details": true}'
post "${U}api/sum" "$TMP/req.json"
expect_status 200 "sum with details"
grep -q '^  "details": {.*"arrangement_edges":\[\[\["' "$TMP/answer" || fail "details has arrangement edges"
grep -q '"pieces_p":\[\[\["' "$TMP/answer" || fail "details has P's pieces"
sed -i -e '/^  "details": /d' -e 's/^  },$/  }/' "$TMP/answer"
"$MSUM" sum "$CGAL/comb_part1.dat" "$CGAL/comb_part2.dat" --method decomposition --union arrangement \
  --format json >"$TMP/cli.json"
same_json_but_times "$TMP/cli.json" "sum with details, details removed"

# A rod (two-point LINESTRING) as Q, as msum sum takes it; details give it as a two-vertex ring.
printf 'LINESTRING (0 0, 1 0)\n' >"$TMP/rod.wkt"
request "$TMP/req.json" "$CGAL/comb_part1.dat" "$TMP/rod.wkt" -- '{}'
post "${U}api/sum" "$TMP/req.json"
expect_status 200 "sum comb + rod"
"$MSUM" sum "$CGAL/comb_part1.dat" "$TMP/rod.wkt" --format json >"$TMP/cli.json"
same_json_but_times "$TMP/cli.json" "sum comb + rod"
request "$TMP/req.json" "$CGAL/comb_part1.dat" "$TMP/rod.wkt" -- '{"details": true}'
post "${U}api/sum" "$TMP/req.json"
expect_status 200 "sum comb + rod with details"
grep -q '"q":\[{"holes":\[\],"outer":\[\["0","0"\],\["1","0"\]\]}\]' "$TMP/answer" || fail "details give the rod: $(grep -o '"q":[^]]*]' "$TMP/answer" | head -c 200)"

request "$TMP/req.json" "$CGAL/knife_part1.dat" -- '{"method": "min-convex"}'
post "${U}api/decompose" "$TMP/req.json"
expect_status 200 "decompose knife"
"$MSUM" decompose "$CGAL/knife_part1.dat" --method min-convex --format json >"$TMP/cli.json" 2>/dev/null
same_json_but_times "$TMP/cli.json" "decompose knife"

square a.dat 0 0 4
square b.dat 2 2 4
for op in union intersection difference xor; do
  request "$TMP/req.json" "$TMP/a.dat" "$TMP/b.dat" -- "{\"op\": \"$op\"}"
  post "${U}api/boolean" "$TMP/req.json"
  expect_status 200 "boolean $op"
  "$MSUM" boolean "$TMP/a.dat" "$TMP/b.dat" --op "$op" --format json >"$TMP/cli.json"
  cmp -s "$TMP/cli.json" "$TMP/answer" || fail "boolean $op: not the CLI's bytes: $(diff "$TMP/cli.json" "$TMP/answer" | head)"
done

# ---- the applications: the verbs' --format json (timings aside) ----
S=$DATA/scenes
for scene in gate_exact_fit gate_too_narrow pocket_exact_goal; do
  request "$TMP/req.json" "$S/$scene.json" -- '{"shortest": true}'
  post "${U}api/plan" "$TMP/req.json"
  expect_status 200 "plan $scene --shortest"
  "$MSUM" plan "$S/$scene.json" --shortest >"$TMP/cli.json"
  same_json_but_times "$TMP/cli.json" "plan $scene --shortest"
done
request "$TMP/req.json" "$S/gate_wide.json" -- '{"method": "decomposition", "goal": "6,1/2"}'
post "${U}api/plan" "$TMP/req.json"
expect_status 200 "plan with a goal option"
"$MSUM" plan "$S/gate_wide.json" --method decomposition --goal 6,1/2 >"$TMP/cli.json"
same_json_but_times "$TMP/cli.json" "plan with a goal option"
request "$TMP/req.json" "$S/gate_exact_fit.json" -- '{}'
post "${U}api/cspace" "$TMP/req.json"
expect_status 200 "cspace"
"$MSUM" cspace "$S/gate_exact_fit.json" --format json >"$TMP/cli.json"
same_json_but_times "$TMP/cli.json" "cspace"
# a plain scene: the robot's input, then the obstacles'
printf 'POLYGON ((0 0, 2 0, 2 2, 0 2, 0 0))\n' >"$TMP/robot.wkt"
request "$TMP/req.json" "$TMP/robot.wkt" "$TMP/a.dat" "$TMP/b.dat" -- '{"start": "-3,0", "goal": "9,9"}'
post "${U}api/plan" "$TMP/req.json"
expect_status 200 "plan of a plain scene"
"$MSUM" plan --robot "$TMP/robot.wkt" --obstacle "$TMP/a.dat" "$TMP/b.dat" --start -3,0 --goal 9,9 >"$TMP/cli.json"
same_json_but_times "$TMP/cli.json" "plan of a plain scene"
request "$TMP/req.json" "$TMP/robot.wkt" "$TMP/a.dat" -- '{}'
post "${U}api/plan" "$TMP/req.json"
expect_status 422 "plain scene without start and goal"
grep -q '"exit_code":2' "$TMP/answer" || fail "missing placements are a usage error: $(cat "$TMP/answer")"
request "$TMP/req.json" "$S/gate_exact_fit.json" -- '{"start": "0,1/2"}'
post "${U}api/plan" "$TMP/req.json"
expect_status 422 "plan from a blocked start"
grep -q '"exit_code":3,"code":"blocked"' "$TMP/answer" || fail "blocked start: the CLI's status 3: $(cat "$TMP/answer")"
grep -q 'overlaps obstacle 5' "$TMP/answer" || fail "blocked start names the obstacle: $(cat "$TMP/answer")"
square room.dat 0 0 10
square box.dat 0 0 3
for flags in "" "--one"; do
  options='{}'
  [ -n "$flags" ] && options='{"one": true}'
  request "$TMP/req.json" "$TMP/room.dat" "$TMP/box.dat" -- "$options"
  post "${U}api/contain" "$TMP/req.json"
  expect_status 200 "contain $flags"
  "$MSUM" contain "$TMP/room.dat" "$TMP/box.dat" $flags --format json >"$TMP/cli.json"
  cmp -s "$TMP/cli.json" "$TMP/answer" || fail "contain $flags: not the CLI's bytes: $(diff "$TMP/cli.json" "$TMP/answer" | head)"
done
for direction in "" "1,2"; do
  options='{}'
  [ -n "$direction" ] && options="{\"direction\": \"$direction\"}"
  request "$TMP/req.json" "$TMP/a.dat" "$TMP/b.dat" -- "$options"
  post "${U}api/separate" "$TMP/req.json"
  expect_status 200 "separate $direction"
  "$MSUM" separate "$TMP/a.dat" "$TMP/b.dat" ${direction:+--direction $direction} >"$TMP/cli.json"
  cmp -s "$TMP/cli.json" "$TMP/answer" || fail "separate $direction: not the CLI's bytes: $(diff "$TMP/cli.json" "$TMP/answer" | head)"
done
request "$TMP/req.json" "$TMP/a.dat" "$TMP/b.dat" -- '{"direction": "0,0"}'
post "${U}api/separate" "$TMP/req.json"
expect_status 422 "separate along 0,0"
# nfp: the JSON lines as {"instance": header, "nfps": [...], "ifps": [...]}, the same lines
request "$TMP/req.json" "$DATA/esicup/shirts.json" -- '{"threads": 2}'
post "${U}api/nfp" "$TMP/req.json"
expect_status 200 "nfp shirts"
"$MSUM" nfp "$DATA/esicup/shirts.json" >"$TMP/cli.jsonl"
python3 - "$TMP/cli.jsonl" "$TMP/answer" <<'PY' || fail "nfp: the API's object is not the CLI's lines"
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
answer = json.load(open(sys.argv[2]))
assert [answer["instance"]] + answer["nfps"] + answer["ifps"] == lines, "different"
assert len(answer["nfps"]) > 0 and len(answer["ifps"]) > 0
PY
request "$TMP/req.json" "$DATA/esicup/shirts.json" -- '{"tolerance": 0}'
post "${U}api/nfp" "$TMP/req.json"
expect_status 422 "nfp with tolerance 0"
status=$(curl -s -o "$TMP/answer" -w '%{http_code}' -X POST --data-binary '{}' "${U}api/frobnicate")
expect_status 404 "POST /api/frobnicate"
grep -q '"error":"no route POST /api/frobnicate"' "$TMP/answer" || fail "404 names the route: $(cat "$TMP/answer")"

# ---- 400: not a request the API reads ----
printf '{"inputs": [' >"$TMP/bad.json"
post "${U}api/sum" "$TMP/bad.json"
expect_status 400 "truncated JSON"
grep -q '"error":"the request body is not valid JSON"' "$TMP/answer" || fail "400 says why: $(cat "$TMP/answer")"
printf '{"options": {}}' >"$TMP/bad.json"
post "${U}api/sum" "$TMP/bad.json"
expect_status 400 "no inputs"
request "$TMP/bad.json" "$TMP/a.dat" "$TMP/b.dat" -- '{"frobnicate": 1}'
post "${U}api/sum" "$TMP/bad.json"
expect_status 400 "unknown option"
grep -q 'unknown option \\"frobnicate\\"' "$TMP/answer" || fail "400 names the option: $(cat "$TMP/answer")"
request "$TMP/bad.json" "$TMP/a.dat" -- '{}'
post "${U}api/sum" "$TMP/bad.json"
expect_status 400 "one input to sum"

# ---- 413: a body above --max-body ----
head -c 300000 /dev/zero | tr '\0' ' ' >"$TMP/big.json"
post "${U}api/sum" "$TMP/big.json"
expect_status 413 "body above --max-body"

# ---- 422: the CLI's message and exit status ----
for bad in self-intersection-bowtie.dat non-numeric.dat hole-outside.dat number-too-long.dat; do
  request "$TMP/req.json" "$DATA/bad/$bad" "$TMP/b.dat" -- '{}'
  post "${U}api/sum" "$TMP/req.json"
  expect_status 422 "sum with $bad"
  run sum "$DATA/bad/$bad" "$TMP/b.dat" --format json
  message=$(sed -e 's/^msum: //' -e "s|$DATA/bad/||" "$TMP/err")
  grep -qF "\"error\":$(printf '%s' "$message" | awk '{ gsub(/\\/, "\\\\"); gsub(/"/, "\\\""); printf "\"%s\"", $0 }')" \
    "$TMP/answer" || fail "$bad: the CLI's message ($message): $(cat "$TMP/answer")"
  grep -q "\"exit_code\":$rc" "$TMP/answer" || fail "$bad: the CLI's exit status $rc: $(cat "$TMP/answer")"
  grep -q "\"file\":\"$bad\"" "$TMP/answer" || fail "$bad: names the file: $(cat "$TMP/answer")"
done
request "$TMP/req.json" "$TMP/a.dat" "$TMP/b.dat" -- '{"method": "magic"}'
post "${U}api/sum" "$TMP/req.json"
expect_status 422 "unknown method"
grep -q '"exit_code":2' "$TMP/answer" || fail "unknown method is the CLI's usage status 2: $(cat "$TMP/answer")"
request "$TMP/req.json" "$TMP/a.dat" "$TMP/b.dat" -- '{"op": "nand"}'
post "${U}api/boolean" "$TMP/req.json"
expect_status 422 "unknown op"
cp "$TMP/a.dat" "$TMP/a.txt"
request "$TMP/req.json" "$TMP/a.txt" "$TMP/b.dat" -- '{}'
post "${U}api/sum" "$TMP/req.json"
expect_status 422 "input name without a known extension"
grep -q "\"error\":\"a.txt: unknown input format 'a.txt'" "$TMP/answer" || fail "a.txt: the reader's message: $(cat "$TMP/answer")"

# ---- 503: the request time limit ----
request "$TMP/slow.json" "$CGAL/star_100_1.dat" "$CGAL/star_100_2.dat" -- '{"method": "decomposition"}'
post "${URL_slow}api/sum" "$TMP/slow.json"
expect_status 503 "sum past --request-timeout 0.001"
grep -q '"error":"time limit of 0.001 s reached' "$TMP/answer" || fail "503 tells the limit: $(cat "$TMP/answer")"
grep -q '"exit_code":5' "$TMP/answer" || fail "503 has the CLI's status 5: $(cat "$TMP/answer")"

# ---- --feature: by index or KEY=VALUE, for all inputs (options) or one (the input's own key) ----
SHAPES=$DATA/../../examples/shapes.geojson
"$MSUM" sum "$SHAPES" "$Q" --feature name=ell --format json >"$TMP/cli.json"
"$MSUM" sum "$SHAPES" "$Q" --feature 2 --format json >"$TMP/cli2.json"
same_json_but_times_of "$TMP/cli.json" "$TMP/cli2.json" || fail "--feature name=ell is --feature 2"
"$MSUM" sum "$SHAPES" "$Q" --format json >"$TMP/cli0.json"
same_json_but_times_of "$TMP/cli.json" "$TMP/cli0.json" && fail "--feature name=ell differs from feature 0"
for options in '{"feature": "name=ell"}' '{"feature": 2}' '{"feature": "n=6"}'; do
  request "$TMP/req.json" "$SHAPES" "$Q" -- "$options"
  post "${U}api/sum" "$TMP/req.json"
  expect_status 200 "sum with $options"
  same_json_but_times "$TMP/cli.json" "sum with $options"
done
# an input's own "feature" (the page sends one per input) overrides the option
sed 's/{"name": "shapes.geojson", /{"name": "shapes.geojson", "feature": "code=ELL", /' "$TMP/req.json" \
  | sed 's/"options": {"feature": "n=6"}/"options": {"feature": 0}/' >"$TMP/req2.json"
grep -q '"feature": "code=ELL"' "$TMP/req2.json" || fail "the test's request has an input feature"
post "${U}api/sum" "$TMP/req2.json"
expect_status 200 "sum with an input's feature"
same_json_but_times "$TMP/cli.json" "sum with an input's feature"
request "$TMP/req.json" "$SHAPES" "$Q" -- '{"feature": "name=circle"}'
post "${U}api/sum" "$TMP/req.json"
expect_status 422 "a feature no feature has"
grep -q '"error":"shapes.geojson: no feature has name=circle (the collection has 3 features)"' "$TMP/answer" \
  || fail "422 says which feature is missing: $(cat "$TMP/answer")"
grep -q '"exit_code":2' "$TMP/answer" || fail "a missing feature is the CLI's status 2: $(cat "$TMP/answer")"
run sum "$SHAPES" "$Q" --feature name=circle
expect_rc 2 "--feature name=circle"
expect_err 'shapes.geojson: no feature has name=circle' "--feature name=circle"
request "$TMP/req.json" "$SHAPES" "$Q" -- '{"feature": 1.5}'
post "${U}api/sum" "$TMP/req.json"
expect_status 400 "a feature that is neither an index nor a string"
sed 's/{"name": "shapes.geojson", /{"name": "shapes.geojson", "features": 1, /' "$TMP/req.json" >"$TMP/req2.json"
post "${U}api/sum" "$TMP/req2.json"
expect_status 400 "an unknown input key"
grep -q 'unknown input key \\"features\\"' "$TMP/answer" || fail "400 names the input key: $(cat "$TMP/answer")"

# ---- 503: the per-request memory limit (--max-memory 2 counts each request's own heap) ----
request "$TMP/heavy.json" "$CGAL/star_100_1.dat" "$CGAL/star_100_2.dat" -- '{"method": "decomposition"}'
post "${URL_mem}api/sum" "$TMP/heavy.json"
expect_status 503 "sum past --max-memory 2"
grep -q '"error":"memory limit of 2 MB reached' "$TMP/answer" || fail "503 tells the memory limit: $(cat "$TMP/answer")"
post "${URL_mem}api/sum" "$TMP/fig5.json"
expect_status 200 "a small sum under --max-memory 2"
"$MSUM" sum "$P" "$Q" --tight --format json >"$TMP/cli.json"
same_json_but_times "$TMP/cli.json" "a small sum under --max-memory 2"
post "${U}api/sum" "$TMP/heavy.json"
expect_status 200 "the same heavy sum without a memory limit"
# Heavy requests running at the same time do not count against a small one: 6 heavy and 6 small
# at once; every heavy one fails, every small one succeeds.
for i in $(seq 6); do echo "503 heavy.json"; echo "200 fig5.json"; done >"$TMP/mixed.txt"
# shellcheck disable=SC2016
xargs -P 6 -L 1 bash -c 'got=$(curl -s -o /dev/null -w "%{http_code}" -X POST --data-binary "@$3/$1" "$2")
  [ "$got" = "$0" ] || echo "expected $0 for $1, got $got"' \
  <<<"$(awk -v u="${URL_mem}api/sum" -v t="$TMP" '{ print $1, $2, u, t }' "$TMP/mixed.txt")" >"$TMP/mixed.err"
[ ! -s "$TMP/mixed.err" ] || fail "concurrent requests under --max-memory: $(sort "$TMP/mixed.err" | uniq -c)"

# ---- Load: 300 mixed requests, 4 at a time, each checked; then the server still answers right ----
request "$TMP/good.json" "$CGAL/small_robot.dat" "$CGAL/l_shape.dat" -- '{}'
request "$TMP/invalid.json" "$DATA/bad/self-intersection-bowtie.dat" "$TMP/b.dat" -- '{}'
request "$TMP/bool.json" "$TMP/a.dat" "$TMP/b.dat" -- '{"op": "xor"}'
cp "$TMP/bad.json" "$TMP/short.json"
printf '{"inputs": [' >"$TMP/broken.json"
for i in $(seq 300); do
  case $((i % 8)) in
    0) echo "200 POST api/sum good.json $U" ;;
    1) echo "422 POST api/sum invalid.json $U" ;;
    2) echo "400 POST api/sum broken.json $U" ;;
    3) echo "404 GET nowhere - $U" ;;
    4) echo "200 POST api/boolean bool.json $U" ;;
    5) echo "413 POST api/sum big.json $U" ;;
    6) echo "503 POST api/sum heavy.json $URL_mem" ;;
    7) echo "200 POST api/sum good.json $URL_mem" ;;
  esac
done >"$TMP/load.txt"
load_start=$(date +%s.%N)
# shellcheck disable=SC2016
xargs -P 4 -L 1 bash -c '
  if [ "$1" = GET ]; then got=$(curl -s -o /dev/null -w "%{http_code}" "$3$2")
  else got=$(curl -s -o /dev/null -w "%{http_code}" -X POST --data-binary "@$4/$5" "$3$2"); fi
  [ "$got" = "$0" ] || echo "expected $0 for $1 $2 $5, got $got"
' <<<"$(awk -v t="$TMP" '{ print $1, $2, $3, $5, t, $4 }' "$TMP/load.txt")" >"$TMP/load.err"
load_end=$(date +%s.%N)
[ ! -s "$TMP/load.err" ] || fail "load: $(sort "$TMP/load.err" | uniq -c | head)"
echo "load: 300 requests in $(echo "$load_end - $load_start" | bc 2>/dev/null || echo "?") s"
post "${U}api/sum" "$TMP/fig5.json"
expect_status 200 "sum after the load"
"$MSUM" sum "$P" "$Q" --tight --format json >"$TMP/cli.json"
same_json_but_times "$TMP/cli.json" "sum after the load"
kill -0 "${SERVERS[0]}" 2>/dev/null || fail "the server is still running after the load"
post "${URL_mem}api/sum" "$TMP/fig5.json"
expect_status 200 "a small sum under --max-memory after the load"
same_json_but_times "$TMP/cli.json" "a small sum under --max-memory after the load"
kill -0 "${SERVERS[2]}" 2>/dev/null || fail "the --max-memory server is still running after the load"

# ---- A port in use is refused (exit 2), not shared with the server listening there ----
PORT=$(printf '%s' "$U" | sed 's|.*:\([0-9]*\)/$|\1|')
timeout 10 "$MSUM" serve --port "$PORT" --quiet >"$TMP/second.out" 2>"$TMP/second.err"
rc=$?
[ "$rc" -eq 2 ] || fail "a second msum serve on port $PORT exits 2, not $rc: $(cat "$TMP/second.out" "$TMP/second.err")"
grep -q "cannot listen on 127.0.0.1:$PORT" "$TMP/second.err" || fail "the second server says why: $(cat "$TMP/second.err")"

# ---- SIGTERM stops it cleanly (exit 0) ----
kill -TERM "${SERVERS[0]}"
wait "${SERVERS[0]}"
rc=$?
[ "$rc" -eq 0 ] || fail "msum serve exits 0 on SIGTERM, not $rc: $(cat "$TMP/main.err")"
finish
