#!/usr/bin/env bash
# Installs every Debian package coopdyn needs to build, test and benchmark.
# A fresh Debian 12 machine has none of the libraries; run as root (or with sudo available).
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  clang                  # the second compiler the test suite is built with
  libclang-rt-14-dev     # clang's sanitizers and libFuzzer (scripts/fuzz.sh, scripts/sanitize.sh)
  libeigen3-dev          # linear algebra
  libyaml-cpp-dev        # scenario files
  liburdfdom-dev         # URDF parsing
  libcli11-dev           # command-line parsing
  nlohmann-json3-dev     # JSON summaries
  libgtest-dev libgmock-dev  # unit tests
  libbenchmark-dev       # benchmarks
  liborocos-kdl-dev      # test oracle: single-robot dynamics
  libmujoco-dev          # test/benchmark oracle: welded closed chains
  libqhull-dev           # MuJoCo's CMake target names its include folder
  libsimbody-dev         # test oracle: exact closed chains in motion
  coinor-libipopt-dev    # test oracle: the load-distribution QP
  python3-dev pybind11-dev python3-numpy  # the Python package, for Debian's /usr/bin/python3
  python3-pytest         # its tests
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
echo "coopdyn setup: installing ${missing[*]}" >&2
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
