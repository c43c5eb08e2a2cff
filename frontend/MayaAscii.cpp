#include "frontend/MayaAscii.h"

#include "frontend/Lexer.h"
#include "frontend/Parser.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <functional>
#include <cstdlib>
#include <map>
#include <set>
#include <unordered_map>

namespace rigc::frontend {

namespace {

/// A word of a MEL command: bare word, string (decoded, with the file offset
/// of each byte), or one of `( ) +`.
struct Word {
  enum Kind { Bare, String, LParen, RParen, Plus } kind = Bare;
  std::string text;
  size_t offset = 0;
  std::vector<size_t> offsets; // String only
};

class Scanner {
public:
  Scanner(uint32_t fileId, const SourceManager &sm, DiagnosticEngine &diag)
      : fileId_(fileId), sm_(sm), text_(sm.text(fileId)), diag_(diag) {}

  bool atEnd() {
    skipSpaceAndComments();
    return pos_ >= text_.size();
  }

  /// Reads the first word of the next statement (a bare command name).
  std::string_view command(size_t &at) {
    skipSpaceAndComments();
    at = pos_;
    size_t start = pos_;
    while (pos_ < text_.size() && !isSpace(text_[pos_]) && text_[pos_] != ';' &&
           text_[pos_] != '"')
      ++pos_;
    return std::string_view(text_).substr(start, pos_ - start);
  }

  /// Skips to just past the `;` that ends the statement, stepping over strings.
  void skipStatement() {
    while (pos_ < text_.size()) {
      char c = text_[pos_++];
      if (c == ';')
        return;
      if (c == '"')
        skipString();
    }
  }

  /// Reads the rest of the statement as words. False on an unterminated string.
  bool words(std::vector<Word> &out) {
    for (;;) {
      skipSpaceAndComments();
      if (pos_ >= text_.size())
        return true; // a last statement without ';'
      char c = text_[pos_];
      if (c == ';') {
        ++pos_;
        return true;
      }
      Word w;
      w.offset = pos_;
      if (c == '"') {
        w.kind = Word::String;
        if (!readString(w))
          return false;
      } else if (c == '(' || c == ')' || c == '+') {
        w.kind = c == '(' ? Word::LParen : c == ')' ? Word::RParen : Word::Plus;
        w.text = c;
        ++pos_;
      } else {
        while (pos_ < text_.size() && !isSpace(text_[pos_]) && text_[pos_] != ';' &&
               text_[pos_] != '"' && text_[pos_] != '(' && text_[pos_] != ')')
          w.text += text_[pos_++];
      }
      out.push_back(std::move(w));
    }
  }

  SourceLoc locationOf(size_t offset) const { return sm_.locForOffset(fileId_, offset); }

private:
  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

  void skipSpaceAndComments() {
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (isSpace(c)) {
        ++pos_;
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
        while (pos_ < text_.size() && text_[pos_] != '\n')
          ++pos_;
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
        size_t end = text_.find("*/", pos_ + 2);
        pos_ = end == std::string::npos ? text_.size() : end + 2;
      } else {
        return;
      }
    }
  }

  void skipString() {
    while (pos_ < text_.size()) {
      char c = text_[pos_++];
      if (c == '\\' && pos_ < text_.size())
        ++pos_;
      else if (c == '"')
        return;
    }
  }

  /// MEL string escapes: \n \t \r \" \\ (any other \x stands for x).
  bool readString(Word &w) {
    size_t open = pos_++;
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (c == '"') {
        ++pos_;
        return true;
      }
      size_t at = pos_;
      if (c == '\\' && pos_ + 1 < text_.size()) {
        char e = text_[pos_ + 1];
        c = e == 'n' ? '\n' : e == 't' ? '\t' : e == 'r' ? '\r' : e;
        pos_ += 2;
      } else {
        ++pos_;
      }
      w.text += c;
      w.offsets.push_back(at);
    }
    diag_.error(locationOf(open), "unterminated string in Maya ASCII statement");
    return false;
  }

  uint32_t fileId_;
  const SourceManager &sm_;
  const std::string &text_;
  DiagnosticEngine &diag_;
  size_t pos_ = 0;
};

