#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs Debian's python3-matplotlib (the experiments' plots) unless present, waiting for the apt lock as scripts/deps.sh does.
set -euo pipefail
if ! dpkg-query -W -f='${Status}' python3-matplotlib 2>/dev/null | grep -q "install ok installed"; then
  sudo=""
  [[ $(id -u) -eq 0 ]] || sudo="sudo"
  lock=(-o "DPkg::Lock::Timeout=${MSUM_APT_LOCK_TIMEOUT:-600}")
  echo "installing: python3-matplotlib" >&2
  $sudo apt-get "${lock[@]}" update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get "${lock[@]}" install -y -qq --no-install-recommends python3-matplotlib >/dev/null
fi
