//===- Parser.cpp - Pratt parser for Maya expression statements -------------===//
//
// Statements are parsed by recursive descent, expressions by precedence
// climbing (Pratt) over the single binding-power table below, which follows
// Maya's operator precedence (MAYA-LANGUAGE.md A1). Every error inside a
// statement abandons that statement: the routine returns null and the
// statement loop skips to its end, so one mistake yields one message.
//
//===----------------------------------------------------------------------===//
#include "frontend/Parser.h"

#include "frontend/VectorBuiltins.h"
#include "ir/IR.h"
#include "rigc/PlugName.h"

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cmath>
#include <optional>
#include <utility>

namespace rigc::frontend {

using ast::BinaryOp;
using ast::Expr;
using ast::ExprPtr;
using ast::Stmt;
using ast::StmtPtr;
using ast::UnaryOp;

namespace {

//===----------------------------------------------------------------------===//
// Binding powers, highest first (MAYA-LANGUAGE.md A1). An infix operator with
// left power L continues an expression whose minimum power is <= L. A left-
// associative operator parses its right operand with power L + 1 (so the next
// operator of the same row ends it: a-b-c == (a-b)-c); a right-associative
// one with power L (so it nests to the right: a?b:c?d:e == a?b:(c?d:e)).
// Unary operators are prefix and right-associative (`- -x`, `!-x`); their
// operand is parsed at kUnaryPower, above every binary row, so -a*b == (-a)*b.
// Assignment is a statement, not an operator, and has no row.
//===----------------------------------------------------------------------===//
constexpr unsigned kUnaryPower = 70;

struct InfixRow {
  TokenKind token;
  unsigned power;
  bool rightAssoc;
  bool ternary;    ///< '?' ... ':'
  BinaryOp op;
};

const InfixRow kInfixTable[] = {
    {TokenKind::Star, 60, false, false, BinaryOp::Mul},
    {TokenKind::Slash, 60, false, false, BinaryOp::Div},
    {TokenKind::Percent, 60, false, false, BinaryOp::Rem},
    {TokenKind::Caret, 60, false, false, BinaryOp::Cross}, // MEL: the vector cross product
    {TokenKind::Plus, 50, false, false, BinaryOp::Add},
    {TokenKind::Minus, 50, false, false, BinaryOp::Sub},
    {TokenKind::Less, 40, false, false, BinaryOp::Lt},
    {TokenKind::LessEqual, 40, false, false, BinaryOp::Le},
    {TokenKind::Greater, 40, false, false, BinaryOp::Gt},
    {TokenKind::GreaterEqual, 40, false, false, BinaryOp::Ge},
    {TokenKind::EqualEqual, 30, false, false, BinaryOp::Eq},
    {TokenKind::NotEqual, 30, false, false, BinaryOp::Ne},
    {TokenKind::AndAnd, 20, false, false, BinaryOp::And},
    {TokenKind::OrOr, 10, false, false, BinaryOp::Or},
    {TokenKind::Question, 5, true, true, BinaryOp::Add /* not used: builds a Ternary */},
};

const InfixRow *infixRow(TokenKind kind) {
  for (const InfixRow &row : kInfixTable)
    if (row.token == kind)
      return &row;
  return nullptr;
}

/// MEL functions that exist but that a stateless, deterministic VM cannot run.
struct Unsupported {
  const char *name;
  const char *why;
};
const Unsupported kUnsupportedFunctions[] = {
    {"rand", "returns a new random number on every evaluation"},
    {"gauss", "returns a new random number on every evaluation"},
    {"sphrand", "returns a new random vector on every evaluation"},
    {"noise", "is deterministic in Maya, but Autodesk does not publish the noise function it "
              "computes, so rigc cannot reproduce its values"},
    {"dnoise", "is deterministic in Maya, but Autodesk does not publish the noise function it "
               "computes, so rigc cannot reproduce its values"},
    {"seed", "sets the random generator's state, which persists between evaluations"},
};

/// MEL commands, whether called `getAttr("a.b")` or in command syntax
/// `setAttr "a.b" 1;`, with what to write instead.
const Unsupported kMelCommands[] = {
    {"getAttr", "read the plug directly (Node.attr)"},
    {"setAttr", "assign the plug directly (Node.attr = value)"},
    {"eval", "it runs MEL code at evaluation time"},
    {"evalDeferred", "it runs MEL code at evaluation time"},
    {"print", "it has side effects"},
    {"python", "it runs Python code at evaluation time"},
    // MEL scripts and functions on vectors that are not expression built-ins.
    {"crossProduct", "it is a MEL script on float arrays; write cross(vector1, vector2)"},
    {"dotProduct", "it is a MEL script on float arrays; write dot(vector1, vector2)"},
    {"hsv_to_rgb", "rigc has no colour conversions"},
    {"rgb_to_hsv", "rigc has no colour conversions"},
};

const Unsupported *melCommand(std::string_view name) {
  for (const Unsupported &c : kMelCommands)
    if (name == c.name)
      return &c;
  return nullptr;
}

/// "MEL command 'setAttr' is not supported: assign the plug directly ...".
std::string melCommandMessage(std::string_view name) {
  std::string message = "MEL command '" + std::string(name) + "' is not supported";
  if (const Unsupported *c = melCommand(name))
    return message + ": " + c->why;
  return message + ": the runtime only evaluates assignments to plugs and locals";
}

const Unsupported *unsupportedFunction(std::string_view name) {
  for (const Unsupported &u : kUnsupportedFunctions)
    if (name == u.name)
      return &u;
  return nullptr;
}

/// Other MEL commands seen in command syntax at the start of a statement.
bool isMelCommand(std::string_view name) {
  static const char *const kCommands[] = {"connectAttr", "select", "currentTime", "refresh",
                                          "xform", "move", "rotate", "scale", "warning",
                                          "error"};
  if (melCommand(name))
    return true;
  for (const char *c : kCommands)
    if (name == c)
      return true;
  return false;
}

bool isBooleanLiteral(std::string_view name, bool &value) {
  if (name == "true" || name == "on" || name == "yes")
    return value = true, true;
  if (name == "false" || name == "off" || name == "no")
    return value = false, true;
  return false;
}

class Parser {
public:
  Parser(const TextSource &src, const SourceManager &sm, DiagnosticEngine &diag)
      : lexer_(src, sm, diag), diag_(diag) {}

  /// program ::= statement* EOF
  void parseProgram(std::vector<StmtPtr> &out) {
    while (!fatal_ && !diag_.stopped() && !at(TokenKind::EndOfFile)) {
      if (at(TokenKind::RBrace)) {
        error(tok(), "unmatched '}'");
        advance();
        continue;
      }
      size_t before = consumed_;
      if (!parseStatement(out))
        skipStatement();
      if (consumed_ == before) // never loop without progress
        advance();
    }
  }

