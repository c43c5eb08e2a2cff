//===- fuzz_xml.cpp - libFuzzer target: the XML <expression> export ----------===//
//
// frontend::readXmlBuffer (tinyxml2, the raw walk and attribute decoding with
// entity-aware locations, the ixp parser) on arbitrary bytes, then lowering of
// every expression read. The walk must agree with tinyxml2 on every document
// (no "internal error"), and a lowered function must pass the IR verifier.
//
//===----------------------------------------------------------------------===//
#include "frontend/Frontend.h"
#include "fuzz/FuzzSupport.h"
#include "ir/Verifier.h"

using namespace rigc;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  fuzz::FuzzSource src(data, size, "fuzz.xml");
  std::vector<ast::Expression> exprs;
  const bool read = frontend::readXmlBuffer(src.fileId, src.sm, src.diag, exprs);
  FUZZ_CHECK(src.rendered.str().find("internal error") == std::string::npos, "%s",
             src.rendered.str().c_str());
  if (!read)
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
