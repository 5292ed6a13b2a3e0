#!/usr/bin/env bash
# Set-up for a fresh Debian 12 (bookworm) machine: installs what is missing (as root, through
# apt-get), then configures and builds shearbox in ./build (Release). Safe to rerun.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake g++ make pkg-config git
  libeigen3-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  googletest libgtest-dev libbenchmark-dev
  libbullet-dev
  liggghts
  libopenmpi-dev openmpi-bin gnuplot-nox povray
)
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  if [[ $(id -u) -ne 0 ]]; then
    echo "setup: these packages are missing and installing them needs root: ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y --no-install-recommends "${missing[@]}" ||
    { apt-get update && apt-get install -y --no-install-recommends "${missing[@]}"; }
fi

jobs=$(nproc)
cmake -S . -B build -DCMAKE_BUILD_TYPE="${SHEARBOX_BUILD_TYPE:-Release}" >/dev/null
cmake --build build -j "$jobs"
