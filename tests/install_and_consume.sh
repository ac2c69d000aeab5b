#!/usr/bin/env bash
# Installs the built coopdyn into a scratch prefix, builds a consumer with find_package(coopdyn)
# and runs it. Arguments: the build folder, the source folder.
set -euo pipefail
build=$1
source=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
cmake -S "$source/tests/consumer" -B "$scratch/consumer" -DCMAKE_PREFIX_PATH="$scratch/prefix" >/dev/null
cmake --build "$scratch/consumer" >/dev/null
"$scratch/consumer/consumer" "$source/tests/data/two_link_arm.urdf"
