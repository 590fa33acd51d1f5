# SPDX-License-Identifier: Apache-2.0
# scripts/deps.sh waits for the apt/dpkg lock (DPkg::Lock::Timeout) on every apt-get call; run against
# stub dpkg-query, apt-get and sudo on PATH, so nothing is installed.
source "$(dirname "$0")/common.bash"
DEPS=$DATA/../../scripts/deps.sh
mkdir "$TMP/bin"
printf '#!/bin/sh\nexit 1\n' >"$TMP/bin/dpkg-query"                      # nothing is installed
printf '#!/bin/sh\necho "$*" >>"%s/apt.log"\n' "$TMP" >"$TMP/bin/apt-get"  # records each call
printf '#!/bin/sh\nexec "$@"\n' >"$TMP/bin/sudo"
chmod +x "$TMP/bin/"*

PATH="$TMP/bin:$PATH" bash "$DEPS" >"$TMP/out" 2>"$TMP/err" || fail "deps.sh with stubs: $(cat "$TMP/err")"
[ "$(grep -c . "$TMP/apt.log")" -eq 2 ] || fail "deps.sh calls apt-get twice (update, install): $(cat "$TMP/apt.log")"
grep -q -- "-o DPkg::Lock::Timeout=600 update" "$TMP/apt.log" || fail "apt-get update waits for the lock: $(cat "$TMP/apt.log")"
grep -q -- "-o DPkg::Lock::Timeout=600 install" "$TMP/apt.log" || fail "apt-get install waits for the lock: $(cat "$TMP/apt.log")"

rm "$TMP/apt.log"
MSUM_APT_LOCK_TIMEOUT=5 PATH="$TMP/bin:$PATH" bash "$DEPS" >"$TMP/out" 2>"$TMP/err" || fail "deps.sh with a timeout"
grep -q -- "DPkg::Lock::Timeout=5 install" "$TMP/apt.log" || fail "MSUM_APT_LOCK_TIMEOUT sets the wait: $(cat "$TMP/apt.log")"
finish
