//===- fuzz_expr.cpp - libFuzzer target: expression text ---------------------===//
//
// The bytes are read twice: as internal-form text (frontend::compileInternalText,
// `.I[n]` / `.O[n]`, what the XML's ixp holds) and as Expression Editor text
// with named plugs (frontend::readExprBuffer), each expression then lowered to
// IR and verified. A successful lowering must give IR the verifier accepts:
// the frontend promises that, so a failure is a finding.
//
//===----------------------------------------------------------------------===//
#include "frontend/Frontend.h"
#include "fuzz/FuzzSupport.h"
#include "ir/Verifier.h"

#include <string_view>

using namespace rigc;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  std::string_view text(reinterpret_cast<const char *>(data), size);
  {
    ir::Module m;
    std::string errors;
    if (frontend::compileInternalText(text, m, &errors)) {
      std::string why;
      for (const ir::Function &f : m.functions)
        FUZZ_CHECK(ir::verify(f, why), "%s", why.c_str());
    }
  }
  {
    fuzz::FuzzSource src(data, size, "fuzz.expr");
    std::vector<ast::Expression> exprs;
    if (frontend::readExprBuffer(src.fileId, "fuzz", src.sm, src.diag, exprs)) {
      for (const ast::Expression &e : exprs) {
        ir::Function f;
        if (frontend::lowerToIR(e, src.diag, f)) {
          std::string why;
          FUZZ_CHECK(ir::verify(f, why), "%s", why.c_str());
        }
      }
    }
  }
  return 0;
}
