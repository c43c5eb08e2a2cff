#!/usr/bin/env bash
# The README's second command (and what .ci/run runs): set up a fresh Debian machine, build
# rigc once with Ninja, and run every test through ctest (GoogleTest units and the lit suite).
# Then the reliability passes (docs/reliability.md): the same suite built with AddressSanitizer
# and UndefinedBehaviorSanitizer in build-asan/, and a short libFuzzer smoke of every fuzz
# target (utils/fuzz.sh, RIGC_FUZZ_SMOKE_SECONDS per target, default 10; 0 skips both).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${RIGC_BUILD_DIR:-$root/build}"
bash "$root/utils/setup.sh"
bash "$root/utils/build.sh"
ctest --test-dir "$build" --output-on-failure -j2

smoke="${RIGC_FUZZ_SMOKE_SECONDS:-10}"
[ "$smoke" = 0 ] && exit 0
asan="${RIGC_ASAN_BUILD_DIR:-$root/build-asan}"
start=$(date +%s)
cmake -S "$root" -B "$asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRIGC_SANITIZE=ON \
      -DRIGC_BUILD_BENCH=OFF >/dev/null
ninja -C "$asan" -j2
# halt_on_error: the first finding fails the test that made it; leaks are findings too.
ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest --test-dir "$asan" --output-on-failure -j2
echo "test: sanitizer build and tests took $(( $(date +%s) - start )) s"
start=$(date +%s)
bash "$root/utils/fuzz.sh" "$smoke"
echo "test: fuzz smoke took $(( $(date +%s) - start )) s"
