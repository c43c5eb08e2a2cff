#!/usr/bin/env bash
# The reliability run (docs/reliability.md): the whole test suite built with AddressSanitizer
# and UndefinedBehaviorSanitizer in build-asan/, then every libFuzzer target for SECONDS each
# (utils/fuzz.sh; default 10, a smoke; 600 is the ten-minute run the reliability issue asks for).
#   utils/reliability.sh [SECONDS]        0 skips the fuzzers
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-10}"
bash "$root/utils/setup.sh"
asan="${RIGC_ASAN_BUILD_DIR:-$root/build-asan}"
start=$(date +%s)
cmake -S "$root" -B "$asan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRIGC_SANITIZE=ON \
      -DRIGC_BUILD_BENCH=OFF >/dev/null
ninja -C "$asan"
# halt_on_error: the first finding fails the test that made it; leaks are findings too.
ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest --test-dir "$asan" --output-on-failure -j2
echo "reliability: sanitizer build and tests took $(( $(date +%s) - start )) s"
[ "$seconds" = 0 ] && exit 0
start=$(date +%s)
bash "$root/utils/fuzz.sh" "$seconds"
echo "reliability: fuzzing took $(( $(date +%s) - start )) s"