  /// Reads the rest of the text, so that its lexical errors are reported
  /// even when parsing stopped early (at the nesting limit). Past the node
  /// limit the file is refused for its size: the rest is not read, so that
  /// a 60 MB file is refused in the time its first 4 MB take.
  void drainLexer() {
    if (nodes_ > kMaxFileNodes)
      return;
    while (!at(TokenKind::EndOfFile))
      advance();
  }

  bool failed() const { return failed_; }

private:
  // Tokens come from the lexer on demand and are dropped once passed: the
  // parser holds the current one and one of lookahead, never the file's.
  // A token needed after the parser moves on is kept as a copy.
  Lexer lexer_;
  /// The current token, then lookahead: a ring of kWindow tokens from
  /// windowStart_, windowSize_ of them read (tok(2) is the farthest look).
  static constexpr size_t kWindow = 4;
  Token window_[kWindow];
  size_t windowStart_ = 0;
  size_t windowSize_ = 0;
  DiagnosticEngine &diag_;
  size_t consumed_ = 0;      ///< tokens advanced past (for progress checks)
  unsigned depth_ = 0;
  size_t nodes_ = 0;    ///< AST nodes made so far (bounded by kMaxFileNodes)
  bool fatal_ = false;  ///< nesting or size limit hit: stop parsing altogether
  bool limitReported_ = false; ///< that error is out: no more parse errors
  bool failed_ = false;
  unsigned switchDepth_ = 0; ///< switch bodies being parsed
  unsigned loopDepth_ = 0;   ///< loop bodies being parsed
  unsigned hiddenNames_ = 0; ///< hidden locals made (compound plugs, switch values)
  unsigned vectorDepth_ = 0; ///< vector literals being parsed (where '>>' ends a component)

  /// Every AST node is made here, so that one expression's tree, and the
  /// memory it takes, stays under kMaxFileNodes. Past the limit the parse
  /// stops (the node is still made, so the caller need not check).
  /// The error points at the node that goes past the limit.
  template <class Node, class... Args> std::unique_ptr<Node> make(Args &&...args) {
    auto node = std::make_unique<Node>(std::forward<Args>(args)...);
    if (++nodes_ > kMaxFileNodes && !fatal_) {
      fatal_ = true;
      failed_ = true;
      if (!limitReported_)
        diag_.error(node->loc, tooManyNodesMessage());
      limitReported_ = true;
    }
    return node;
  }

  /// The token `ahead` places on (EndOfFile at and past the end).
  const Token &tok(size_t ahead = 0) {
    assert(ahead < kWindow);
    while (windowSize_ <= ahead) {
      if (windowSize_ > 0 && windowAt(windowSize_ - 1).kind == TokenKind::EndOfFile)
        return windowAt(windowSize_ - 1);
      window_[(windowStart_ + windowSize_) % kWindow] = lexer_.next();
      ++windowSize_;
    }
    return windowAt(ahead);
  }
  const Token &windowAt(size_t i) const { return window_[(windowStart_ + i) % kWindow]; }
  bool at(TokenKind k) { return tok().kind == k; }
  /// Moves past the current token and returns it (EndOfFile stays current).
  Token advance() {
    Token t = tok();
    if (t.kind != TokenKind::EndOfFile) {
      windowStart_ = (windowStart_ + 1) % kWindow;
      --windowSize_;
      ++consumed_;
    }
    return t;
  }
  bool accept(TokenKind k) {
    if (!at(k))
      return false;
    advance();
    return true;
  }

  void error(const Token &t, const std::string &message) {
    failed_ = true;
    // After a limit stopped the parse, what follows is only its fallout.
    if (limitReported_)
      return;
    diag_.error(t.loc, message, t.length);
    limitReported_ = fatal_;
  }
  bool expect(TokenKind k, const std::string &context) {
    if (accept(k))
      return true;
    error(tok(), "expected " + describe(k) + " " + context + ", found " + found(tok()));
    return false;
  }
  static std::string found(const Token &t) {
    if (t.kind == TokenKind::EndOfFile)
      return "end of input";
    return "'" + std::string(t.text) + "'";
  }

  /// Guards recursion; false (after one diagnostic) past kMaxNestingDepth.
  struct DepthGuard {
    Parser &p;
    bool ok;
    explicit DepthGuard(Parser &parser) : p(parser), ok(++p.depth_ <= kMaxNestingDepth) {
      if (!ok && !p.fatal_) {
        p.fatal_ = true;
        p.error(p.tok(), "expression nests too deeply (more than " +
                             std::to_string(kMaxNestingDepth) + " levels)");
      }
    }
    ~DepthGuard() { --p.depth_; }
  };

  /// Skips the rest of a statement the parser gave up on, or a whole rejected
  /// construct: up to and including a `;` outside brackets, or a `{...}`
  /// group that closes at the starting level (plus any `else` / `while (..);`
  /// tail), stopping before an unmatched `}`.
  void skipStatement() {
    int depth = 0;
    bool doLoop = at(TokenKind::KwDo);
    while (!at(TokenKind::EndOfFile)) {
      TokenKind k = tok().kind;
      if (k == TokenKind::LParen || k == TokenKind::LBracket || k == TokenKind::LBrace) {
        ++depth;
      } else if (k == TokenKind::RParen || k == TokenKind::RBracket) {
        depth = std::max(0, depth - 1);
      } else if (k == TokenKind::RBrace) {
        if (depth == 0)
          return;
        if (--depth == 0) {
          advance();
          if (at(TokenKind::KwElse) || (doLoop && at(TokenKind::KwWhile))) {
            doLoop = false;
            advance();
            continue;
          }
          return;
        }
      } else if (k == TokenKind::Semicolon && depth == 0) {
        advance();
        return;
      }
      advance();
    }
  }


  /// The end of a statement: ';', or nothing before the end of input (Maya
  /// accepts a last statement without one).
  bool expectSemicolon(const char *after) {
    if (accept(TokenKind::Semicolon) || at(TokenKind::EndOfFile))
      return true;
    if (fatal_)
      return false;
    error(tok(), std::string("expected ';' after ") + after + ", found " + found(tok()));
    return false;
  }