/// Joins `"a" + "b"`, optionally parenthesized, starting at words[i].
bool readStringValue(const std::vector<Word> &words, size_t i, Word &out) {
  bool paren = i < words.size() && words[i].kind == Word::LParen;
  if (paren)
    ++i;
  bool first = true;
  while (i < words.size()) {
    if (words[i].kind != Word::String)
      return false;
    if (first)
      out.offset = words[i].offset;
    out.text += words[i].text;
    out.offsets.insert(out.offsets.end(), words[i].offsets.begin(), words[i].offsets.end());
    first = false;
    ++i;
    if (i < words.size() && words[i].kind == Word::Plus) {
      ++i;
      continue;
    }
    break;
  }
  if (paren && (i >= words.size() || words[i].kind != Word::RParen))
    return false;
  return !first;
}

/// Splits "node.attr" at the first '.' after the node name (node names may
/// hold '|' and ':' but not '.').
bool splitPlug(std::string_view plug, std::string_view &node, std::string_view &attr) {
  size_t dot = plug.find('.');
  if (dot == std::string_view::npos)
    return false;
  node = plug.substr(0, dot);
  attr = plug.substr(dot + 1);
  return true;
}

/// `in[3]` / `input[3]` -> 3 when the attribute is `base` (short or long).
bool indexedAttr(std::string_view attr, std::string_view shortName, std::string_view longName,
                 unsigned &index) {
  size_t br = attr.find('[');
  if (br == std::string_view::npos || attr.back() != ']')
    return false;
  std::string_view base = attr.substr(0, br);
  if (base != shortName && base != longName)
    return false;
  std::string_view digits = attr.substr(br + 1, attr.size() - br - 2);
  auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
  return ec == std::errc() && p == digits.data() + digits.size() && index <= kMaxPlugIndex;
}

/// Range form of setAttr ".in[17:21]" or single ".in[3]".
bool indexRange(std::string_view attr, unsigned &first, unsigned &last) {
  std::string_view a = attr;
  if (!a.empty() && a[0] == '.')
    a.remove_prefix(1);
  size_t br = a.find('[');
  if (br == std::string_view::npos || a.back() != ']')
    return false;
  std::string_view base = a.substr(0, br);
  if (base != "in" && base != "input")
    return false;
  std::string_view inside = a.substr(br + 1, a.size() - br - 2);
  size_t colon = inside.find(':');
  std::string_view lo = inside.substr(0, colon);
  std::string_view hi = colon == std::string_view::npos ? lo : inside.substr(colon + 1);
  auto r1 = std::from_chars(lo.data(), lo.data() + lo.size(), first);
  auto r2 = std::from_chars(hi.data(), hi.data() + hi.size(), last);
  return r1.ec == std::errc() && r2.ec == std::errc() && first <= last && last <= kMaxPlugIndex;
}

/// setAttr flags that take one value.
bool flagTakesValue(std::string_view f) {
  static const std::set<std::string_view> withValue = {"-k", "-l", "-cb", "-s", "-type",
                                                       "-ch", "-ca", "-c", "-keyable",
                                                       "-lock", "-channelBox", "-size"};
  return withValue.count(f) != 0;
}

struct SceneNode {
  std::string type;
  size_t expressionIndex = 0; // for expression nodes
  double conversionFactor = 1.0;
};

} // namespace

