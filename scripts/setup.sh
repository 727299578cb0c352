#!/usr/bin/env bash
# Installs vmbeam's build dependencies from Debian's packages, then configures and builds
# (Release) into ./build. Safe to run again: apt and CMake skip what is already done.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libsuitesparse-dev liblapack-dev libspectra-dev libgtest-dev
  libtomlplusplus-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  python3 python3-matplotlib
  pybind11-dev python3-dev python3-numpy  # the Python module (apps/python)
  python3-vtk9  # reads the .vtu output back in tests/output (the test needs only the standard library without it)
  libopenmpi-dev openmpi-bin
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  as_root=()
  [ "$(id -u)" -eq 0 ] || as_root=(sudo)
  "${as_root[@]}" apt-get update
  DEBIAN_FRONTEND=noninteractive "${as_root[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"