  /// statement ::= block | ifstmt | switchstmt | forstmt | whilestmt | dostmt | decl
  ///             | assignment | ';'
  /// Appends zero or more statements (a decl list gives one per variable).
  /// Returns false after a diagnosed error; the caller then skips ahead.
  bool parseStatement(std::vector<StmtPtr> &out) {
    DepthGuard guard(*this);
    if (!guard.ok)
      return false;
    const Token t = tok();
    switch (t.kind) {
    case TokenKind::Semicolon:
      advance();
      out.push_back(make<Stmt>(Stmt::Kind::Empty, t.loc));
      return true;
    case TokenKind::LBrace:
      return parseBlock(out);
    case TokenKind::KwIf:
      return parseIf(out);
    case TokenKind::KwElse:
      error(t, "'else' without a matching 'if'");
      return false;
    case TokenKind::KwFloat:
    case TokenKind::KwInt:
    case TokenKind::KwVector:
      return parseDecl(out);
    case TokenKind::KwSwitch:
      return parseSwitch(out);
    case TokenKind::KwFor:
      return parseFor(out);
    case TokenKind::KwWhile:
      return parseWhile(out);
    case TokenKind::KwDo:
      return parseDo(out);
    case TokenKind::OutputRef:
    case TokenKind::Plug:
    case TokenKind::Local:
      return parseAssignment(out);
    case TokenKind::PlusPlus:
    case TokenKind::MinusMinus:
      error(t, "prefix '" + std::string(t.text) + "' is not supported; write '$x = $x " +
                   (t.kind == TokenKind::PlusPlus ? "+" : "-") + " 1;'");
      return false;
    case TokenKind::InputRef:
      error(t, "cannot assign to input '" + std::string(t.text) + "': inputs are read-only");
      return false;
    case TokenKind::Identifier:
      return rejectCommandStatement();
    default:
      if (rejectUnsupportedStatement())
        return false;
      error(t, "expected a statement (an assignment to .O[n], Node.attr or $local, a "
               "declaration, 'if' or a block), found " + found(t));
      return false;
    }
  }

  /// Diagnoses the MEL statements the runtime cannot run, by name.
  bool rejectUnsupportedStatement() {
    const Token t = tok();
    std::string message;
    switch (t.kind) {
    case TokenKind::KwCase:
    case TokenKind::KwDefault:
      message = "'" + std::string(t.text) + "' outside a switch";
      break;
    case TokenKind::KwProc:
      message = "procedures ('proc') are not supported: an expression is a list of statements";
      break;
    case TokenKind::KwGlobal:
      message = "'global' is not supported: expressions must be stateless (global variables "
                "and procedures persist between evaluations)";
      break;
    case TokenKind::KwString:
      message = "string variables are not supported: the runtime computes numbers only";
      break;
    case TokenKind::KwMatrix:
      message = std::string(t.text) + " variables are not supported: the runtime computes scalars and vectors "
                         "only";
      break;
    case TokenKind::KwReturn:
      message = "'" + std::string(t.text) + "' is not supported in an expression";
      break;
    case TokenKind::KwBreak:
      message = loopDepth_ > 0
                    ? "'break' is not supported in a loop: rigc unrolls loops whose trip count "
                      "it can prove, so a loop must run until its condition is false"
                : switchDepth_ > 0
                    ? "'break' must end a switch clause: rigc lowers a switch to an if/else "
                      "chain, so a 'break' inside a nested statement cannot be followed"
                    : "'break' outside a switch or loop";
      break;
    case TokenKind::KwContinue:
      message = loopDepth_ > 0 ? "'continue' is not supported in a loop: rigc unrolls loops, "
                                 "write the rest of the body under an 'if'"
                               : "'continue' outside a loop";
      break;
    case TokenKind::KwTime:
    case TokenKind::KwFrame:
      message = "cannot assign to '" + std::string(t.text) + "': the scene time is an input";
      break;
    case TokenKind::String:
    case TokenKind::Backtick:
    case TokenKind::VectorOpen:
      parsePrimary(); // diagnoses it
      return true;
    default:
      return false;
    }
    error(t, message);
    return true;
  }

  /// An identifier starting a statement: a MEL command or an unused call.
  bool rejectCommandStatement() {
    const Token t = tok();
    if (tok(1).kind == TokenKind::LParen && !isMelCommand(t.text)) {
      ir::Op op;
      if (ir::lookupBuiltin(t.text, op) || findVectorBuiltin(t.text))
        error(t, "the result of '" + std::string(t.text) + "(...)' is not used; assign it to an output or a "
                 "local");
      else
        parsePrimary(); // unknown function: the call diagnostic explains it
      return false;
    }
    if (tok(1).kind == TokenKind::Assign)
      error(t, "'" + std::string(t.text) + "' has no node: write plugs as Node." + std::string(t.text) + " (the "
               "expression's default object is not known here)");
    else
      error(t, melCommandMessage(t.text));
    return false;
  }

  /// block ::= '{' statement* '}'
  bool parseBlock(std::vector<StmtPtr> &out) {
    const Token open = advance();
    auto block = make<Stmt>(Stmt::Kind::Block, open.loc);
    while (!fatal_ && !at(TokenKind::RBrace) && !at(TokenKind::EndOfFile)) {
      size_t before = consumed_;
      if (!parseStatement(block->body))
        skipStatement();
      if (consumed_ == before)
        advance();
    }
    if (fatal_)
      return false;
    if (!at(TokenKind::RBrace)) {
      diag_.error(tok().loc, "expected '}' before end of input");
      diag_.note(open.loc, "to match this '{'");
      failed_ = true;
      return false;
    }
    advance();
    out.push_back(std::move(block));
    return true;
  }

  /// One statement as a branch: a declaration list becomes a block.
  StmtPtr parseBranch() {
    std::vector<StmtPtr> parts;
    SourceLoc loc = tok().loc;
    if (!parseStatement(parts))
      return nullptr;
    if (parts.size() == 1)
      return std::move(parts.front());
    auto block = make<Stmt>(Stmt::Kind::Block, loc);
    block->body = std::move(parts);
    return block;
  }

  /// ifstmt ::= 'if' '(' expr ')' statement ('else' statement)?
  /// (`else if` is an else branch holding an ifstmt.)
  bool parseIf(std::vector<StmtPtr> &out) {
    const Token ifTok = advance();
    auto stmt = make<Stmt>(Stmt::Kind::If, ifTok.loc);
    if (!expect(TokenKind::LParen, "after 'if'"))
      return false;
    stmt->cond = parseExpression();
    if (!stmt->cond || !expect(TokenKind::RParen, "to close the 'if' condition"))
      return false;
    stmt->then = parseBranch();
    if (!stmt->then)
      return false;
    if (accept(TokenKind::KwElse)) {
      stmt->otherwise = parseBranch();
      if (!stmt->otherwise)
        return false;
    }
    out.push_back(std::move(stmt));
    return true;
  }

