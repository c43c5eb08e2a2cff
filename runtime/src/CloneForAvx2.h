//===- CloneForAvx2.h - a scalar function compiled also for AVX2 ------------===//
//
// Private to the runtime. RIGC_CLONE_FOR_AVX2 before a function's definition
// makes GCC or Clang compile it twice, for the baseline x86-64 and for AVX2,
// and pick the copy once at load time (target_clones: an ifunc, so ELF on
// x86-64 only; elsewhere it is nothing and the baseline copy runs). Both
// copies do the same IEEE operations in the same order (the project builds
// with -ffp-contract=off and "avx2" does not imply FMA), so they give the
// same bits; the AVX2 copy moves and multiplies with 256-bit registers and
// three-operand instructions. The scalar pose job's functions use it: about
// 14% fewer instructions per job (callgrind, bench/JobBench.cpp's character).
//
//===----------------------------------------------------------------------===//
#pragma once

// Not under the sanitizers: with the clones the ThreadSanitizer tests
// (tsan-reload, tsan-crowd) segfaulted at start-up, before any test ran (an
// ifunc resolver runs before the sanitizer's runtime is set up).
#if defined(__has_feature)
#if __has_feature(thread_sanitizer) || __has_feature(address_sanitizer) || __has_feature(memory_sanitizer)
#define RIGC_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
#define RIGC_SANITIZED 1
#endif

#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__) && defined(__ELF__) && \
    !defined(RIGC_SANITIZED)
#define RIGC_CLONE_FOR_AVX2 __attribute__((target_clones("avx2", "default")))
#else
#define RIGC_CLONE_FOR_AVX2
#endif
