//===- fuzz_ir.cpp - libFuzzer target: textual IR ----------------------------===//
//
// ir::parseModule on arbitrary bytes; a module that parses is verified, and a
// module that verifies is printed, parsed again and printed again: the
// printer's contract (ir/Printer.h) is that its output parses back to the
// same text, so print(parse(print(m))) == print(m) is checked.
//
//===----------------------------------------------------------------------===//
#include "fuzz/FuzzSupport.h"
#include "ir/Parser.h"
#include "ir/Printer.h"
#include "ir/Verifier.h"

using namespace rigc;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  fuzz::FuzzSource src(data, size, "fuzz.rir");
  ir::Module m;
  if (!ir::parseModule(src.fileId, src.sm, src.diag, m))
    return 0;
  if (!ir::verify(m, src.diag))
    return 0;
  const std::string printed = ir::print(m);
  ir::Module again;
  std::string diagnostics;
  FUZZ_CHECK(ir::parseModuleText(printed, again, diagnostics), "printed IR does not parse:\n%s\n%s",
             printed.c_str(), diagnostics.c_str());
  const std::string reprinted = ir::print(again);
  FUZZ_CHECK(reprinted == printed, "round trip changed the text:\n%s\n--- became ---\n%s",
             printed.c_str(), reprinted.c_str());
  return 0;
}
