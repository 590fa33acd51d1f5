# SPDX-License-Identifier: Apache-2.0
# The page of msum serve in headless Chromium (serve_page.py); skipped, saying so, when chromium,
# chromedriver or python3-selenium is missing (scripts/deps.sh --with-browser installs them).
source "$(dirname "$0")/common.bash"
PY=""
for candidate in /usr/bin/python3 python3; do
  if command -v "$candidate" >/dev/null && "$candidate" -c 'import selenium' 2>/dev/null; then PY=$candidate; break; fi
done
if [ -z "$PY" ] || [ ! -x /usr/bin/chromedriver ] || ! command -v chromium >/dev/null; then
  echo "skipped: the page test needs chromium, chromium-driver and python3-selenium (scripts/deps.sh --with-browser)"
  exit 0
fi
"$MSUM" serve --port 0 --quiet >"$TMP/serve.out" 2>"$TMP/serve.err" &
SERVER=$!
trap 'kill "$SERVER" 2>/dev/null; wait "$SERVER" 2>/dev/null; rm -rf "$TMP"' EXIT
for _ in $(seq 100); do
  URL=$(grep -o 'http://127\.0\.0\.1:[0-9]*/' "$TMP/serve.out")
  [ -n "$URL" ] && break
  sleep 0.05
done
[ -n "$URL" ] || { echo "FAIL: msum serve did not start: $(cat "$TMP/serve.err")" >&2; exit 1; }

EXAMPLES=$DATA/../../examples
"$MSUM" sum "$EXAMPLES/fig5.dat" "$EXAMPLES/fig5_q.dat" --format json >"$TMP/cli.json"
AREA=$(sed -n 's/^  "area": "\(.*\)",$/\1/p' "$TMP/cli.json")
VERTICES=$(sed -n 's/^    "output_vertices": \([0-9]*\),$/\1/p' "$TMP/cli.json")
SHOT=$(cd "$(dirname "$MSUM")" && pwd)/serve_page.png
"$PY" "$(dirname "$0")/serve_page.py" "$URL" "$AREA" "$VERTICES" "$(cd "$DATA/bad" && pwd)/self-intersection-bowtie.dat" \
  "$SHOT" "$MSUM" "$(cd "$EXAMPLES" && pwd)" "$TMP" || fail "the page in Chromium (see above)"
[ -s "$SHOT" ] && echo "screenshots: $SHOT, ${SHOT%.png}_compare.png, ${SHOT%.png}_drawn.png"
finish