std::string normalizePlugName(std::string_view plug) {
  // Only the transform and joint channels rigs drive: short names of other
  // node types can mean different things (`.o` is `output` on one node type
  // and `outTime` on another), so they are kept as written.
  static const std::unordered_map<std::string_view, std::string_view> longNames = {
      {"tx", "translateX"}, {"ty", "translateY"}, {"tz", "translateZ"}, {"t", "translate"},
      {"rx", "rotateX"},    {"ry", "rotateY"},    {"rz", "rotateZ"},    {"r", "rotate"},
      {"sx", "scaleX"},     {"sy", "scaleY"},     {"sz", "scaleZ"},     {"s", "scale"},
      {"v", "visibility"},  {"ro", "rotateOrder"}, {"jo", "jointOrient"},
      {"jox", "jointOrientX"}, {"joy", "jointOrientY"}, {"joz", "jointOrientZ"},
      {"shx", "shearX"}, {"shy", "shearY"}, {"shz", "shearZ"}, {"sh", "shear"},
      {"rp", "rotatePivot"}, {"sp", "scalePivot"}, {"ra", "rotateAxis"},
      {"rax", "rotateAxisX"}, {"ray", "rotateAxisY"}, {"raz", "rotateAxisZ"},
  };

  std::string_view node, attr;
  if (!splitPlug(plug, node, attr))
    return std::string(plug);
  // Only the last attribute of a compound path (`a.b`) is looked up, and a
  // multi index (`[3]`) is kept as written.
  size_t lastDot = attr.rfind('.');
  std::string_view head = lastDot == std::string_view::npos ? "" : attr.substr(0, lastDot + 1);
  std::string_view leaf = lastDot == std::string_view::npos ? attr : attr.substr(lastDot + 1);
  size_t br = leaf.find('[');
  std::string_view base = leaf.substr(0, br);
  std::string_view index = br == std::string_view::npos ? "" : leaf.substr(br);
  auto it = longNames.find(base);
  std::string out(node);
  out += '.';
  out += head;
  out += it == longNames.end() ? base : it->second;
  out += index;
  return out;
}

