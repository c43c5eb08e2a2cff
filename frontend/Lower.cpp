//===- Lower.cpp - from the AST to SSA-like IR ------------------------------===//
//
// Lowering walks the statements once, keeping an environment that maps every
// output and every visible local to the ValueId it currently holds; there are
// no mutable variables in the IR. An output starts as its init value (a
// `const`, emitted only where it is needed). An `if` lowers its condition,
// then each branch on its own copy of the environment, and merges every
// variable whose two values differ with `select cond, then, else`, so an
// output assigned on one path keeps its init value on the other. Branches
// and blocks are scopes: locals declared there vanish at their end.
//
// MEL typing is tracked per value: a literal without '.' or exponent is int;
// int op int stays int (`1/2` is `idiv`, 0; `7 % 3` is `rem`, 1); comparisons
// and logic are int 1/0; plugs, inputs and anything mixed with a float are
// float; an int local converts its value with `trunc`; abs of an int is int;
// every other built-in returns float.
//
// Nothing is folded or simplified here (each literal becomes one `const`,
// each `.I[n]` read one `input`): -O0 shows the program as written.
//
//===----------------------------------------------------------------------===//
#include "frontend/Frontend.h"
#include "frontend/Parser.h"

#include <cmath>
#include <sstream>

namespace rigc::frontend {

using ast::BinaryOp;
using ast::Expr;
using ast::Stmt;
using ast::UnaryOp;
using ir::Op;
using ir::ValueId;

namespace {

struct Typed {
  ValueId id = ir::kNoValue;
  bool isInt = false;
};

struct LocalVar {
  std::string name;
  ast::LocalType type;
  ValueId value;
  SourceLoc declLoc;
};

struct Env {
  std::vector<ValueId> outputs; ///< kNoValue: still the init value
  std::vector<std::vector<LocalVar>> scopes;
};

/// An int literal, possibly negated: `3`, `-3`, `- -3`.
bool intLiteral(const Expr &e, double &value) {
  if (e.kind == Expr::Kind::Number && e.isInt)
    return value = e.number, true;
  if (e.kind == Expr::Kind::Unary && e.unaryOp != UnaryOp::Not && intLiteral(*e.operands[0], value)) {
    if (e.unaryOp == UnaryOp::Neg)
      value = -value;
    return true;
  }
  return false;
}

/// A literal zero, possibly signed: `0`, `0.0`, `-0`.
bool literalZero(const Expr &e) {
  if (e.kind == Expr::Kind::Number)
    return e.number == 0;
  return e.kind == Expr::Kind::Unary && e.unaryOp != UnaryOp::Not && literalZero(*e.operands[0]);
}

std::string formatInt(double v) {
  std::ostringstream os;
  os << static_cast<long long>(v);
  return os.str();
}

class Lowerer {
public:
  Lowerer(const ast::Expression &e, DiagnosticEngine &diag, ir::Function &f)
      : expr_(e), diag_(diag), f_(f), b_(f) {}

  bool run() {
    f_ = ir::Function();
    f_.name = expr_.name;
    f_.loc = expr_.loc;
    f_.source = expr_.text;
    unsigned numInputs = static_cast<unsigned>(expr_.inputs.size());
    unsigned numOutputs = static_cast<unsigned>(expr_.outputs.size());
    for (const ast::StmtPtr &s : expr_.body)
      measure(*s, numInputs, numOutputs);
    f_.inputs.resize(numInputs);
    for (size_t i = 0; i < expr_.inputs.size(); ++i)
      f_.inputs[i].plug = expr_.inputs[i];
    f_.outputs.resize(numOutputs);
    for (size_t i = 0; i < numOutputs; ++i) {
      if (i < expr_.outputs.size())
        f_.outputs[i].plug = expr_.outputs[i];
      f_.outputs[i].init = i < expr_.init.size() ? static_cast<float>(expr_.init[i]) : 0.0f;
    }
    env_.outputs.assign(numOutputs, ir::kNoValue);
    env_.scopes.emplace_back();
    for (const ast::StmtPtr &s : expr_.body)
      lowerStmt(*s);
    for (size_t i = 0; i < numOutputs; ++i)
      f_.outputs[i].value = materialize(env_.outputs[i], i);
    return ok_;
  }

private:
  const ast::Expression &expr_;
  DiagnosticEngine &diag_;
  ir::Function &f_;
  ir::FunctionBuilder b_;
  Env env_;
  bool ok_ = true;
  /// Locals that went out of scope, for a note when they are used later.
  std::vector<LocalVar> expired_;