  /// decl ::= ('float' | 'int' | 'vector') declarator (',' declarator)* ';'
  /// declarator ::= local ('=' expr)?
  bool parseDecl(std::vector<StmtPtr> &out) {
    const Token typeTok = advance();
    ast::LocalType type = typeTok.kind == TokenKind::KwInt      ? ast::LocalType::Int
                          : typeTok.kind == TokenKind::KwVector ? ast::LocalType::Vector
                                                                : ast::LocalType::Float;
    do {
      if (!at(TokenKind::Local) || tok().text.find('.') != std::string::npos) {
        error(tok(), "expected a variable name ($name) after '" + std::string(typeTok.text) + "', found " +
                         found(tok()));
        return false;
      }
      const Token name = advance();
      if (at(TokenKind::LBracket)) {
        error(tok(), "array variables are not supported: the runtime computes scalars and "
                     "vectors only");
        return false;
      }
      auto decl = make<Stmt>(Stmt::Kind::Decl, typeTok.loc);
      decl->declType = type;
      decl->targetName = name.text;
      decl->targetLoc = name.loc;
      decl->targetLength = name.length;
      if (accept(TokenKind::Assign)) {
        decl->value = parseExpression();
        if (!decl->value)
          return false;
      }
      out.push_back(std::move(decl));
    } while (accept(TokenKind::Comma));
    return expectSemicolon("the declaration");
  }

  /// assignment ::= simple-assignment ';'
  bool parseAssignment(std::vector<StmtPtr> &out) {
    return parseSimpleAssignment(out) && expectSemicolon("the assignment");
  }

  /// simple-assignment ::= target ('=' | '+=' | '-=' | '*=' | '/=') expr
  ///                     | target ('++' | '--')
  /// target ::= '.O[n]' | plug | local
  /// `t op= e` is read as `t = t op e`, and `t++` as `t = t + 1`. A compound
  /// plug (`A.t = v`) becomes a block assigning its X, Y and Z children.
  bool parseSimpleAssignment(std::vector<StmtPtr> &out) {
    if (!at(TokenKind::OutputRef) && !at(TokenKind::Plug) && !at(TokenKind::Local)) {
      error(tok(), "expected an assignment, found " + found(tok()));
      return false;
    }
    if (tok().kind == TokenKind::Local && tok().text.find('.') != std::string::npos) {
      // Autodesk, "Vectors": "You cannot use the accessors to set individual parts of a vector".
      std::string base(tok().text.substr(0, tok().text.find('.')));
      error(tok(), "MEL cannot assign a vector component ('" + std::string(tok().text) + "'); assign the "
                   "whole vector, e.g. " + base + " = <<" + base + ".x, 5.5, " + base + ".z>>");
      return false;
    }
    const Token target = advance();
    if (target.kind == TokenKind::Local && at(TokenKind::LBracket)) {
      error(tok(), "array variables are not supported: the runtime computes scalars and vectors "
                   "only");
      return false;
    }
    ExprPtr value = parseAssignedValue(target);
    if (!value)
      return false;
    std::string children[3];
    if (target.kind == TokenKind::Plug && vectorPlugComponents(target.text, children)) {
      out.push_back(compoundPlugAssignment(target, children, std::move(value)));
      return true;
    }
    auto stmt = make<Stmt>(Stmt::Kind::Assign, target.loc);
    stmt->targetLoc = target.loc;
    stmt->targetLength = target.length;
    if (target.kind == TokenKind::OutputRef) {
      stmt->target = Stmt::Target::Output;
      stmt->outputIndex = target.index;
    } else {
      stmt->target = target.kind == TokenKind::Plug ? Stmt::Target::Plug : Stmt::Target::Local;
      stmt->targetName = target.text;
    }
    stmt->value = std::move(value);
    out.push_back(std::move(stmt));
    return true;
  }

  /// The value an assignment stores: after '=', 'op=' or '++' / '--'.
  ExprPtr parseAssignedValue(const Token &target) {
    const Token opTok = tok();
    std::optional<BinaryOp> compound;
    switch (opTok.kind) {
    case TokenKind::Assign: break;
    case TokenKind::PlusAssign: compound = BinaryOp::Add; break;
    case TokenKind::MinusAssign: compound = BinaryOp::Sub; break;
    case TokenKind::StarAssign: compound = BinaryOp::Mul; break;
    case TokenKind::SlashAssign: compound = BinaryOp::Div; break;
    case TokenKind::PlusPlus:
    case TokenKind::MinusMinus: {
      advance();
      auto one = make<Expr>(Expr::Kind::Number, opTok.loc);
      one->number = 1;
      one->isInt = true;
      return combine(opTok.kind == TokenKind::PlusPlus ? BinaryOp::Add : BinaryOp::Sub, opTok,
                     targetAsValue(target), std::move(one));
    }
    default:
      error(opTok, "expected '=' after " + describe(target.kind) + " '" + std::string(target.text) +
                       "', found " + found(opTok));
      return nullptr;
    }
    advance();
    ExprPtr value = parseExpression();
    if (!value || !compound)
      return value;
    return combine(*compound, opTok, targetAsValue(target), std::move(value));
  }

  /// `A.t = v;` as `{ vector <A.t> = v; A.translateX = <A.t>.x; ... }`: the
  /// hidden local (a name no text can spell) evaluates v once, and a scalar v
  /// fills every component, as Maya assigns a float to a vector attribute.
  StmtPtr compoundPlugAssignment(const Token &target, const std::string (&children)[3],
                                 ExprPtr value) {
    auto block = make<Stmt>(Stmt::Kind::Block, target.loc);
    auto decl = make<Stmt>(Stmt::Kind::Decl, target.loc);
    decl->declType = ast::LocalType::Vector;
    decl->targetName = hiddenName(target.text);
    decl->targetLoc = target.loc;
    decl->targetLength = target.length;
    decl->value = std::move(value);
    std::string hidden = decl->targetName;
    block->body.push_back(std::move(decl));
    for (int k = 0; k < 3; ++k) {
      auto assign = make<Stmt>(Stmt::Kind::Assign, target.loc);
      assign->target = Stmt::Target::Plug;
      assign->targetName = children[k];
      assign->targetLoc = target.loc;
      assign->targetLength = target.length;
      auto component = make<Expr>(Expr::Kind::Component, target.loc);
      component->name = hidden;
      component->index = static_cast<unsigned>(k);
      component->length = target.length;
      assign->value = std::move(component);
      block->body.push_back(std::move(assign));
    }
    return block;
  }

