#!/usr/bin/env bash
# Installs every Debian package coopdyn needs to build, test and benchmark, then the report's
# front-end packages from the npm registry (report/package-lock.json pins them).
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
  chromium               # the HTML report's browser tests (headless, driven by playwright-core)
)
# Node.js and npm bundle the report's front end: the machine's own when it has them, Debian's otherwise.
command -v node >/dev/null && command -v npm >/dev/null || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  echo "coopdyn setup: installing ${missing[*]}" >&2
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

# The report's npm packages, exactly as the lock file has them, when they are missing or older than it.
front_end="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/report"
installed="$front_end/node_modules/.package-lock.json"
if [ ! -f "$installed" ] || [ "$front_end/package-lock.json" -nt "$installed" ]; then
  echo "coopdyn setup: npm ci in report/" >&2
  (cd "$front_end" && npm ci --no-audit --no-fund --loglevel=error >&2)
fi