  void error(SourceLoc loc, const std::string &message, unsigned length = 1) {
    ok_ = false;
    diag_.error(loc, message, length);
  }

  /// Table sizes must cover every index the text uses.
  void measure(const Stmt &s, unsigned &numInputs, unsigned &numOutputs) {
    if (s.kind == Stmt::Kind::Assign && s.target == Stmt::Target::Output)
      numOutputs = std::max(numOutputs, s.outputIndex + 1);
    for (const Expr *e : {s.value.get(), s.cond.get()})
      if (e)
        measure(*e, numInputs);
    for (const Stmt *child : {s.then.get(), s.otherwise.get()})
      if (child)
        measure(*child, numInputs, numOutputs);
    for (const ast::StmtPtr &child : s.body)
      measure(*child, numInputs, numOutputs);
  }
  void measure(const Expr &e, unsigned &numInputs) {
    if (e.kind == Expr::Kind::Input)
      numInputs = std::max(numInputs, e.index + 1);
    for (const ast::ExprPtr &operand : e.operands)
      measure(*operand, numInputs);
  }

  ValueId materialize(ValueId v, size_t output) {
    if (v != ir::kNoValue)
      return v;
    return b_.constant(f_.outputs[output].init, expr_.loc);
  }

  LocalVar *findLocal(const std::string &name) {
    for (auto scope = env_.scopes.rbegin(); scope != env_.scopes.rend(); ++scope)
      for (LocalVar &var : *scope)
        if (var.name == name)
          return &var;
    return nullptr;
  }

  void popScope() {
    for (LocalVar &var : env_.scopes.back())
      expired_.push_back(var);
    env_.scopes.pop_back();
  }

  /// A value converted to the type of the variable it is stored in.
  ValueId convert(Typed v, ast::LocalType type, SourceLoc loc) {
    if (type == ast::LocalType::Int && !v.isInt)
      return b_.op(Op::Trunc, {v.id}, loc);
    return v.id;
  }

  void declare(const std::string &name, ast::LocalType type, ValueId value, SourceLoc loc) {
    env_.scopes.back().push_back(LocalVar{name, type, value, loc});
  }

  void lowerStmt(const Stmt &s) {
    switch (s.kind) {
    case Stmt::Kind::Empty:
      return;
    case Stmt::Kind::Block:
      env_.scopes.emplace_back();
      for (const ast::StmtPtr &child : s.body)
        lowerStmt(*child);
      popScope();
      return;
    case Stmt::Kind::Decl:
      lowerDecl(s);
      return;
    case Stmt::Kind::Assign:
      lowerAssign(s);
      return;
    case Stmt::Kind::If:
      lowerIf(s);
      return;
    }
  }

  void lowerDecl(const Stmt &s) {
    // The initialiser is evaluated before the name exists: `float $x = $x;`
    // reads an undeclared $x, as in MEL.
    Typed init;
    if (s.value) {
      init = lowerExpr(*s.value);
    } else {
      init.id = b_.constant(0.0f, s.targetLoc); // MEL: a declared local starts at 0
      init.isInt = s.declType == ast::LocalType::Int;
    }
    ValueId value = convert(init, s.declType, s.loc);
    for (LocalVar &var : env_.scopes.back()) {
      if (var.name != s.targetName)
        continue;
      if (var.type != s.declType) {
        error(s.targetLoc, "'" + s.targetName + "' is redeclared with a different type",
              s.targetLength);
        diag_.note(var.declLoc, "previous declaration is here");
      } else {
        diag_.warning(Warning::Redeclaration, s.targetLoc, "redeclaration of '" + s.targetName + "'; this is an "
                                   "assignment to the existing variable", s.targetLength);
      }
      var.value = value;
      return;
    }
    declare(s.targetName, s.declType, value, s.targetLoc);
  }

