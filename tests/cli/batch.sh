# SPDX-License-Identifier: Apache-2.0
# msum batch: every operation's result equals its verb's --format json, lines in input order for any
# thread count, inputs inline or by path, a bad job gets an error line and the rest go on, limits per job.
source "$(dirname "$0")/common.bash"
command -v python3 >/dev/null || { echo "FAIL: python3 is needed" >&2; exit 1; }
CGAL=$DATA/cgal/test
S=$DATA/scenes
square a.dat 0 0 4
square b.dat 2 2 4
square room.dat 0 0 10
square box.dat 0 0 3
printf 'POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0))\n' >"$TMP/p.wkt"
export TMP CGAL S DATA

# The jobs: each with the verb's command line that must print the same JSON.
python3 - <<'PY'
import json, os
T, C, S, D = os.environ["TMP"], os.environ["CGAL"], os.environ["S"], os.environ["DATA"]
def path(p): return {"path": p}
def text(p): return {"name": os.path.basename(p), "text": open(p).read()}
jobs = [
  ({"op": "sum", "id": "comb", "inputs": [path(f"{C}/comb_part1.dat"), path(f"{C}/comb_part2.dat")]},
   ["sum", f"{C}/comb_part1.dat", f"{C}/comb_part2.dat", "--format", "json"]),
  ({"op": "sum", "inputs": [text(f"{T}/a.dat"), text(f"{T}/p.wkt")], "options": {"method": "decomposition", "union": "arrangement"}},
   ["sum", f"{T}/a.dat", f"{T}/p.wkt", "--method", "decomposition", "--union", "arrangement", "--format", "json"]),
  ({"op": "decompose", "id": 7, "inputs": [path(f"{C}/knife_part1.dat")], "options": {"method": "min-convex"}},
   ["decompose", f"{C}/knife_part1.dat", "--method", "min-convex", "--format", "json"]),
  ({"op": "boolean", "inputs": [path(f"{T}/a.dat"), path(f"{T}/b.dat")], "options": {"op": "xor"}},
   ["boolean", f"{T}/a.dat", f"{T}/b.dat", "--op", "xor", "--format", "json"]),
  ({"op": "cspace", "inputs": [path(f"{S}/gate_exact_fit.json")]},
   ["cspace", f"{S}/gate_exact_fit.json", "--format", "json"]),
  ({"op": "plan", "inputs": [path(f"{S}/gate_exact_fit.json")], "options": {"shortest": True}},
   ["plan", f"{S}/gate_exact_fit.json", "--shortest"]),
  ({"op": "plan", "inputs": [path(f"{S}/gate_too_narrow.json")]}, ["plan", f"{S}/gate_too_narrow.json"]),
  ({"op": "contain", "inputs": [path(f"{T}/room.dat"), path(f"{T}/box.dat")], "options": {"one": True}},
   ["contain", f"{T}/room.dat", f"{T}/box.dat", "--one"]),
  ({"op": "separate", "inputs": [path(f"{T}/a.dat"), path(f"{T}/b.dat")], "options": {"direction": "1,2"}},
   ["separate", f"{T}/a.dat", f"{T}/b.dat", "--direction", "1,2"]),
]
with open(f"{T}/jobs.jsonl", "w") as f:
  for job, _ in jobs: f.write(json.dumps(job) + "\n")
  f.write("\n")                                                     # blank: not a job
  f.write("{not json\n")                                            # line 11
  f.write(json.dumps({"op": "frobnicate", "id": "x"}) + "\n")       # line 12
  f.write(json.dumps({"op": "sum", "inputs": [path(f"{T}/a.dat"), path(f"{T}/missing.dat")]}) + "\n")  # 13
  f.write(json.dumps({"op": "sum", "inputs": [path(f"{T}/a.dat"), path(f"{D}/bad/self-intersection-bowtie.dat")]}) + "\n")  # 14
  f.write(json.dumps({"op": "sum", "inputs": [path(f"{T}/a.dat")]}) + "\n")  # 15: one input
  f.write(json.dumps({"op": "plan", "inputs": [path(f"{S}/gate_exact_fit.json")], "options": {"start": "0,1/2"}}) + "\n")  # 16
  f.write(json.dumps({"op": "sum", "id": "last", "inputs": [path(f"{T}/a.dat"), path(f"{T}/b.dat")]}) + "\n")  # 17
with open(f"{T}/commands", "w") as f:
  for _, argv in jobs: f.write("\t".join(argv) + "\n")
  f.write("\t".join(["sum", f"{T}/a.dat", f"{T}/b.dat", "--format", "json"]) + "\n")
PY

# The verbs' own outputs, one file each.
i=0
while IFS=$'\t' read -r -a argv; do
  i=$((i + 1))
  "$MSUM" "${argv[@]}" >"$TMP/cli.$i" 2>/dev/null
done <"$TMP/commands"

