#!/usr/bin/env bash
# coopdyn as a dependency (docs/conventions.md, "Using coopdyn from another project"): installs the
# static build (build/) and a shared one ($COOPDYN_SHARED_BUILD, or build-shared/ made here) into
# scratch prefixes, then builds the
# program of examples/cpp as a separate CMake project against each, with default flags,
# -mavx2 -mfma and -march=native; each must print what the library's own build of it prints.
# Then one build through pkg-config, and one that overrides Eigen's alignment, which must fail to
# link with a message that names it. Argument: the source folder (default: this checkout).
set -uo pipefail
root=$(cd "${1:-$(dirname "${BASH_SOURCE[0]}")/..}" && pwd)
jobs=$(nproc 2>/dev/null || echo 2)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
urdf="$root/tests/data/two_link_arm.urdf"
# Each check runs in the background, as many at a time as there are cores (each is one compile
# and one run); their outcomes are reported in order when all have ended.
checks=0
check() {  # name, then the command whose success is the check
  local name=$1
  shift
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n; done
  checks=$((checks + 1))
  echo "$name" >"$scratch/check-$checks.name"
  (if "$@" >"$scratch/check-$checks.log" 2>&1; then echo ok; else echo FAILED; fi >"$scratch/check-$checks.outcome") &
}
report() {
  wait
  local passed=0 failed=0 k
  for k in $(seq 1 "$checks"); do
    echo "consumer: $(cat "$scratch/check-$k.name"): $(cat "$scratch/check-$k.outcome")"
    if [ "$(cat "$scratch/check-$k.outcome")" = ok ]; then
      passed=$((passed + 1))
    else
      failed=$((failed + 1))
      tail -20 "$scratch/check-$k.log"
    fi
  done
  echo "consumers: $passed passed, $failed failed"
  [ "$failed" -eq 0 ]
}

set -e
expected=$("$root/build/example_urdf_dynamics" "$urdf")
cmake --install "$root/build" --prefix "$scratch/static" >/dev/null
# A shared build: COOPDYN_SHARED_BUILD names one made already (scripts/test.sh's clang build),
# else one is made here.
shared_build=${COOPDYN_SHARED_BUILD:-}
if [ -z "$shared_build" ]; then
  shared_build="$root/build-shared"
  cmake -S "$root" -B "$shared_build" -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=ON \
    -DCOOPDYN_BUILD_TESTS=OFF -DCOOPDYN_BUILD_BENCHMARKS=OFF -DCOOPDYN_BUILD_CLI=OFF >/dev/null
  cmake --build "$shared_build" -j "$jobs" >/dev/null
fi
cmake --install "$shared_build" --prefix "$scratch/shared" >/dev/null
set +e

build_and_compare() {  # prefix, flags
  local prefix=$1 flags=$2 dir
  dir="$scratch/consumer-$(basename "$prefix")-$(echo "$flags" | tr -c 'a-z0-9' '_')"
  cmake -S "$root/tests/consumer" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_CXX_FLAGS="$flags" &&
    cmake --build "$dir" &&
    [ "$("$dir/consumer" "$urdf")" = "$expected" ]
}
for kind in static shared; do
  for flags in "" "-mavx2 -mfma" "-march=native"; do
    check "$kind library, flags '${flags:-default}'" build_and_compare "$scratch/$kind" "$flags"
  done
done

# Without CMake: the flags and libraries pkg-config gives.
pkg_config_build() {
  local flags
  flags=$(PKG_CONFIG_PATH="$scratch/shared/lib/pkgconfig" pkg-config --cflags --libs coopdyn) &&
    g++ -std=c++20 -O2 -march=native "$root/examples/cpp/urdf_dynamics.cpp" -o "$scratch/pc_consumer" $flags \
      -Wl,-rpath,"$scratch/shared/lib" &&
    [ "$("$scratch/pc_consumer" "$urdf")" = "$expected" ]
}
check "pkg-config, shared library, -march=native" pkg_config_build

# A program that sets another alignment than the package's is refused when it links, by name.
refused_at_link_time() {
  # As the issue's user did: the alignment set to 16, but not the allocator.
  ! g++ -std=c++20 -O2 -mavx2 -I"$scratch/static/include" -I/usr/include/eigen3 -DEIGEN_MAX_ALIGN_BYTES=16 \
    -DEIGEN_MAX_STATIC_ALIGN_BYTES=16 "$root/examples/cpp/urdf_dynamics.cpp" -o "$scratch/mismatch" \
    -L"$scratch/static/lib" -lcoopdyn_spatial 2>"$scratch/link.txt" &&
    grep -q "compiled_with_EIGEN_MAX_ALIGN_BYTES_16_and_EIGEN_MAX_STATIC_ALIGN_BYTES_16_and_EIGEN_MALLOC_ALREADY_ALIGNED_0" \
      "$scratch/link.txt"
}
check "another Eigen alignment fails to link, naming it" refused_at_link_time

report