  void lowerAssign(const Stmt &s) {
    Typed v = lowerExpr(*s.value);
    switch (s.target) {
    case Stmt::Target::Output:
      env_.outputs[s.outputIndex] = v.id;
      return;
    case Stmt::Target::Plug:
      error(s.targetLoc, "plug '" + s.targetName + "' was not resolved to an output",
            s.targetLength);
      return;
    case Stmt::Target::Local:
      if (LocalVar *var = findLocal(s.targetName)) {
        var->value = convert(v, var->type, s.loc);
        return;
      }
      // MEL declares a variable on its first assignment, with the type of
      // the value assigned.
      declare(s.targetName, v.isInt ? ast::LocalType::Int : ast::LocalType::Float, v.id,
              s.targetLoc);
      return;
    }
  }

  void lowerIf(const Stmt &s) {
    Typed cond = lowerExpr(*s.cond);
    Env before = env_;
    env_.scopes.emplace_back();
    lowerStmt(*s.then);
    popScope();
    Env thenEnv = std::move(env_);
    env_ = std::move(before);
    if (s.otherwise) {
      env_.scopes.emplace_back();
      lowerStmt(*s.otherwise);
      popScope();
    }
    for (size_t i = 0; i < env_.outputs.size(); ++i) {
      if (thenEnv.outputs[i] == env_.outputs[i])
        continue;
      ValueId a = materialize(thenEnv.outputs[i], i);
      ValueId b = materialize(env_.outputs[i], i);
      env_.outputs[i] = b_.op(Op::Select, {cond.id, a, b}, s.loc);
    }
    for (size_t scope = 0; scope < env_.scopes.size(); ++scope) {
      for (size_t i = 0; i < env_.scopes[scope].size(); ++i) {
        ValueId a = thenEnv.scopes[scope][i].value;
        ValueId &b = env_.scopes[scope][i].value;
        if (a != b)
          b = b_.op(Op::Select, {cond.id, a, b}, s.loc);
      }
    }
  }

  Typed makeConst(float v, bool isInt, SourceLoc loc) { return Typed{b_.constant(v, loc), isInt}; }

  Typed lowerExpr(const Expr &e) {
    switch (e.kind) {
    case Expr::Kind::Number:
      return makeConst(static_cast<float>(e.number), e.isInt, e.loc);
    case Expr::Kind::Input:
      return Typed{b_.input(e.index, e.loc), false};
    case Expr::Kind::Output:
      if (!e.name.empty())
        error(e.loc, "'" + e.name + "' is assigned by this expression and cannot also be read: "
                     "outputs are write-only (use a local variable to reuse the value)", e.length);
      else
        error(e.loc, "cannot read output '.O[" + std::to_string(e.index) + "]': outputs are "
                     "write-only (use a local variable to reuse the value)", e.length);
      return makeConst(0, false, e.loc);
    case Expr::Kind::Plug:
      error(e.loc, "plug '" + e.name + "' was not resolved to an input", e.length);
      return makeConst(0, false, e.loc);
    case Expr::Kind::Local:
      return lowerLocal(e);
    case Expr::Kind::Unary:
      return lowerUnary(e);
    case Expr::Kind::Binary:
      return lowerBinary(e);
    case Expr::Kind::Ternary: {
      Typed c = lowerExpr(*e.operands[0]);
      Typed a = lowerExpr(*e.operands[1]);
      Typed b = lowerExpr(*e.operands[2]);
      return Typed{b_.op(Op::Select, {c.id, a.id, b.id}, e.opLoc), a.isInt && b.isInt};
    }
    case Expr::Kind::Call:
      return lowerCall(e);
    }
    return makeConst(0, false, e.loc);
  }

  Typed lowerLocal(const Expr &e) {
    if (LocalVar *var = findLocal(e.name))
      return Typed{var->value, var->type == ast::LocalType::Int};
    error(e.loc, "use of undeclared local '" + e.name + "'", e.length);
    for (auto it = expired_.rbegin(); it != expired_.rend(); ++it) {
      if (it->name == e.name) {
        diag_.note(it->declLoc, "'" + e.name + "' was declared in an inner block here and is "
                                "not visible after it");
        break;
      }
    }
    return makeConst(0, false, e.loc);
  }

