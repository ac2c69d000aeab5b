#!/usr/bin/env bash
# Sets up the machine, builds everything and runs every test: the README's test command.
# The suite runs twice: built by g++ (build/, static libraries, with the Python package, its
# pytest suite and the report's browser test) and by Debian's clang under AddressSanitizer and
# UndefinedBehaviorSanitizer (build-clang/, scripts/sanitize.sh), so every landing is sanitized.
# Between them, the consumer tests: the installed package used from separate projects
# (tests/consumers.sh: the static g++ build and a shared one it makes, three sets of compiler
# flags, pkg-config). Last, a smoke run of the fuzzers in the sanitized build (scripts/fuzz.sh:
# their seeds, the regression inputs and 5 s of mutation each).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=$(nproc 2>/dev/null || echo 2)
"$root/scripts/setup.sh"
# The benchmarks are built and run by scripts/bench.sh, not here.
COOPDYN_BUILD_BENCHMARKS=OFF "$root/scripts/build.sh"
echo "== the test suite built by g++"
(cd "$root/build" && ctest --output-on-failure -j "$jobs" --timeout 600)
echo "== coopdyn as a dependency"
"$root/tests/consumers.sh" "$root"
echo "== the test suite built by clang, under AddressSanitizer and UndefinedBehaviorSanitizer"
"$root/scripts/sanitize.sh"
echo "== the fuzzers, a smoke run"
"$root/scripts/fuzz.sh" 5 "$root/build-clang"
