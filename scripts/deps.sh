#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs the Debian packages msum's build and tests need, skipping those already present.
set -euo pipefail
packages=(cmake g++ make libgmp-dev libgtest-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev ccache)
if [[ "${1:-}" == "--with-cgal" ]]; then packages+=(libcgal-dev); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [[ $(id -u) -eq 0 ]] || sudo="sudo"
  echo "installing: ${missing[*]}" >&2
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