  /// A local name no text can spell (`<...>`), unique in the file.
  std::string hiddenName(std::string_view what) {
    return "<" + std::string(what) + " " + std::to_string(++hiddenNames_) + ">";
  }

  /// The value a compound assignment reads from its target.
  ExprPtr targetAsValue(const Token &target) {
    if (target.kind == TokenKind::Plug)
      return plugValue(target);
    auto e = make<Expr>(target.kind == TokenKind::OutputRef ? Expr::Kind::Output
                                                            : Expr::Kind::Local,
                        target.loc);
    e->index = target.index;
    e->name = target.kind == TokenKind::OutputRef ? std::string() : std::string(target.text);
    e->length = target.length;
    return e;
  }

  /// A plug read: one Plug node, or for a compound attribute (`A.t`) a
  /// vector of its X, Y and Z children.
  ExprPtr plugValue(const Token &t) {
    auto plug = [&](std::string_view name) {
      auto e = make<Expr>(Expr::Kind::Plug, t.loc);
      e->name = name;
      e->length = t.length;
      return e;
    };
    std::string children[3];
    if (!vectorPlugComponents(t.text, children))
      return plug(t.text);
    auto v = make<Expr>(Expr::Kind::Vector, t.loc);
    v->length = t.length;
    v->depth = 2;
    for (const std::string &child : children)
      v->operands.push_back(plug(child));
    return v;
  }

  /// switchstmt ::= 'switch' '(' expr ')' '{' clause* '}'
  /// clause ::= label+ statement* ('break' ';')?
  /// label ::= 'case' expr ':' | 'default' ':'
  /// Lowered here to `{ <switch> = expr; if (<switch> == a || ...) ... else ... }`.
  /// Only the last clause may fall through (into the end): rigc writes each
  /// clause once, as one branch of the chain.
  bool parseSwitch(std::vector<StmtPtr> &out) {
    const Token switchTok = advance();
    if (!expect(TokenKind::LParen, "after 'switch'"))
      return false;
    ExprPtr value = parseExpression();
    if (!value || !expect(TokenKind::RParen, "to close the 'switch' value") ||
        !expect(TokenKind::LBrace, "to open the 'switch' body"))
      return false;
    auto block = make<Stmt>(Stmt::Kind::Block, switchTok.loc);
    auto hold = make<Stmt>(Stmt::Kind::Assign, switchTok.loc);
    hold->target = Stmt::Target::Local;
    hold->targetName = hiddenName("switch");
    hold->targetLoc = switchTok.loc;
    hold->targetLength = switchTok.length;
    hold->value = std::move(value);
    const std::string hidden = hold->targetName;
    block->body.push_back(std::move(hold));
    ++switchDepth_;
    std::vector<SwitchClause> clauses;
    bool ok = parseSwitchClauses(switchTok, clauses);
    --switchDepth_;
    if (!ok) {
      // Past the switch's '}', so that its other clauses are not read as statements.
      for (int depth = 1; depth > 0 && !at(TokenKind::EndOfFile);) {
        const TokenKind k = advance().kind;
        depth += k == TokenKind::LBrace ? 1 : k == TokenKind::RBrace ? -1 : 0;
      }
      return true; // diagnosed (failed_ is set) and skipped: the caller skips nothing more
    }
    if (StmtPtr chain = switchChain(switchTok, hidden, clauses))
      block->body.push_back(std::move(chain));
    out.push_back(std::move(block));
    return true;
  }

  struct SwitchClause {
    std::vector<ExprPtr> labels; ///< the case values
    bool isDefault = false;
    StmtPtr body;                ///< a Block
  };

  /// The clauses up to and including the switch's '}'.
  bool parseSwitchClauses(const Token &switchTok, std::vector<SwitchClause> &clauses) {
    bool fallsThrough = false; ///< the clause before has statements and no 'break'
    while (!at(TokenKind::RBrace)) {
      if (!at(TokenKind::KwCase) && !at(TokenKind::KwDefault)) {
        error(tok(), "expected 'case', 'default' or '}' in the switch, found " + found(tok()));
        return false;
      }
      if (fallsThrough) {
        error(tok(), "the clause above falls through into this one: rigc lowers a switch to an "
                     "if/else chain, so end that clause with 'break;' (clauses may share "
                     "labels: 'case 1: case 2:')");
        return false;
      }
      SwitchClause clause;
      while (at(TokenKind::KwCase) || at(TokenKind::KwDefault)) {
        const Token label = advance();
        if (label.kind == TokenKind::KwCase) {
          // Above the '?:' row, so the label's ':' ends it.
          ExprPtr v = parseExpr(6);
          if (!v)
            return false;
          clause.labels.push_back(std::move(v));
        } else {
          clause.isDefault = true;
        }
        if (!expect(TokenKind::Colon, label.kind == TokenKind::KwCase ? "after the case value" : "after 'default'"))
          return false;
      }
      clause.body = make<Stmt>(Stmt::Kind::Block, tok().loc);
      bool ended = false;
      while (!at(TokenKind::KwCase) && !at(TokenKind::KwDefault) && !at(TokenKind::RBrace)) {
        if (at(TokenKind::EndOfFile)) {
          diag_.error(tok().loc, "expected '}' before end of input");
          diag_.note(switchTok.loc, "to close this 'switch'");
          failed_ = true;
          return false;
        }
        if (ended) {
          error(tok(), "statement after 'break' is never run");
          return false;
        }
        if (accept(TokenKind::KwBreak)) {
          if (!expectSemicolon("'break'"))
            return false;
          ended = true;
          continue;
        }
        if (!parseStatement(clause.body->body)) {
          skipStatement(); // as a block does: the error is out, the clause goes on
          failed_ = true;
        }
      }
      fallsThrough = !ended && !clause.body->body.empty();
      clauses.push_back(std::move(clause));
    }
    advance(); // '}'
    return true;
  }

  /// if (<switch> == a || <switch> == b) clause1 else if ... else default.
  StmtPtr switchChain(const Token &switchTok, const std::string &hidden,
                      std::vector<SwitchClause> &clauses) {
    StmtPtr chain;
    for (SwitchClause &c : clauses)
      if (c.isDefault)
        chain = std::move(c.body);
    for (size_t k = clauses.size(); k-- > 0;) {
      SwitchClause &c = clauses[k];
      if (c.isDefault)
        continue;
      ExprPtr cond;
      for (ExprPtr &label : c.labels) {
        auto v = make<Expr>(Expr::Kind::Local, label->loc);
        v->name = hidden;
        v->length = switchTok.length;
        Token eq = switchTok;
        eq.loc = label->loc;
        ExprPtr test = combine(BinaryOp::Eq, eq, std::move(v), std::move(label));
        if (!test)
          return nullptr;
        cond = cond ? combine(BinaryOp::Or, eq, std::move(cond), std::move(test)) : std::move(test);
        if (!cond)
          return nullptr;
      }
      auto stmt = make<Stmt>(Stmt::Kind::If, cond->loc);
      stmt->cond = std::move(cond);
      stmt->then = std::move(c.body);
      stmt->otherwise = std::move(chain);
      chain = std::move(stmt);
    }
    return chain;
  }