  Typed lowerUnary(const Expr &e) {
    Typed v = lowerExpr(*e.operands[0]);
    switch (e.unaryOp) {
    case UnaryOp::Plus:
      return v;
    case UnaryOp::Neg:
      return Typed{b_.op(Op::Neg, {v.id}, e.opLoc), v.isInt};
    case UnaryOp::Not:
      return Typed{b_.op(Op::Not, {v.id}, e.opLoc), true};
    }
    return v;
  }

  Typed lowerBinary(const Expr &e) {
    const Expr &lhsExpr = *e.operands[0];
    const Expr &rhsExpr = *e.operands[1];
    if ((e.binaryOp == BinaryOp::Div || e.binaryOp == BinaryOp::Rem) && literalZero(rhsExpr)) {
      error(rhsExpr.loc, e.binaryOp == BinaryOp::Div ? "division by zero"
                                                     : "remainder ('%') by zero");
    }
    double a, b;
    if (e.binaryOp == BinaryOp::Div && intLiteral(lhsExpr, a) && intLiteral(rhsExpr, b) &&
        b != 0 && std::fmod(a, b) != 0) {
      diag_.warning(Warning::IntegerDivision, e.opLoc, "integer division " + formatInt(a) + "/" + formatInt(b) + " is " +
                                 formatInt(std::trunc(a / b)) + " in MEL; write " +
                                 formatInt(a) + ".0/" + formatInt(b) + " for a fraction");
    }
    Typed l = lowerExpr(lhsExpr);
    Typed r = lowerExpr(rhsExpr);
    bool bothInt = l.isInt && r.isInt;
    Op op = Op::Add;
    bool resultInt = bothInt;
    switch (e.binaryOp) {
    case BinaryOp::Add: op = Op::Add; break;
    case BinaryOp::Sub: op = Op::Sub; break;
    case BinaryOp::Mul: op = Op::Mul; break;
    case BinaryOp::Div: op = bothInt ? Op::IDiv : Op::Div; break;
    case BinaryOp::Rem: op = Op::Rem; break;
    case BinaryOp::Lt: op = Op::CmpLt; resultInt = true; break;
    case BinaryOp::Le: op = Op::CmpLe; resultInt = true; break;
    case BinaryOp::Gt: op = Op::CmpGt; resultInt = true; break;
    case BinaryOp::Ge: op = Op::CmpGe; resultInt = true; break;
    case BinaryOp::Eq: op = Op::CmpEq; resultInt = true; break;
    case BinaryOp::Ne: op = Op::CmpNe; resultInt = true; break;
    case BinaryOp::And: op = Op::And; resultInt = true; break;
    case BinaryOp::Or: op = Op::Or; resultInt = true; break;
    }
    return Typed{b_.op(op, {l.id, r.id}, e.opLoc), resultInt};
  }

  Typed lowerCall(const Expr &e) {
    Op op;
    if (!ir::lookupBuiltin(e.name, op) || ir::arity(op) != e.operands.size()) {
      error(e.loc, "call to '" + e.name + "' was not checked by the parser", e.length);
      return makeConst(0, false, e.loc);
    }
    std::vector<ValueId> args;
    bool allInt = true;
    for (const ast::ExprPtr &arg : e.operands) {
      Typed v = lowerExpr(*arg);
      args.push_back(v.id);
      allInt = allInt && v.isInt;
    }
    return Typed{b_.op(op, std::move(args), e.loc), op == Op::Abs && allInt};
  }
};

} // namespace

bool lowerToIR(const ast::Expression &e, DiagnosticEngine &diag, ir::Function &out) {
  unsigned errorsBefore = diag.errorCount();
  bool ok = Lowerer(e, diag, out).run();
  return ok && diag.errorCount() == errorsBefore;
}

bool compileInternalText(std::string_view text, ir::Module &out, std::string *errors,
                         const std::string &name) {
  SourceManager sm;
  std::ostringstream messages;
  DiagnosticEngine diag(sm, messages);
  uint32_t fileId = sm.addBuffer("<" + name + ">", std::string(text));
  ast::Expression e;
  bool ok = parseInternal(fileId, sm, diag, e);
  e.name = name;
  ir::Function f;
  ok = ok && lowerToIR(e, diag, f);
  if (errors)
    *errors = messages.str();
  if (!ok)
    return false;
  out.functions.push_back(std::move(f));
  return true;
}

} // namespace rigc::frontend
