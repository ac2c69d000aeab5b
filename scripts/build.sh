#!/usr/bin/env bash
# Configures and builds coopdyn in build/ (Release), with the Python package for Debian's interpreter
# (build/python/coopdyn). Arguments are build targets (default: all); COOPDYN_BUILD_BENCHMARKS=OFF
# leaves the benchmarks out.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DCOOPDYN_BUILD_PYTHON=ON -DCOOPDYN_PYTHON=/usr/bin/python3 \
  -DCOOPDYN_BUILD_BENCHMARKS="${COOPDYN_BUILD_BENCHMARKS:-ON}" -DCOOPDYN_BUILD_REPORT=ON >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$root/build" -j "$jobs" "${targets[@]}"
