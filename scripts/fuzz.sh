#!/usr/bin/env bash
# Fuzzes the scenario loader, the URDF loader and the DH parser with libFuzzer (Debian's clang),
# the whole library built with AddressSanitizer and UndefinedBehaviorSanitizer (build-fuzz/).
#   scripts/fuzz.sh [SECONDS_PER_TARGET [BUILD_DIR]]   (default 60, build-fuzz)
#   FUZZ_RUNS=1000000 scripts/fuzz.sh 3600            stop each target after that many executions
# With a BUILD_DIR already configured with -DCOOPDYN_BUILD_FUZZERS=ON (the CI's sanitized clang
# build, scripts/sanitize.sh) the targets are built there as it is: a smoke run, the library under
# the sanitizers but without libFuzzer's coverage of its own code.
# Seeds: examples/*.yaml and tests/fuzz/regressions/, tests/data/*.urdf, tests/fuzz/seeds/dh/; each target's corpus grows in
# build-fuzz/corpus/<target>. A crash leaves its input as build-fuzz/crash-*: make it a test.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-60}
build="${2:-$root/build-fuzz}"
jobs=$(nproc 2>/dev/null || echo 2)
[ -n "${2:-}" ] || CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -g" \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer" \
  -DCOOPDYN_BUILD_FUZZERS=ON -DCOOPDYN_BUILD_TESTS=OFF -DCOOPDYN_BUILD_BENCHMARKS=OFF -DCOOPDYN_BUILD_CLI=OFF >/dev/null
cmake --build "$build" -j "$jobs" --target fuzz_scenario fuzz_urdf fuzz_dh
declare -A seeds=([fuzz_scenario]="$root/examples $root/tests/fuzz/regressions" [fuzz_urdf]="$root/tests/data $root/tests/fuzz/regressions/urdf"
                  [fuzz_dh]="$root/tests/fuzz/seeds/dh")
cd "$build"
for target in fuzz_scenario fuzz_urdf fuzz_dh; do
  corpus="$build/corpus/$target"
  mkdir -p "$corpus"
  echo "== $target for $seconds s"
  # Debian's urdfdom leaks on some malformed documents (inside urdf::parseURDF): not coopdyn's to fix.
  leaks=1
  [ "$target" != fuzz_urdf ] || leaks=0
  ASAN_OPTIONS="detect_leaks=$leaks" "./$target" -max_total_time="$seconds" ${FUZZ_RUNS:+-runs=$FUZZ_RUNS} -max_len=65536 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    "$corpus" ${seeds[$target]} 2>&1 | grep -E "^(stat::number_of_executed_units|stat::peak_rss_mb|#[0-9]+ +DONE)|ERROR|SUMMARY|Test unit written" || true
  failing=$(find "$build" -maxdepth 1 \( -name 'crash-*' -o -name 'timeout-*' -o -name 'oom-*' \) | head -3)
  if [ -n "$failing" ]; then
    echo "$target found a failing input: $failing" >&2
    exit 1
  fi
done
