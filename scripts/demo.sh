#!/usr/bin/env bash
# Sets up the machine, builds coopdyn and runs its built-in demo: the README's main command.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh" coopdyn >/dev/null
"$root/build/coopdyn" demo "$@"
