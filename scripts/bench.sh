#!/usr/bin/env bash
# Builds and runs every benchmark; each prints its ratios to the peer libraries measured beside it.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
for b in "$root"/build/bench/bench_*; do
  [ -x "$b" ] && "$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true "$@"
done
