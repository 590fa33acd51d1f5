#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs the Debian packages msum's build and tests need, skipping those already present.
set -euo pipefail
packages=(cmake g++ make libgmp-dev libgtest-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev ccache
  pkg-config libcpp-httplib-dev curl)
# --with-cgal: the CGAL oracle's headers; --with-fuzz: clang and its sanitizer and libFuzzer
# runtimes (scripts/test.sh's ASan+UBSan build and scripts/fuzz.sh); --with-browser: headless
# Chromium and Selenium for the optional page test of msum serve (tests/cli/serve_page.sh).
for option in "$@"; do
  case "$option" in
    --with-cgal) packages+=(libcgal-dev) ;;
    --with-fuzz) packages+=(clang libclang-rt-14-dev) ;;
    --with-browser) packages+=(chromium chromium-driver python3-selenium) ;;
    *) echo "deps.sh: unknown option $option (expected --with-cgal, --with-fuzz, --with-browser)" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [[ $(id -u) -eq 0 ]] || sudo="sudo"
  # Another install (unattended-upgrades, a colleague's build) may hold the dpkg or lists lock:
  # wait for it, up to MSUM_APT_LOCK_TIMEOUT seconds (default 600), instead of failing at once.
  lock=(-o "DPkg::Lock::Timeout=${MSUM_APT_LOCK_TIMEOUT:-600}")
  echo "installing: ${missing[*]}" >&2
  $sudo apt-get "${lock[@]}" update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get "${lock[@]}" install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
