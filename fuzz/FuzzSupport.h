//===- FuzzSupport.h - what every libFuzzer target shares --------------------===//
//
// A target gets arbitrary bytes and must never crash, hang, leak or trip a
// sanitizer; rejecting the input with a diagnostic is the normal outcome.
// Diagnostics are rendered into a discarded stream (rendering is part of what
// is fuzzed: carets, line lookup, UTF-8 in source lines). FUZZ_CHECK is for
// properties the code promises beyond "no crash" (a round trip, two VMs
// agreeing): it prints what disagreed and aborts, which libFuzzer records as
// a crash with the input saved.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "support/Diagnostics.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#define FUZZ_CHECK(cond, ...)                                                                    \
  do {                                                                                           \
    if (!(cond)) {                                                                               \
      std::fprintf(stderr, "FUZZ_CHECK failed: %s (%s:%d)\n", #cond, __FILE__, __LINE__);       \
      std::fprintf(stderr, __VA_ARGS__);                                                         \
      std::fprintf(stderr, "\n");                                                                \
      std::abort();                                                                              \
    }                                                                                            \
  } while (0)

namespace rigc::fuzz {

/// The fuzzer's bytes as one source buffer, with a diagnostics sink.
struct FuzzSource {
  SourceManager sm;
  std::ostringstream rendered;
  DiagnosticEngine diag{sm, rendered};
  uint32_t fileId;

  FuzzSource(const uint8_t *data, size_t size, const char *name)
      : fileId(sm.addBuffer(name, std::string(reinterpret_cast<const char *>(data), size))) {}
};

} // namespace rigc::fuzz
