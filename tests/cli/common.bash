# SPDX-License-Identifier: Apache-2.0
# Helpers for the CLI test scripts (sourced by them; not a test itself): run msum, check status and messages.
set -u
MSUM=$1
DATA=$2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
failures=0

# run ARGS...: runs msum; sets rc, and leaves stdout in $TMP/out, stderr in $TMP/err.
run() {
  "$MSUM" "$@" >"$TMP/out" 2>"$TMP/err"
  rc=$?
}

fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

# expect_rc STATUS WHAT
expect_rc() {
  [ "$rc" -eq "$1" ] || fail "$2: exit status $rc, expected $1; stderr: $(head -c 600 "$TMP/err")"
}

# expect_err REGEX WHAT: stderr matches REGEX (extended, case-insensitive).
expect_err() {
  grep -Eiq -- "$1" "$TMP/err" || fail "$2: stderr does not match /$1/: $(head -c 600 "$TMP/err")"
}

# expect_out_file FILE WHAT: stdout equals FILE byte for byte.
expect_out_file() {
  cmp -s "$TMP/out" "$1" || fail "$2: stdout differs: $(diff "$1" "$TMP/out" | head -20)"
}

# square NAME X0 Y0 SIDE: writes a counter-clockwise square as a .dat file.
square() {
  printf '4\n%s %s\n%s %s\n%s %s\n%s %s\n' "$2" "$3" "$(($2 + $4))" "$3" "$(($2 + $4))" "$(($3 + $4))" \
    "$2" "$(($3 + $4))" >"$TMP/$1"
}

finish() {
  if [ "$failures" -gt 0 ]; then
    echo "$failures failure(s)" >&2
    exit 1
  fi
  echo "all passed"
}
