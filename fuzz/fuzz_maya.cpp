//===- fuzz_maya.cpp - libFuzzer target: Maya ASCII scenes -------------------===//
//
// frontend::readMayaAsciiBuffer (the .ma scanner: createNode / setAttr /
// connectAttr, multi-line strings, unit conversion nodes) on arbitrary bytes,
// then lowering of every expression node found; lowered IR must verify.
//
//===----------------------------------------------------------------------===//
#include "frontend/Frontend.h"
#include "frontend/MayaAscii.h"
#include "fuzz/FuzzSupport.h"
#include "ir/Verifier.h"

using namespace rigc;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  fuzz::FuzzSource src(data, size, "fuzz.ma");
  std::vector<ast::Expression> exprs;
  if (!frontend::readMayaAsciiBuffer(src.fileId, src.sm, src.diag, exprs))
    return 0;
  for (const ast::Expression &e : exprs) {
    ir::Function f;
    if (frontend::lowerToIR(e, src.diag, f)) {
      std::string why;
      FUZZ_CHECK(ir::verify(f, why), "%s", why.c_str());
    }
  }
  return 0;
}