  /// A loop statement with its three parts (see ast::Stmt::Kind::Loop).
  StmtPtr makeLoop(const Token &kw, Stmt::LoopKind kind) {
    auto loop = make<Stmt>(Stmt::Kind::Loop, kw.loc);
    loop->loopKind = kind;
    loop->targetLoc = kw.loc;
    loop->targetLength = kw.length;
    for (int k = 0; k < 2; ++k)
      loop->body.push_back(make<Stmt>(Stmt::Kind::Block, kw.loc));
    return loop;
  }

  /// The body of a loop (parsed with loopDepth_ raised, for 'break').
  bool parseLoopBody(Stmt &loop) {
    ++loopDepth_;
    StmtPtr body = parseBranch();
    --loopDepth_;
    if (!body)
      return false;
    loop.body.push_back(std::move(body));
    return true;
  }

  /// forstmt ::= 'for' '(' assignments? ';' expr ';' assignments? ')' statement
  /// assignments ::= simple-assignment (',' simple-assignment)*
  bool parseFor(std::vector<StmtPtr> &out) {
    const Token forTok = advance();
    StmtPtr loop = makeLoop(forTok, Stmt::LoopKind::For);
    if (!expect(TokenKind::LParen, "after 'for'"))
      return false;
    if (!parseForHeader(*loop)) {
      skipLoopRest();
      return true; // diagnosed (failed_ is set) and skipped: the caller skips nothing more
    }
    if (!parseLoopBody(*loop))
      return false;
    out.push_back(std::move(loop));
    return true;
  }

  /// The header of a 'for' after its '(', through its ')'.
  bool parseForHeader(Stmt &loop) {
    if (!parseAssignments(loop.body[0]->body, TokenKind::Semicolon))
      return false;
    if (at(TokenKind::Semicolon)) {
      error(tok(), "a 'for' loop without a condition never ends");
      return false;
    }
    loop.cond = parseExpression();
    return loop.cond && expect(TokenKind::Semicolon, "after the 'for' condition") &&
           parseAssignments(loop.body[1]->body, TokenKind::RParen);
  }

  /// After an error in a loop header: past its ')' and the loop's statement.
  void skipLoopRest() {
    for (int depth = 1; depth > 0 && !at(TokenKind::EndOfFile) && !at(TokenKind::LBrace);) {
      const TokenKind k = advance().kind;
      depth += k == TokenKind::LParen ? 1 : k == TokenKind::RParen ? -1 : 0;
    }
    if (!at(TokenKind::RBrace))
      skipStatement();
  }

  /// The comma-separated assignments of a 'for' header, then `end`.
  bool parseAssignments(std::vector<StmtPtr> &out, TokenKind end) {
    if (!accept(end)) {
      do {
        if (at(TokenKind::Local) && tok(1).kind == TokenKind::Identifier && tok(1).text == "in") {
          error(tok(1), "'for ... in' loops over an array: arrays are not supported");
          return false;
        }
        if (!parseSimpleAssignment(out))
          return false;
      } while (accept(TokenKind::Comma));
      if (!expect(end, end == TokenKind::Semicolon ? "after the 'for' initialisation"
                                                    : "to close the 'for' header"))
        return false;
    }
    return true;
  }

  /// whilestmt ::= 'while' '(' expr ')' statement
  bool parseWhile(std::vector<StmtPtr> &out) {
    const Token whileTok = advance();
    StmtPtr loop = makeLoop(whileTok, Stmt::LoopKind::While);
    if (!expect(TokenKind::LParen, "after 'while'"))
      return false;
    loop->cond = parseExpression();
    if (!loop->cond || !expect(TokenKind::RParen, "to close the 'while' condition") ||
        !parseLoopBody(*loop))
      return false;
    out.push_back(std::move(loop));
    return true;
  }

  /// dostmt ::= 'do' statement 'while' '(' expr ')' ';'
  bool parseDo(std::vector<StmtPtr> &out) {
    const Token doTok = advance();
    StmtPtr loop = makeLoop(doTok, Stmt::LoopKind::Do);
    if (!parseLoopBody(*loop) || !expect(TokenKind::KwWhile, "after the body of 'do'") ||
        !expect(TokenKind::LParen, "after 'while'"))
      return false;
    loop->cond = parseExpression();
    if (!loop->cond || !expect(TokenKind::RParen, "to close the 'while' condition"))
      return false;
    out.push_back(std::move(loop));
    return expectSemicolon("the 'do' loop");
  }

  /// Builds a binary node, enforcing kMaxTreeDepth.
  ExprPtr combine(BinaryOp op, const Token &opTok, ExprPtr lhs, ExprPtr rhs) {
    auto e = make<Expr>(Expr::Kind::Binary, lhs->loc);
    e->binaryOp = op;
    e->opLoc = opTok.loc;
    e->length = lhs->length;
    e->depth = 1 + std::max(lhs->depth, rhs->depth);
    e->operands.reserve(2);
    e->operands.push_back(std::move(lhs));
    e->operands.push_back(std::move(rhs));
    if (e->depth > kMaxTreeDepth) {
      fatal_ = true;
      error(opTok, "expression is too long (more than " + std::to_string(kMaxTreeDepth) +
                       " nested operations); split it with local variables");
      return nullptr;
    }
    return e;
  }

  ExprPtr parseExpression() { return parseExpr(1); }

