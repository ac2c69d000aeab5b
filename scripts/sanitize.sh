#!/usr/bin/env bash
# The whole test suite built by Debian's clang with AddressSanitizer and UndefinedBehaviorSanitizer
# (build-clang/: static libraries, -O1, no benchmarks, the fuzz targets beside it); any report
# fails the run. The test command (scripts/test.sh) runs this as its second compiler's build, so
# every landing is sanitized.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=$(nproc 2>/dev/null || echo 2)
"$root/scripts/setup.sh"
build="$root/build-clang"
# The report's browser test runs once, in the g++ build: the page is the same whoever compiled the tool.
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g -DNDEBUG" \
  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCOOPDYN_BUILD_BENCHMARKS=OFF -DCOOPDYN_BUILD_REPORT=ON -DCOOPDYN_SANITIZED=ON -DCOOPDYN_BUILD_FUZZERS=ON -DCOOPDYN_BROWSER_TESTS=OFF >/dev/null
cmake --build "$build" -j "$jobs"
# The allocation counters replace operator new, which AddressSanitizer also replaces: not built here.
cd "$build"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --output-on-failure -j "$jobs" --timeout 1200
