#!/usr/bin/env bash
# Installs the Debian 12 packages the package, its tests and examples need, if missing
# (doxygen: the `documentation` test builds the manual and fails on any warning).
set -euo pipefail
packages=(g++ cmake make ccache libcgal-dev libeigen3-dev libboost-dev libboost-test-dev
          libgmp-dev libmpfr-dev libpng-dev zlib1g-dev libsuitesparse-dev libopenblas-dev libopenmesh-dev libtbb-dev
          doxygen)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
