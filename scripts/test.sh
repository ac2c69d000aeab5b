#!/usr/bin/env bash
# Sets up the machine, builds everything and runs every test: the README's test command.
# The suite runs twice: built by g++ (build/, static libraries, with the Python package and its
# pytest suite) and by Debian's clang (build-clang/, shared libraries, no benchmarks); before them,
# the consumer tests: the installed package used from separate projects (tests/consumers.sh: the
# static g++ build and the shared clang build, three sets of compiler flags, pkg-config). Last, a
# smoke run of the fuzzers in the clang build (scripts/fuzz.sh: their seeds, the regression inputs
# and 5 s of mutation each; the library itself not instrumented there).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=$(nproc 2>/dev/null || echo 2)
"$root/scripts/setup.sh"
# The benchmarks are built and run by scripts/bench.sh, not here: the test command stays well within CI's 30 minutes.
COOPDYN_BUILD_BENCHMARKS=OFF "$root/scripts/build.sh"
# The clang build is the shared-library one (its tests run against the .so files, and the
# consumer tests install it), at -O1: what it checks is the second compiler, not the speed. The
# report's browser tests run once, in the g++ build: the page is the same whoever compiled the tool.
CC=clang CXX=clang++ cmake -S "$root" -B "$root/build-clang" -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=ON \
  -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" -DCOOPDYN_BUILD_BENCHMARKS=OFF -DCOOPDYN_BUILD_FUZZERS=ON \
  -DCOOPDYN_BROWSER_TESTS=OFF >/dev/null
cmake --build "$root/build-clang" -j "$jobs"
echo "== coopdyn as a dependency"
COOPDYN_SHARED_BUILD="$root/build-clang" "$root/tests/consumers.sh" "$root"
echo "== the test suite built by clang"
(cd "$root/build-clang" && ctest --output-on-failure -j "$jobs" --timeout 600)
echo "== the test suite built by g++"
cd "$root/build"
ctest --output-on-failure -j "$jobs" --timeout 600
echo "== the fuzzers, a smoke run"
"$root/scripts/fuzz.sh" 5 "$root/build-clang"
