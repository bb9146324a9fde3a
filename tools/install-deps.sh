#!/usr/bin/env bash
# Installs the Debian 12 packages satsim needs to build, test and plot (as root).
# Safe to rerun: apt-get skips what is already installed.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libbullet-dev libeigen3-dev libosmesa6-dev libpng-dev libgtest-dev libbenchmark-dev
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libfreetype-dev fonts-dejavu-core
  gnuplot-nox
  parallel                      # GNU parallel: the scripts of satsim sweep / bench paper --emit parallel
  python3                       # tools/section5_study.py and its test
  python3-dev pybind11-dev python3-numpy python3-pytest   # the satsim Python package (python/) and its tests
  clang-14 libclang-rt-14-dev   # tools/fuzz.sh: libFuzzer with ASan/UBSan
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