run batch "$TMP/jobs.jsonl" --threads 1
cp "$TMP/out" "$TMP/one.jsonl"; one_rc=$rc
run batch "$TMP/jobs.jsonl" --threads 3
cp "$TMP/out" "$TMP/three.jsonl"
"$MSUM" batch - --threads 2 <"$TMP/jobs.jsonl" >"$TMP/stdin.jsonl" 2>/dev/null

python3 - "$TMP" <<'PY' || fail "batch results"
import json, sys
T = sys.argv[1]
def strip(v):  # timings differ from run to run
  if isinstance(v, dict): return {k: strip(x) for k, x in v.items() if not k.startswith("ms_") and k != "milliseconds"}
  if isinstance(v, list): return [strip(x) for x in v]
  return v
def lines(name): return [json.loads(l) for l in open(f"{T}/{name}")]
assert strip(lines("one.jsonl")) == strip(lines("three.jsonl")) == strip(lines("stdin.jsonl")), "thread counts differ"
for name in ("one.jsonl", "stdin.jsonl"):
  out = lines(name)
  assert [o["line"] for o in out] == [1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14, 15, 16, 17], [o["line"] for o in out]
  cli = [json.load(open(f"{T}/cli.{i}")) for i in range(1, 11)]
  good = out[:9] + out[-1:]
  for k, (o, c) in enumerate(zip(good, cli)):
    assert o["ok"] is True, (k, o)
    assert strip(o["result"]) == strip(c), f"job {o['line']}: not the verb's JSON"
    assert list(o["result"].keys()) == list(c.keys()), f"job {o['line']}: key order"
  assert out[0]["id"] == "comb" and out[2]["id"] == 7 and out[-1]["id"] == "last" and "id" not in out[1]
  assert out[6]["result"]["reachable"] is False
  bad = {o["line"]: o for o in out if not o["ok"]}
  assert sorted(bad) == [11, 12, 13, 14, 15, 16], sorted(bad)
  assert bad[11]["status"] == 400 and bad[11]["exit_code"] == 2 and "not a JSON object" in bad[11]["error"]
  assert bad[12]["id"] == "x" and '"op" must be one of sum, decompose' in bad[12]["error"]
  assert bad[13]["exit_code"] == 66 and bad[13]["file"].endswith("missing.dat") and bad[13]["code"] == "io"
  assert bad[14]["exit_code"] == 3 and bad[14]["file"].endswith("self-intersection-bowtie.dat") and "vertex" in bad[14]
  assert bad[15]["status"] == 400 and "expected 2 inputs, got 1" in bad[15]["error"]
  assert bad[16]["exit_code"] == 3 and bad[16]["code"] == "blocked" and "overlaps obstacle 5" in bad[16]["error"]
PY

# The exit status: the first failed job's (line 11, a malformed job: 2).
[ "$one_rc" -eq 2 ] || fail "exit status of the batch: $one_rc, expected 2 (the first failure, line 11)"
# Every job good: 0; with -o the summary counts jobs.
head -9 "$TMP/jobs.jsonl" >"$TMP/good.jsonl"
run batch "$TMP/good.jsonl" -o "$TMP/good.out"
expect_rc 0 "a good batch"
expect_err "9 jobs, 0 failed" "the summary with -o"
[ "$(wc -l <"$TMP/good.out")" -eq 9 ] || fail "one line per job in the -o file"
# An empty batch writes nothing and succeeds.
run batch /dev/null
expect_rc 0 "an empty batch"
[ -s "$TMP/out" ] && fail "an empty batch writes nothing"
# A job past --job-timeout gets a limit line (503, status 5); the next job still runs.
printf '%s\n' "{\"op\": \"sum\", \"inputs\": [{\"path\": \"$CGAL/star_100_1.dat\"}, {\"path\": \"$CGAL/star_100_2.dat\"}], \"options\": {\"method\": \"decomposition\"}}" \
  "{\"op\": \"sum\", \"inputs\": [{\"path\": \"$TMP/a.dat\"}, {\"path\": \"$TMP/b.dat\"}]}" >"$TMP/slow.jsonl"
run batch "$TMP/slow.jsonl" --job-timeout 0.001 --threads 1
expect_rc 5 "a job past --job-timeout"
grep -q '^{"line":1,"ok":false,"status":503,"error":"time limit of 0.001 s reached' "$TMP/out" || fail "the limit line: $(head -c 300 "$TMP/out")"
grep -q '"exit_code":5' "$TMP/out" || fail "the limit line has status 5"
sed -n 2p "$TMP/out" | grep -q '^{"line":2,"ok":true' || fail "the job after a limit runs: $(sed -n 2p "$TMP/out" | head -c 300)"
# Usage errors of batch itself.
run batch "$TMP/none.jsonl"
expect_rc 66 "a missing jobs file"
expect_err "none.jsonl: cannot open the jobs file" "names the jobs file"
run batch "$TMP/good.jsonl" --threads -1
expect_rc 2 "--threads -1"
finish
