#!/usr/bin/env bash
# First command of the README: installs what a fresh Debian 12 machine is missing,
# configures, builds (deriving and generating the solvers) and runs `otgen report`.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(g++ cmake make pkg-config libginac-dev libcln-dev libeigen3-dev libfmt-dev
          libgtest-dev libbenchmark-dev gnuplot-nox clang nlohmann-json3-dev)
# The Python module (python/): pybind11, and Debian's interpreter's NumPy, pytest, matplotlib.
packages+=(python3-dev python3-pybind11 python3-numpy python3-pytest python3-matplotlib)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
./build/tools/cli/otgen report --out build/report
