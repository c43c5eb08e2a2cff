#!/usr/bin/env bash
# The README's second command (and what .ci/run runs): set up a fresh Debian machine, build
# rigc once with Ninja, and run every test through ctest (GoogleTest units and the lit suite).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${RIGC_BUILD_DIR:-$root/build}"
bash "$root/utils/setup.sh"
bash "$root/utils/build.sh"
ctest --test-dir "$build" --output-on-failure -j2
