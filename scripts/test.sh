#!/usr/bin/env bash
# Sets up the machine, builds everything and runs every test: the README's test command.
# The suite runs twice: built by g++ (build/) and by Debian's clang (build-clang/, no benchmarks);
# before them, the consumer tests: the installed package used from separate projects
# (tests/consumers.sh: static and shared, three sets of compiler flags, pkg-config).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=$(nproc 2>/dev/null || echo 2)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
echo "== coopdyn as a dependency"
"$root/tests/consumers.sh" "$root"
CC=clang CXX=clang++ cmake -S "$root" -B "$root/build-clang" -DCMAKE_BUILD_TYPE=Release \
  -DCOOPDYN_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$root/build-clang" -j "$jobs"
echo "== the test suite built by clang"
(cd "$root/build-clang" && ctest --output-on-failure -j "$jobs" --timeout 600)
echo "== the test suite built by g++"
cd "$root/build"
ctest --output-on-failure -j "$jobs" --timeout 600