  /// expr ::= unary (infix-op expr)*      by binding power (kInfixTable)
  ///        | expr '?' expr ':' expr
  ExprPtr parseExpr(unsigned minPower) {
    DepthGuard guard(*this);
    if (!guard.ok)
      return nullptr;
    ExprPtr lhs = parseUnary();
    while (lhs && !fatal_) {
      const Token opTok = tok();
      if (opTok.kind == TokenKind::Assign) {
        error(opTok, "'=' assigns and cannot be used inside an expression; write '==' to compare");
        return nullptr;
      }
      if (opTok.kind == TokenKind::PlusPlus || opTok.kind == TokenKind::MinusMinus) {
        // Postfix `$x++` inside an expression changes $x while it is read:
        // the runtime computes values without side effects.
        error(opTok, "'" + std::string(opTok.text) + "' (increment/decrement) is not supported in an "
                     "expression; write '$x = $x " + opTok.text[0] + " 1;' as its own statement");
        return nullptr;
      }
      if (opTok.kind == TokenKind::VectorClose && vectorDepth_ == 0) {
        error(opTok, "'>>' closes a MEL vector literal (<<x, y, z>>); there is no shift operator");
        return nullptr;
      }
      if (opTok.kind == TokenKind::VectorOpen) {
        error(opTok, "'<<' opens a MEL vector literal (<<x, y, z>>) and cannot follow a value "
                     "(there is no shift operator)");
        return nullptr;
      }
      const InfixRow *row = infixRow(opTok.kind);
      if (!row || row->power < minPower)
        break;
      advance();
      unsigned rhsPower = row->rightAssoc ? row->power : row->power + 1;
      if (row->ternary) {
        ExprPtr then = parseExpr(1);
        if (!then || !expect(TokenKind::Colon, "in the conditional '?:' expression"))
          return nullptr;
        ExprPtr otherwise = parseExpr(rhsPower);
        if (!otherwise)
          return nullptr;
        auto e = make<Expr>(Expr::Kind::Ternary, lhs->loc);
        e->opLoc = opTok.loc;
        e->length = lhs->length;
        e->depth = 1 + std::max({lhs->depth, then->depth, otherwise->depth});
        e->operands.push_back(std::move(lhs));
        e->operands.push_back(std::move(then));
        e->operands.push_back(std::move(otherwise));
        lhs = std::move(e);
        continue;
      }
      ExprPtr rhs = parseExpr(rhsPower);
      if (!rhs)
        return nullptr;
      lhs = combine(row->op, opTok, std::move(lhs), std::move(rhs));
    }
    return lhs;
  }

  /// unary ::= ('-' | '+' | '!') unary | primary
  ExprPtr parseUnary() {
    const Token t = tok();
    UnaryOp op;
    switch (t.kind) {
    case TokenKind::Minus: op = UnaryOp::Neg; break;
    case TokenKind::Plus: op = UnaryOp::Plus; break;
    case TokenKind::Not: op = UnaryOp::Not; break;
    case TokenKind::MinusMinus:
    case TokenKind::PlusPlus:
      error(t, "'" + std::string(t.text) + "' (increment/decrement) is not supported in an expression; "
                              "for a double sign write '" + t.text[0] + " " + t.text[0] + "x'");
      return nullptr;
    default:
      return parsePrimary();
    }
    advance();
    ExprPtr operand = parseExpr(kUnaryPower);
    if (!operand)
      return nullptr;
    auto e = make<Expr>(Expr::Kind::Unary, t.loc);
    e->unaryOp = op;
    e->opLoc = t.loc;
    e->depth = operand->depth + 1;
    e->operands.push_back(std::move(operand));
    return e;
  }

  /// primary ::= number | '.I[n]' | '.O[n]' | plug | local | component | call | boolean
  ///           | vector | cast | '(' expr ')'
  ExprPtr parsePrimary() {
    const Token t = tok();
    auto leaf = [&](Expr::Kind kind) {
      auto e = make<Expr>(kind, t.loc);
      e->length = t.length;
      advance();
      return e;
    };
    switch (t.kind) {
    case TokenKind::Number: {
      auto e = leaf(Expr::Kind::Number);
      e->number = t.number;
      e->isInt = t.isInt;
      return e;
    }
    case TokenKind::InputRef:
    case TokenKind::OutputRef: {
      unsigned index = t.index;
      auto e = leaf(t.kind == TokenKind::InputRef ? Expr::Kind::Input : Expr::Kind::Output);
      e->index = index;
      return e;
    }
    case TokenKind::Plug:
      advance();
      return plugValue(t);
    case TokenKind::Local:
      return parseLocal();
    case TokenKind::Identifier:
      return parseIdentifier();
    case TokenKind::LParen: {
      if ((tok(1).kind == TokenKind::KwInt || tok(1).kind == TokenKind::KwFloat) &&
          tok(2).kind == TokenKind::RParen)
        return parseCast();
      advance();
      ExprPtr inner = parseExpression();
      if (!inner || !expect(TokenKind::RParen, "to close '('"))
        return nullptr;
      return inner;
    }
    case TokenKind::KwTime:
    case TokenKind::KwFrame: {
      // The scene time is an input like any other: the caller supplies the
      // plugs `time` (seconds) and `frame` (docs/language.md, "Time").
      advance();
      auto e = make<Expr>(Expr::Kind::Plug, t.loc);
      e->name = t.kind == TokenKind::KwTime ? "time" : "frame";
      e->isTimeKeyword = true;
      e->length = static_cast<unsigned>(t.text.size());
      return e;
    }
    case TokenKind::String:
      error(t, "strings are not supported: the runtime computes numbers only");
      return nullptr;
    case TokenKind::Backtick:
      error(t, "backtick command substitution (`...`) is not supported: it runs MEL commands");
      skipPast(TokenKind::Backtick);
      return nullptr;
    case TokenKind::VectorOpen:
      return parseVectorLiteral();
    case TokenKind::KwInt:
    case TokenKind::KwFloat:
      if (tok(1).kind == TokenKind::LParen)
        return parseCast();
      [[fallthrough]];
    default:
      if (t.kind >= TokenKind::KwIf && t.kind <= TokenKind::KwContinue)
        error(t, "keyword " + describe(t.kind) + " cannot be used as a value");
      else
        error(t, "expected an expression, found " + found(t));
      return nullptr;
    }
  }

  /// local ::= '$name'
  /// component ::= '$name' ('.x' | '.y' | '.z')
  ExprPtr parseLocal() {
    const Token t = advance();
    const size_t dot = t.text.find('.');
    if (dot != std::string::npos) {
      const std::string suffix(t.text.substr(dot + 1));
      if (suffix != "x" && suffix != "y" && suffix != "z") {
        error(t, "'." + suffix + "' is not a vector component: write .x, .y or .z");
        return nullptr;
      }
      auto e = make<Expr>(Expr::Kind::Component, t.loc);
      e->name = t.text.substr(0, dot);
      e->index = static_cast<unsigned>(suffix[0] - 'x');
      e->length = t.length;
      return e;
    }
    if (at(TokenKind::LBracket)) {
      error(tok(), "array variables are not supported: the runtime computes scalars and vectors "
                   "only");
      return nullptr;
    }
    auto e = make<Expr>(Expr::Kind::Local, t.loc);
    e->name = t.text;
    e->length = t.length;
    return e;
  }

