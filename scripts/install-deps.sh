#!/usr/bin/env bash
# Installs skelhex's build and test dependencies on Debian 12 from Debian's own packages.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libcgal-dev libeigen3-dev libcli11-dev nlohmann-json3-dev libgmp-dev libmpfr-dev libboost-dev
  libtbb-dev liblbfgspp-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang clang-14 libclang-rt-14-dev libfuzzer-14-dev
  python3 python3-numpy python3-scipy
  python3-dev pybind11-dev python3-pytest
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo_cmd apt-get update -qq
  $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
