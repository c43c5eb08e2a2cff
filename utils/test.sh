#!/usr/bin/env bash
# The README's second command (and what .ci/run runs): set up a fresh Debian machine, build
# rigc once with Ninja, and run every test through ctest (GoogleTest units and the lit suite).
# The sanitizer build and the fuzzers are the reliability run, utils/reliability.sh: a second
# and a third build of everything, so not part of every CI run (docs/reliability.md).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${RIGC_BUILD_DIR:-$root/build}"
start=$(date +%s)
bash "$root/utils/setup.sh"
bash "$root/utils/build.sh"
echo "test: setup and build took $(( $(date +%s) - start )) s"
start=$(date +%s)
ctest --test-dir "$build" --output-on-failure -j2
echo "test: ctest took $(( $(date +%s) - start )) s"