  /// vector ::= '<<' expr ',' expr ',' expr '>>'
  ExprPtr parseVectorLiteral() {
    const Token open = advance();
    auto v = make<Expr>(Expr::Kind::Vector, open.loc);
    v->length = open.length;
    ++vectorDepth_;
    for (int k = 0; k < 3; ++k) {
      if (k > 0 && !expect(TokenKind::Comma, "between the components of a vector literal"))
        break;
      ExprPtr component = parseExpression();
      if (!component)
        break;
      v->depth = std::max(v->depth, static_cast<uint16_t>(component->depth + 1));
      v->operands.push_back(std::move(component));
    }
    --vectorDepth_;
    if (v->operands.size() != 3)
      return nullptr;
    if (!expect(TokenKind::VectorClose, "to close the vector literal (it has three components)"))
      return nullptr;
    return v;
  }

  /// cast ::= '(' ('int' | 'float') ')' unary | ('int' | 'float') '(' expr ')'
  /// The first form binds like a unary operator: (int)$x * 2 == ((int)$x) * 2.
  ExprPtr parseCast() {
    const bool parenthesized = at(TokenKind::LParen);
    const Token open = tok();
    if (parenthesized)
      advance();
    const Token type = advance();
    auto e = make<Expr>(Expr::Kind::Cast, open.loc);
    e->castType = static_cast<uint8_t>(type.kind == TokenKind::KwInt ? ast::LocalType::Int
                                                                    : ast::LocalType::Float);
    e->opLoc = type.loc;
    e->length = open.length;
    advance(); // ')' of the cast, or '(' of the call form
    ExprPtr operand = parenthesized ? parseExpr(kUnaryPower) : parseExpression();
    if (!operand)
      return nullptr;
    if (!parenthesized && !expect(TokenKind::RParen, "to close '" + std::string(type.text) + "('"))
      return nullptr;
    e->depth = operand->depth + 1;
    e->operands.push_back(std::move(operand));
    return e;
  }

  /// Consumes tokens up to and including the next `kind` on this statement.
  void skipPast(TokenKind kind) {
    advance();
    while (!at(TokenKind::EndOfFile) && !at(TokenKind::Semicolon) && !at(kind))
      advance();
    accept(kind);
  }

  /// call ::= identifier '(' (expr (',' expr)*)? ')'
  /// boolean ::= 'true' | 'false' | 'on' | 'off' | 'yes' | 'no'
  ExprPtr parseIdentifier() {
    const Token name = tok();
    bool boolValue;
    if (tok(1).kind != TokenKind::LParen) {
      if (isBooleanLiteral(name.text, boolValue)) {
        auto e = make<Expr>(Expr::Kind::Number, name.loc);
        e->number = boolValue ? 1 : 0;
        e->isInt = true;
        e->length = name.length;
        advance();
        return e;
      }
      if (isMelCommand(name.text))
        error(name, melCommandMessage(name.text));
      else
        error(name, "unknown name '" + std::string(name.text) + "': write plugs as Node.attribute, locals "
                                                   "as $name, and calls as name(...)");
      return nullptr;
    }
    ir::Op op;
    const VectorBuiltinInfo *vectorFn = findVectorBuiltin(name.text);
    if (!vectorFn && !ir::lookupBuiltin(name.text, op)) {
      reportUnknownFunction(name);
      return nullptr;
    }
    auto call = make<Expr>(Expr::Kind::Call, name.loc);
    call->name = name.text;
    call->length = name.length;
    advance(); // name
    advance(); // '('
    if (!at(TokenKind::RParen)) {
      do {
        ExprPtr arg = parseExpression();
        if (!arg)
          return nullptr;
        call->depth = std::max(call->depth, static_cast<uint16_t>(arg->depth + 1));
        call->operands.push_back(std::move(arg));
      } while (accept(TokenKind::Comma));
    }
    if (!expect(TokenKind::RParen, "to close the call to '" + std::string(name.text) + "'"))
      return nullptr;
    unsigned arity = vectorFn ? vectorFn->arity : ir::arity(op);
    if (call->operands.size() != arity) {
      diag_.error(name.loc,
                  "'" + std::string(name.text) + "' takes " + std::to_string(arity) +
                      (arity == 1 ? " argument (" : " arguments (") +
                      (vectorFn ? std::string(vectorFn->params)
                                : builtinParameters(name.text)) +
                      "); got " +
                      std::to_string(call->operands.size()),
                  name.length);
      failed_ = true;
      return nullptr;
    }
    return call;
  }

  void reportUnknownFunction(const Token &name) {
    if (isMelCommand(name.text)) {
      error(name, melCommandMessage(name.text));
      return;
    }
    if (const Unsupported *u = unsupportedFunction(name.text)) {
      error(name, "'" + std::string(name.text) + "' is not supported: it " + u->why);
      return;
    }
    std::string lowered(name.text);
    for (char &c : lowered)
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    std::string best;
    unsigned bestDistance = ~0u;
    for (unsigned i = 0; i < ir::kNumOps; ++i) {
      const std::string_view maya = ops::mayaName(ir::opInfo(static_cast<ir::Op>(i)));
      if (maya.empty())
        continue;
      // Case is ignored: 'Clamp' and 'SmoothStep' are the usual slips.
      unsigned d = editDistance(lowered, maya);
      if (d < bestDistance) {
        bestDistance = d;
        best = maya;
      }
    }
    std::string message = "unknown function '" + std::string(name.text) + "'";
    if (!best.empty() && bestDistance <= 2 && 2 * bestDistance <= name.text.size())
      message += "; did you mean '" + best + "'?";
    error(name, message);
  }
};

} // namespace

std::string tooManyNodesMessage() {
  return "too much expression text: more than " + std::to_string(kMaxFileNodes) +
         " operations, operands and statements in one file (a Maya expression node has a few "
         "hundred at most); split it into several files";
}

std::string builtinParameters(std::string_view name) {
  ir::Op op;
  if (!ir::lookupBuiltin(name, op))
    return {};
  return std::string(ops::mayaParams(ir::opInfo(op)));
}

bool parseStatements(const TextSource &src, const SourceManager &sm, DiagnosticEngine &diag,
                     std::vector<StmtPtr> &out) {
  unsigned errorsBefore = diag.errorCount();
  Parser parser(src, sm, diag);
  parser.parseProgram(out);
  parser.drainLexer();
  return !parser.failed() && diag.errorCount() == errorsBefore;
}

} // namespace rigc::frontend