bool scanMayaAscii(uint32_t fileId, const SourceManager &sm, DiagnosticEngine &diag,
                   std::vector<MayaExpressionNode> &out) {
  const std::string &text = sm.text(fileId);
  Scanner scan(fileId, sm, diag);
  std::unordered_map<std::string, SceneNode> nodes; // expression and unitConversion nodes
  std::vector<std::pair<std::string, std::string>> connections;
  std::string current;     // the node setAttr applies to
  bool currentKept = false;
  unsigned errorsBefore = diag.errorCount();

  while (!scan.atEnd()) {
    size_t at;
    std::string_view cmd = scan.command(at);
    if (cmd == "createNode") {
      std::vector<Word> w;
      if (!scan.words(w))
        break;
      std::string type, name;
      for (size_t i = 0; i < w.size(); ++i) {
        if (w[i].kind == Word::Bare && w[i].text == "-n" && i + 1 < w.size()) {
          name = w[++i].text;
        } else if (w[i].kind == Word::Bare && (w[i].text == "-p" || w[i].text == "-parent") &&
                   i + 1 < w.size()) {
          ++i;
        } else if (w[i].kind == Word::Bare && !w[i].text.empty() && w[i].text[0] != '-' &&
                   type.empty()) {
          type = w[i].text;
        }
      }
      current = name;
      currentKept = (type == "expression" || type == "unitConversion") && !name.empty();
      if (currentKept) {
        SceneNode n;
        n.type = type;
        if (type == "expression") {
          n.expressionIndex = out.size();
          MayaExpressionNode e;
          e.name = name;
          e.loc = scan.locationOf(at);
          out.push_back(std::move(e));
        }
        nodes[name] = n;
      }
    } else if (cmd == "select") {
      // `select -ne NAME;` makes NAME the target of the setAttr lines after it.
      std::vector<Word> w;
      if (!scan.words(w))
        break;
      current.clear();
      for (const Word &x : w)
        if (x.kind != Word::Bare || (!x.text.empty() && x.text[0] != '-'))
          current = x.text;
      currentKept = nodes.count(current) != 0;
    } else if (cmd == "setAttr" && currentKept) {
      std::vector<Word> w;
      if (!scan.words(w))
        break;
      size_t i = 0;
      std::string type;
      Word attr;
      bool haveAttr = false;
      while (i < w.size()) {
        if (w[i].kind == Word::Bare && !w[i].text.empty() && w[i].text[0] == '-' &&
            !(w[i].text.size() > 1 && (std::isdigit(static_cast<unsigned char>(w[i].text[1])) ||
                                       w[i].text[1] == '.'))) {
          if (w[i].text == "-type" && i + 1 < w.size())
            type = w[i + 1].text;
          i += flagTakesValue(w[i].text) ? 2 : 1;
          continue;
        }
        if (!haveAttr && w[i].kind == Word::String) {
          attr = w[i];
          haveAttr = true;
          ++i;
          continue;
        }
        break;
      }
      if (!haveAttr)
        continue;
      SceneNode &node = nodes[current];
      std::string_view a = attr.text;
      if (node.type == "unitConversion") {
        if ((a == ".cf" || a == ".conversionFactor") && i < w.size())
          node.conversionFactor = std::strtod(w[i].text.c_str(), nullptr);
      } else if (node.type == "expression") {
        MayaExpressionNode &e = out[node.expressionIndex];
        if (a == ".ixp" || a == ".internalExpression") {
          Word value;
          if (!readStringValue(w, i, value)) {
            diag.error(scan.locationOf(attr.offset),
                       "expression '" + e.name + "': .ixp is not a string value");
            continue;
          }
          e.ixp = std::move(value.text);
          e.ixpOffsets = std::move(value.offsets);
          e.hasIxp = true;
        } else {
          unsigned first, last;
          if (indexRange(a, first, last)) {
            for (unsigned k = first; k <= last && i < w.size(); ++k, ++i) {
              if (e.inputs.size() <= k)
                e.inputs.resize(k + 1);
              e.inputs[k].constant = std::strtod(w[i].text.c_str(), nullptr);
            }
          }
        }
      }
    } else if (cmd == "connectAttr") {
      std::vector<Word> w;
      if (!scan.words(w))
        break;
      std::vector<std::string> plugs;
      for (const Word &x : w)
        if (x.kind == Word::String)
          plugs.push_back(x.text);
      if (plugs.size() >= 2)
        connections.emplace_back(plugs[0], plugs[1]);
    } else {
      scan.skipStatement();
    }
  }
  if (diag.errorCount() != errorsBefore)
    return false;

  // Wiring. Node names in connectAttr may carry a leading ':' (root namespace).
  auto nodeOf = [&](const std::string &plug, std::string_view &attr) -> SceneNode * {
    std::string_view node;
    if (!splitPlug(plug, node, attr))
      return nullptr;
    if (!node.empty() && node[0] == ':')
      node.remove_prefix(1);
    auto it = nodes.find(std::string(node));
    return it == nodes.end() ? nullptr : &it->second;
  };
  std::multimap<std::string, std::string> bySource, byDest;
  for (const auto &[src, dst] : connections) {
    std::string_view a;
    std::string s = src, d = dst;
    if (!s.empty() && s[0] == ':' && nodeOf(s, a)) s.erase(0, 1);
    if (!d.empty() && d[0] == ':' && nodeOf(d, a)) d.erase(0, 1);
    bySource.emplace(s, d);
    byDest.emplace(d, s);
  }
  auto isConversion = [&](const std::string &plug, std::string_view want1,
                          std::string_view want2, std::string &nodeName) {
    std::string_view attr;
    SceneNode *n = nodeOf(plug, attr);
    if (!n || n->type != "unitConversion" || (attr != want1 && attr != want2))
      return false;
    nodeName = plug.substr(0, plug.find('.'));
    return true;
  };

  // One pass over the wires into expression nodes, one over the wires out of
  // them: linear in the number of connections, however large the scene.
  {
    for (const auto &[dst, src] : byDest) {
      std::string_view attr;
      SceneNode *n = nodeOf(dst, attr);
      if (!n || n->type != "expression")
        continue;
      MayaExpressionNode &e = out[n->expressionIndex];
      unsigned index;
      if (attr == "tim" || attr == "time") {
        e.timeConnected = true;
      } else if (indexedAttr(attr, "in", "input", index)) {
        if (e.inputs.size() <= index)
          e.inputs.resize(index + 1);
        std::string plug = src;
        double factor = 1.0;
        std::string conv;
        // Follow unitConversion nodes upstream (bounded: a cycle stops).
        for (int hops = 0; hops < 16 && isConversion(plug, "o", "output", conv); ++hops) {
          factor *= nodes[conv].conversionFactor;
          auto up = byDest.find(conv + ".i");
          if (up == byDest.end())
            up = byDest.find(conv + ".input");
          if (up == byDest.end()) {
            plug.clear();
            break;
          }
          plug = up->second;
        }
        e.inputs[index].plug = plug.empty() ? "" : normalizePlugName(plug);
        e.inputs[index].factor = factor;
      }
    }
    for (const auto &[src, dst] : bySource) {
      std::string_view attr;
      SceneNode *n = nodeOf(src, attr);
      unsigned index;
      if (!n || n->type != "expression" || !indexedAttr(attr, "out", "output", index))
        continue;
      MayaExpressionNode &e = out[n->expressionIndex];
      if (e.outputs.size() <= index)
        e.outputs.resize(index + 1);
      std::string plug = dst;
      double factor = 1.0;
      std::string conv;
      for (int hops = 0; hops < 16 && isConversion(plug, "i", "input", conv); ++hops) {
        factor *= nodes[conv].conversionFactor;
        auto down = bySource.find(conv + ".o");
        if (down == bySource.end())
          down = bySource.find(conv + ".output");
        if (down == bySource.end()) {
          plug.clear();
          break;
        }
        plug = down->second;
      }
      if (plug.empty())
        continue;
      MayaExpressionNode::Output &o = e.outputs[index];
      if (o.plug.empty()) {
        o.plug = normalizePlugName(plug);
        o.factor = factor;
      } else {
        o.extraPlugs.push_back(normalizePlugName(plug));
      }
    }
  }
  return true;
}

