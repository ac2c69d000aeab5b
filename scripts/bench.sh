#!/usr/bin/env bash
# Builds and runs every benchmark; each prints its ratios to the peer libraries measured beside it.
# Repetitions are interleaved at random, so that a slow spell of the machine hits coopdyn and its
# peer alike.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
for b in "$root"/build/bench/bench_*; do
  [ -x "$b" ] && "$b" --benchmark_repetitions=10 --benchmark_enable_random_interleaving=true \
    --benchmark_report_aggregates_only=true "$@"
done
