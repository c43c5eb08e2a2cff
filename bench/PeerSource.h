//===- PeerSource.h - rig expressions as infix text for the peer engines ----===//
//
// The peer benchmarks (bench/PeerBench.cpp) time the engines a game programmer
// would embed instead of rigc: muparser, LuaJIT and Lua 5.4. To be a fair
// comparison they must evaluate the expressions as the artist wrote them, not
// rigc's optimized form, so the source they are given is a translation of the
// -O0 lowered IR (the frontend's tree, nothing folded or fused) back into each
// language's infix syntax. Constants are printed in their shortest float32
// spelling, which is the decimal the artist typed ("102.79", not
// "102.790000915527").
//
// Every peer computes in its own arithmetic (double for all three), which is
// within the benchmark's 1e-4 relative tolerance of rigc's float32.
// An operation a peer cannot express throws PeerUnsupported naming it.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "ir/IR.h"

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rigc::bench {

struct PeerUnsupported : std::runtime_error {
  using std::runtime_error::runtime_error;
};

//===--- muparser ---------------------------------------------------------===//

/// One expression for one mu::Parser: f's outputs, comma-separated in
/// declaration order (muparser's multiple-result form; Eval(n) returns them
/// all), input k spelled `inputName(k)`. Every value is expanded as a tree:
/// muparser has no local variables, so a value the IR shares is written out
/// at each use, exactly as an artist without temporaries would.
std::string toMuparser(const ir::Function &f,
                       const std::function<std::string(uint32_t)> &inputName);

/// Functions the muparser text calls that muparser does not define with
/// rigc's meaning (Maya's argument orders, round half away from zero, rigc's
/// min/max/sign); the host defines them all with DefineFun before SetExpr.
struct MuparserHelpers {
  struct Fn1 { const char *name; double (*fn)(double); };
  struct Fn2 { const char *name; double (*fn)(double, double); };
  struct Fn3 { const char *name; double (*fn)(double, double, double); };
  struct Fn5 { const char *name; double (*fn)(double, double, double, double, double); };
  std::vector<Fn1> unary;
  std::vector<Fn2> binary;
  std::vector<Fn3> ternary;
  std::vector<Fn5> quinary;
};
const MuparserHelpers &muparserHelpers();

//===--- Lua --------------------------------------------------------------===//

/// Helper functions and cached `math.*` locals the Lua statements call; put it
/// once at the top of the chunk, before the function the statements go in.
/// Valid Lua 5.1 (LuaJIT) and Lua 5.4. Helpers return floats in Lua 5.4 too
/// (math.floor returns an integer there, and integer arithmetic would wrap).
std::string luaPrelude();

/// A `do ... end` block computing f: its inputs are read once into locals
/// (`local i0 = <inputRef(0)>`), a value used more than once by the IR gets
/// its own local, every other value is inlined as infix text, and each output
/// k is stored with `<outputRef(k)> = <expression>`. Selects use Lua's
/// `(c and a or b)` idiom, which is exact here: `a` is always a number and a
/// number is never false in Lua (0 included); only the condition has to be
/// turned into a boolean (`x ~= 0`) and the comparisons are kept as booleans
/// where a condition uses them.
std::string toLuaBlock(const ir::Function &f,
                       const std::function<std::string(uint32_t)> &inputRef,
                       const std::function<std::string(uint32_t)> &outputRef);

/// The shortest decimal that reads back as `v` in float32, parenthesized when
/// negative (so `a - -3` can never become a Lua comment `a--3`); inf and NaN
/// as expressions both languages accept.
std::string floatLiteral(float v);

} // namespace rigc::bench