namespace {

ast::ExprPtr number(double v, SourceLoc loc) {
  auto n = std::make_unique<ast::Expr>(ast::Expr::Kind::Number, loc);
  n->number = v;
  n->isInt = false;
  return n;
}

ast::ExprPtr scaled(ast::ExprPtr e, double factor) {
  SourceLoc loc = e->loc;
  auto mul = std::make_unique<ast::Expr>(ast::Expr::Kind::Binary, loc);
  mul->binaryOp = ast::BinaryOp::Mul;
  mul->operands.push_back(std::move(e));
  mul->operands.push_back(number(factor, loc));
  return mul;
}

struct Rewrite {
  const MayaExpressionNode &node;
  std::vector<std::string> &inputs;      ///< the expression's input plugs
  const std::vector<unsigned> &newIndex; ///< connected input -> compacted index
  DiagnosticEngine &diag;
  bool ok = true;
};

/// Replaces `.I[n]` by its stored constant (0 when it has none, as in Maya)
/// or, for a connected input, by `.I[k] * cf` with k its compacted index.
void rewriteInputs(ast::ExprPtr &e, Rewrite &rw) {
  if (!e)
    return;
  if (e->kind == ast::Expr::Kind::Plug && e->isTimeKeyword) {
    // The scene time: an input plug named `time` / `frame` that the caller
    // supplies (in Maya it is :time1.outTime, wired to the node's .time).
    auto it = std::find(rw.inputs.begin(), rw.inputs.end(), e->name);
    e->kind = ast::Expr::Kind::Input;
    e->index = static_cast<unsigned>(it - rw.inputs.begin());
    if (it == rw.inputs.end())
      rw.inputs.push_back(e->name);
    return;
  }
  if (e->kind == ast::Expr::Kind::Plug) {
    rw.diag.error(e->loc, "plug '" + e->name + "' in the internal text of expression '" +
                              rw.node.name + "': .ixp reads inputs as .I[n]",
                  static_cast<unsigned>(e->name.size()));
    rw.ok = false;
    return;
  }
  if (e->kind == ast::Expr::Kind::Input) {
    unsigned n = e->index;
    const MayaExpressionNode::Input *in =
        n < rw.node.inputs.size() ? &rw.node.inputs[n] : nullptr;
    if (!in || in->plug.empty()) {
      e = number(in && in->constant ? *in->constant : 0.0, e->loc);
    } else {
      e->index = rw.newIndex[n];
      if (in->factor != 1.0)
        e = scaled(std::move(e), in->factor);
    }
    return;
  }
  for (ast::ExprPtr &op : e->operands)
    rewriteInputs(op, rw);
}

void rewriteStatement(ast::StmtPtr &s, Rewrite &rw) {
  if (!s)
    return;
  const MayaExpressionNode &node = rw.node;
  if (s->kind == ast::Stmt::Kind::Assign && s->target == ast::Stmt::Target::Plug) {
    rw.diag.error(s->targetLoc, "plug '" + s->targetName +
                                    "' assigned in the internal text of expression '" +
                                    node.name + "': .ixp writes outputs as .O[n]",
                  static_cast<unsigned>(s->targetName.size()));
    rw.ok = false;
  }
  rewriteInputs(s->value, rw);
  rewriteInputs(s->cond, rw);
  if (s->kind == ast::Stmt::Kind::Assign && s->target == ast::Stmt::Target::Output &&
      s->outputIndex < node.outputs.size() && node.outputs[s->outputIndex].factor != 1.0 &&
      s->value)
    s->value = scaled(std::move(s->value), node.outputs[s->outputIndex].factor);
  rewriteStatement(s->then, rw);
  rewriteStatement(s->otherwise, rw);
  for (ast::StmtPtr &b : s->body)
    rewriteStatement(b, rw);
}

} // namespace

bool expressionFromNode(MayaExpressionNode node, uint32_t fileId, SourceManager &sm,
                        DiagnosticEngine &diag, ast::Expression &e) {
  e.name = node.name;
  e.loc = node.loc;
  e.fileId = fileId;
  e.text = node.ixp;
  TextSource src;
  src.fileId = fileId;
  src.text = node.ixp;
  src.rawOffsets = node.ixpOffsets;
  if (!parseStatements(src, sm, diag, e.body)) {
    return false;
  }
  unsigned maxOut = 0;
  bool anyOut = false;
  std::function<void(const ast::StmtPtr &)> scanOutputs = [&](const ast::StmtPtr &s) {
    if (!s)
      return;
    if (s->kind == ast::Stmt::Kind::Assign && s->target == ast::Stmt::Target::Output) {
      maxOut = std::max(maxOut, s->outputIndex);
      anyOut = true;
    }
    scanOutputs(s->then);
    scanOutputs(s->otherwise);
    for (const ast::StmtPtr &b : s->body)
      scanOutputs(b);
  };
  for (const ast::StmtPtr &s : e.body)
    scanOutputs(s);
  size_t numOutputs = anyOut ? maxOut + 1 : 0;
  if (node.outputs.size() < numOutputs)
    node.outputs.resize(numOutputs);
  for (size_t k = 0; k < node.outputs.size(); ++k) {
    MayaExpressionNode::Output &o = node.outputs[k];
    if (o.plug.empty())
      o.plug = node.name + ".output[" + std::to_string(k) + "]";
    for (const std::string &extra : o.extraPlugs)
      diag.warning(node.loc, "expression '" + node.name + "': .O[" + std::to_string(k) +
                                 "] also drives '" + extra +
                                 "'; only its first destination '" + o.plug + "' is compiled");
    e.outputs.push_back(o.plug);
    e.init.push_back(0.0);
  }
  // Only connected inputs stay inputs; they are renumbered densely so that
  // the compiled rig asks for no value it does not read.
  std::vector<unsigned> newIndex(node.inputs.size(), 0);
  for (size_t k = 0; k < node.inputs.size(); ++k) {
    if (node.inputs[k].plug.empty())
      continue;
    newIndex[k] = static_cast<unsigned>(e.inputs.size());
    e.inputs.push_back(node.inputs[k].plug);
  }
  Rewrite rw{node, e.inputs, newIndex, diag};
  for (ast::StmtPtr &s : e.body)
    rewriteStatement(s, rw);
  if (!rw.ok) {
    return false;
  }
  return true;
}

bool readMayaAsciiBuffer(uint32_t fileId, SourceManager &sm, DiagnosticEngine &diag,
                         std::vector<ast::Expression> &out) {
  std::vector<MayaExpressionNode> nodes;
  if (!scanMayaAscii(fileId, sm, diag, nodes))
    return false;
  bool ok = true;
  size_t fileNodes = 0;
  for (MayaExpressionNode &node : nodes) {
    if (!node.hasIxp) {
      diag.warning(node.loc, "expression node '" + node.name + "' has no .ixp text; skipped");
      continue;
    }
    ast::Expression e;
    if (!expressionFromNode(node, fileId, sm, diag, e)) {
      ok = false;
      continue;
    }
    // The scene's trees together are bounded, not only each one.
    fileNodes += ast::countNodes(e);
    if (fileNodes > kMaxFileNodes) {
      diag.error(node.loc, tooManyNodesMessage());
      return false;
    }
    out.push_back(std::move(e));
  }
  return ok;
}

} // namespace rigc::frontend
