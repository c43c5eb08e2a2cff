//===- Readers.cpp - XML export, Expression Editor text, internal text ------===//
//
// Three ways an expression reaches rigc, one AST:
//
//  * internal text (`.I[n]` / `.O[n]`), as Maya stores it in `.ixp`;
//  * the XML export of the seed talk: `<expression ixp=".." o0=".." i0=".."
//    init=".." id=".."/>` elements anywhere in a document. tinyxml2 checks the
//    document and walks it; the `ixp` text is then decoded again from the raw
//    file with a map from each decoded byte to the file offset it came from,
//    so an error inside `ixp` points at its line:column in the .xml file even
//    when the attribute spells newlines as `&#13;&#10;` and `<` as `&lt;`;
//  * Maya ASCII scenes (.ma), read by MayaAscii.cpp; readFile dispatches;
//  * Expression Editor text with named plugs: every assigned plug becomes an
//    output (numbered by first assignment), every other plug an input
//    (numbered by first read).
//
// Expression names: the `id` attribute, else the first output plug made an
// identifier (`ir::sanitizeName`), else the file stem; names are kept unique
// within one file with `_2`, `_3` suffixes.
//
//===----------------------------------------------------------------------===//
#include "frontend/Frontend.h"
#include "frontend/MayaAscii.h"
#include "frontend/Parser.h"
#include "support/Float32.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <unordered_set>

namespace rigc::frontend {

using ast::Expr;
using ast::Stmt;

namespace {

/// Calls `fn` on every expression node in source order (operands left to
/// right, statements in order; an assignment's value before its target).
/// (Templates, so the callback is called directly, not through std::function.)
template <class Fn> void forEachExpr(Stmt &s, const Fn &fn);

template <class Fn> void forEachExpr(Expr &e, const Fn &fn) {
  fn(e);
  for (ast::ExprPtr &operand : e.operands)
    forEachExpr(*operand, fn);
}

template <class Fn> void forEachExpr(Stmt &s, const Fn &fn) {
  if (s.cond)
    forEachExpr(*s.cond, fn);
  if (s.value)
    forEachExpr(*s.value, fn);
  if (s.then)
    forEachExpr(*s.then, fn);
  if (s.otherwise)
    forEachExpr(*s.otherwise, fn);
  for (ast::StmtPtr &child : s.body)
    forEachExpr(*child, fn);
}

/// Calls `fn` on every statement, in order.
template <class Fn> void forEachStmt(Stmt &s, const Fn &fn) {
  fn(s);
  if (s.then)
    forEachStmt(*s.then, fn);
  if (s.otherwise)
    forEachStmt(*s.otherwise, fn);
  for (ast::StmtPtr &child : s.body)
    forEachStmt(*child, fn);
}

std::string fileStem(const std::string &path) {
  std::string stem = std::filesystem::path(path).stem().string();
  return stem.empty() ? "expr" : stem;
}

/// The default name: the first named output plug, else `fallback`.
std::string defaultName(const ast::Expression &e, const std::string &fallback) {
  for (const std::string &plug : e.outputs)
    if (!plug.empty())
      return ir::sanitizeName(plug);
  return ir::sanitizeName(fallback);
}

/// Internal form only: `.I[n]` / `.O[n]`, no named plugs. Sizes the tables
/// from the highest index used (keeping any larger size already set).
void checkInternalForm(ast::Expression &e, DiagnosticEngine &diag, bool &ok) {
  size_t numInputs = e.inputs.size(), numOutputs = e.outputs.size();
  std::vector<Expr *> timeReads;
  for (ast::StmtPtr &s : e.body) {
    forEachStmt(*s, [&](Stmt &st) {
      if (st.kind != Stmt::Kind::Assign)
        return;
      if (st.target == Stmt::Target::Plug) {
        diag.error(st.targetLoc, "named plug '" + st.targetName + "' in internal expression "
                                 "text: internal text writes outputs as .O[n]", st.targetLength);
        ok = false;
      } else if (st.target == Stmt::Target::Output) {
        numOutputs = std::max<size_t>(numOutputs, st.outputIndex + 1);
      }
    });
    forEachExpr(*s, [&](Expr &ex) {
      if (ex.kind == Expr::Kind::Plug && ex.isTimeKeyword) {
        // `time` / `frame` read the input plug of that name, appended after
        // the .I[n] inputs once the highest index is known (below).
        timeReads.push_back(&ex);
      } else if (ex.kind == Expr::Kind::Plug) {
        diag.error(ex.loc, "named plug '" + ex.name + "' in internal expression text: internal "
                           "text reads inputs as .I[n]", ex.length);
        ok = false;
      } else if (ex.kind == Expr::Kind::Input) {
        numInputs = std::max<size_t>(numInputs, ex.index + 1);
      }
    });
  }
  e.inputs.resize(numInputs);
  for (Expr *ex : timeReads) {
    auto it = std::find(e.inputs.begin() + numInputs, e.inputs.end(), ex->name);
    ex->kind = Expr::Kind::Input;
    ex->index = static_cast<unsigned>(it - e.inputs.begin());
    if (it == e.inputs.end())
      e.inputs.push_back(ex->name);
  }
  e.outputs.resize(numOutputs);
  e.init.resize(numOutputs, 0.0);
}

//===----------------------------------------------------------------------===//
// Raw XML scanning: locating an element's attribute text in the file.
//===----------------------------------------------------------------------===//

struct RawAttribute {
  std::string name;
  size_t valueBegin = 0; ///< offset of the first character inside the quotes
  size_t valueEnd = 0;   ///< offset of the closing quote
};

/// Offsets of every `<expression` start tag, in document order, skipping
/// comments, CDATA, processing instructions and declarations. Valid only for
/// a document tinyxml2 accepted (no raw '<' in text or attribute values).
std::vector<size_t> findExpressionTags(const std::string &text) {
  std::vector<size_t> tags;
  size_t pos = 0;
  auto skipTo = [&](const char *terminator) {
    size_t end = text.find(terminator, pos);
    pos = end == std::string::npos ? text.size() : end + std::strlen(terminator);
  };
  while ((pos = text.find('<', pos)) != std::string::npos) {
    if (text.compare(pos, 4, "<!--") == 0) {
      skipTo("-->");
    } else if (text.compare(pos, 9, "<![CDATA[") == 0) {
      skipTo("]]>");
    } else if (text.compare(pos, 2, "<?") == 0) {
      skipTo("?>");
    } else if (text.compare(pos, 2, "<!") == 0) {
      skipTo(">");
    } else {
      static const std::string kTag = "<expression";
      size_t after = pos + kTag.size();
      if (text.compare(pos, kTag.size(), kTag) == 0 &&
          (after >= text.size() || std::isspace(static_cast<unsigned char>(text[after])) ||
           text[after] == '/' || text[after] == '>'))
        tags.push_back(pos);
      ++pos;
    }
  }
  return tags;
}

/// The attributes of the start tag at `tag`. Returns false if the text does
/// not look like a start tag (the caller then falls back to tinyxml2's values).
bool scanAttributes(const std::string &text, size_t tag, std::vector<RawAttribute> &out) {
  size_t pos = tag + 1;
  while (pos < text.size() && !std::isspace(static_cast<unsigned char>(text[pos])) &&
         text[pos] != '/' && text[pos] != '>')
    ++pos;
  for (;;) {
    while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos])))
      ++pos;
    if (pos >= text.size())
      return false;
    if (text[pos] == '/' || text[pos] == '>')
      return true;
    RawAttribute attr;
    size_t nameBegin = pos;
    while (pos < text.size() && text[pos] != '=' &&
           !std::isspace(static_cast<unsigned char>(text[pos])))
      ++pos;
    attr.name = text.substr(nameBegin, pos - nameBegin);
    while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos])))
      ++pos;
    if (pos >= text.size() || text[pos] != '=')
      return false;
    ++pos;
    while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos])))
      ++pos;
    if (pos >= text.size() || (text[pos] != '"' && text[pos] != '\''))
      return false;
    char quote = text[pos++];
    attr.valueBegin = pos;
    size_t end = text.find(quote, pos);
    if (end == std::string::npos)
      return false;
    attr.valueEnd = end;
    pos = end + 1;
    out.push_back(std::move(attr));
  }
}

void appendUtf8(std::string &out, unsigned long cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | ((cp >> 18) & 0x07));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

/// Decodes XML character references in raw[begin, end), recording for each
/// decoded byte the file offset of the character or reference it came from.
void decodeAttribute(const std::string &raw, size_t begin, size_t end, std::string &decoded,
                     std::vector<size_t> &offsets) {
  static const struct {
    const char *name;
    char ch;
  } kNamed[] = {{"lt", '<'}, {"gt", '>'}, {"amp", '&'}, {"quot", '"'}, {"apos", '\''}};
  decoded.reserve(decoded.size() + (end - begin));
  offsets.reserve(offsets.size() + (end - begin) + 1);
  size_t pos = begin;
  while (pos < end) {
    size_t start = pos;
    if (raw[pos] == '&') {
      size_t semi = raw.find(';', pos);
      if (semi != std::string::npos && semi < end && semi - pos <= 10) {
        std::string ref = raw.substr(pos + 1, semi - pos - 1);
        bool known = false;
        if (ref.size() > 1 && ref[0] == '#') {
          bool hex = ref[1] == 'x' || ref[1] == 'X';
          char *stop = nullptr;
          std::string digits = ref.substr(hex ? 2 : 1);
          unsigned long cp = std::strtoul(digits.c_str(), &stop, hex ? 16 : 10);
          if (!digits.empty() && *stop == '\0' && cp <= 0x10FFFF) {
            size_t before = decoded.size();
            appendUtf8(decoded, cp);
            offsets.insert(offsets.end(), decoded.size() - before, start);
            known = true;
          }
        } else {
          for (const auto &n : kNamed) {
            if (ref == n.name) {
              decoded += n.ch;
              offsets.push_back(start);
              known = true;
            }
          }
        }
        if (known) {
          pos = semi + 1;
          continue;
        }
      }
    }
    decoded += raw[pos];
    offsets.push_back(pos++);
  }
  offsets.push_back(end);
}

/// Parses `init`: space-separated numbers, one per output.
bool parseInit(const char *text, SourceLoc loc, DiagnosticEngine &diag,
               std::vector<double> &values) {
  std::string s(text);
  size_t pos = 0;
  while (pos < s.size()) {
    while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos])))
      ++pos;
    size_t begin = pos;
    while (pos < s.size() && !std::isspace(static_cast<unsigned char>(s[pos])))
      ++pos;
    if (begin == pos)
      break;
    std::string word = s.substr(begin, pos - begin);
    char *stop = nullptr;
    double v = std::strtod(word.c_str(), &stop);
    if (*stop != '\0') {
      diag.error(loc, "invalid number '" + word + "' in the 'init' attribute");
      return false;
    }
    // strtod also reads "inf", "nan" and 1e39, which a float32 output
    // cannot start at: the engine would see infinity or NaN.
    if (!fitsFloat32(v)) {
      diag.error(loc, "init value '" + word + "' is not a finite float32 number (at most "
                      "3.4028235e38 in magnitude)");
      return false;
    }
    values.push_back(v);
  }
  return true;
}

/// `i12` -> ('i', 12). False for any other attribute name.
bool plugAttribute(const char *name, char &kind, unsigned &index) {
  if ((name[0] != 'i' && name[0] != 'o') || !std::isdigit(static_cast<unsigned char>(name[1])))
    return false;
  for (const char *p = name + 1; *p; ++p)
    if (!std::isdigit(static_cast<unsigned char>(*p)))
      return false;
  if (std::strlen(name + 1) > 6)
    return false;
  kind = name[0];
  index = static_cast<unsigned>(std::strtoul(name + 1, nullptr, 10));
  return true;
}

SourceLoc elementLoc(const SourceManager &sm, uint32_t fileId, int line) {
  std::string_view text = sm.lineText(fileId, static_cast<uint32_t>(line));
  size_t column = 0;
  while (column < text.size() && std::isspace(static_cast<unsigned char>(text[column])))
    ++column;
  return SourceLoc{fileId, static_cast<uint32_t>(line), static_cast<uint32_t>(column + 1)};
}


/// One <expression> element: its ixp parsed with locations in the XML file,
/// its plug tables from i<n> / o<n>, its init values and its name.
bool readXmlExpression(const tinyxml2::XMLElement *el, SourceLoc elLoc,
                       const std::vector<RawAttribute> *rawAttrs, uint32_t fileId,
                       const SourceManager &sm, DiagnosticEngine &diag, const std::string &stem,
                       ir::UniqueNames &takenNames,
                       std::vector<ast::Expression> &out) {
  const std::string &text = sm.text(fileId);
  const char *ixp = el->Attribute("ixp");
  if (!ixp) {
    diag.error(elLoc, "<expression> element has no 'ixp' attribute (the expression text)",
               static_cast<unsigned>(std::strlen("<expression")));
    return false;
  }
  ast::Expression e;
  e.fileId = fileId;
  e.loc = elLoc;
  TextSource src;
  src.fileId = fileId;
  const RawAttribute *rawIxp = nullptr;
  if (rawAttrs)
    for (const RawAttribute &a : *rawAttrs)
      if (a.name == "ixp")
        rawIxp = &a;
  if (rawIxp) {
    decodeAttribute(text, rawIxp->valueBegin, rawIxp->valueEnd, e.text, src.rawOffsets);
    e.loc = sm.locForOffset(fileId, rawIxp->valueBegin);
  } else {
    // The raw attribute could not be located: point every token at the element.
    e.text = ixp;
    size_t elementOffset = 0;
    for (uint32_t line = 1; line < elLoc.line && elementOffset < text.size(); ++elementOffset)
      if (text[elementOffset] == '\n')
        ++line;
    src.rawOffsets.assign(e.text.size() + 1, elementOffset + elLoc.column - 1);
  }
  src.text = e.text;
  bool ok = parseStatements(src, sm, diag, e.body);

  // Plug tables from the i<n> / o<n> attributes.
  std::vector<char> namedInputs, namedOutputs; // [index]: has an i<n> / o<n> attribute
  auto named = [](const std::vector<char> &flags, unsigned index) {
    return index < flags.size() && flags[index];
  };
  for (const tinyxml2::XMLAttribute *a = el->FirstAttribute(); a; a = a->Next()) {
    char kind;
    unsigned index;
    if (!plugAttribute(a->Name(), kind, index))
      continue;
    if (index > kMaxPlugIndex) {
      diag.error(elLoc, std::string("attribute '") + a->Name() + "' has an index larger than " +
                            std::to_string(kMaxPlugIndex));
      ok = false;
      continue;
    }
    std::vector<std::string> &table = kind == 'i' ? e.inputs : e.outputs;
    if (table.size() <= index)
      table.resize(index + 1);
    table[index] = a->Value();
    std::vector<char> &flags = kind == 'i' ? namedInputs : namedOutputs;
    if (flags.size() <= index)
      flags.resize(index + 1, 0);
    flags[index] = 1;
  }
  for (ast::StmtPtr &s : e.body) {
    forEachExpr(*s, [&](Expr &ex) {
      if (ex.kind == Expr::Kind::Input && !named(namedInputs, ex.index)) {
        diag.error(ex.loc, "'.I[" + std::to_string(ex.index) + "]' has no plug: the <expression> "
                           "element has no 'i" + std::to_string(ex.index) + "' attribute",
                   ex.length);
        ok = false;
      }
    });
    forEachStmt(*s, [&](Stmt &st) {
      if (st.kind == Stmt::Kind::Assign && st.target == Stmt::Target::Output &&
          !named(namedOutputs, st.outputIndex)) {
        diag.error(st.targetLoc, "'.O[" + std::to_string(st.outputIndex) + "]' has no plug: the "
                                 "<expression> element has no 'o" +
                                     std::to_string(st.outputIndex) + "' attribute",
                   st.targetLength);
        ok = false;
      }
    });
  }
  checkInternalForm(e, diag, ok);

  if (const char *init = el->Attribute("init")) {
    std::vector<double> values;
    SourceLoc initLoc = elLoc; // the attribute's value where the raw scan found it
    if (rawAttrs)
      for (const RawAttribute &a : *rawAttrs)
        if (a.name == "init")
          initLoc = sm.locForOffset(fileId, a.valueBegin);
    if (!parseInit(init, initLoc, diag, values)) {
      ok = false;
    } else {
      if (values.size() > e.outputs.size())
        diag.warning(elLoc, "'init' has " + std::to_string(values.size()) + " values but the "
                            "expression has " + std::to_string(e.outputs.size()) +
                            " output(s); the extra values are ignored");
      values.resize(e.outputs.size(), 0.0);
      e.init = std::move(values);
    }
  }
  const char *id = el->Attribute("id");
  e.name = takenNames.make(id && *id ? ir::sanitizeName(id) : defaultName(e, stem));
  out.push_back(std::move(e));
  return ok;
}

} // namespace

bool parseInternal(uint32_t fileId, SourceManager &sm, DiagnosticEngine &diag,
                   ast::Expression &out) {
  TextSource src;
  src.fileId = fileId;
  src.text = sm.text(fileId);
  out.fileId = fileId;
  out.text = sm.text(fileId);
  out.loc = SourceLoc{fileId, 1, 1};
  bool ok = parseStatements(src, sm, diag, out.body);
  checkInternalForm(out, diag, ok);
  return ok;
}

bool readXmlBuffer(uint32_t fileId, SourceManager &sm, DiagnosticEngine &diag,
                   std::vector<ast::Expression> &out) {
  const std::string &text = sm.text(fileId);
  tinyxml2::XMLDocument doc(true, tinyxml2::PRESERVE_WHITESPACE);
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    int line = std::max(1, doc.ErrorLineNum());
    std::string detail = doc.ErrorStr() ? doc.ErrorStr() : "";
    // tinyxml2 prefixes "Error=NAME ErrorID=N (0xN) Line number=L: "; keep the rest.
    size_t colon = detail.find(": ");
    std::string what = colon == std::string::npos ? "" : detail.substr(colon + 2);
    diag.error(elementLoc(sm, fileId, line),
               std::string("malformed XML: ") + doc.ErrorName() + (what.empty() ? "" : " (" + what + ")"));
    return false;
  }
  std::vector<size_t> rawTags = findExpressionTags(text);
  size_t nextRawTag = 0;
  ir::UniqueNames takenNames;
  std::string stem = fileStem(sm.name(fileId));
  bool ok = true;
  unsigned found = 0;
  size_t fileNodes = 0;

  // Pre-order walk of every element, without recursion.
  const tinyxml2::XMLElement *el = doc.RootElement();
  while (el) {
    if (std::string_view(el->Name()) == "expression") {
      ++found;
      SourceLoc elLoc = elementLoc(sm, fileId, el->GetLineNum());
      // The matching raw start tag: the next one on the element's line.
      std::vector<RawAttribute> rawAttrs;
      bool haveRaw = false;
      while (nextRawTag < rawTags.size() &&
             sm.locForOffset(fileId, rawTags[nextRawTag]).line < static_cast<uint32_t>(el->GetLineNum()))
        ++nextRawTag;
      if (nextRawTag < rawTags.size() &&
          sm.locForOffset(fileId, rawTags[nextRawTag]).line == static_cast<uint32_t>(el->GetLineNum())) {
        elLoc = sm.locForOffset(fileId, rawTags[nextRawTag]);
        haveRaw = scanAttributes(text, rawTags[nextRawTag], rawAttrs);
        ++nextRawTag;
      }
      size_t before = out.size();
      ok &= readXmlExpression(el, elLoc, haveRaw ? &rawAttrs : nullptr, fileId, sm, diag,
                              stem, takenNames, out);
      // The file's trees together are bounded too, not only each one.
      if (out.size() > before)
        fileNodes += ast::countNodes(out.back());
      if (fileNodes > kMaxFileNodes) {
        diag.error(elLoc, tooManyNodesMessage());
        return false;
      }
    }
    // Next element in document order.
    if (const tinyxml2::XMLElement *child = el->FirstChildElement()) {
      el = child;
      continue;
    }
    while (el && !el->NextSiblingElement())
      el = el->Parent() ? el->Parent()->ToElement() : nullptr;
    if (el)
      el = el->NextSiblingElement();
  }
  if (found == 0) {
    diag.errorInFile(sm.name(fileId), "no <expression> elements found");
    return false;
  }
  return ok;
}

bool readExprBuffer(uint32_t fileId, const std::string &name, SourceManager &sm,
                    DiagnosticEngine &diag, std::vector<ast::Expression> &out) {
  ast::Expression e;
  e.fileId = fileId;
  e.text = sm.text(fileId);
  e.loc = SourceLoc{fileId, 1, 1};
  TextSource src;
  src.fileId = fileId;
  src.text = sm.text(fileId);
  bool ok = parseStatements(src, sm, diag, e.body);

  // Outputs: every assigned plug, numbered by first assignment.
  std::map<std::string, unsigned> outputIndex, inputIndex;
  for (ast::StmtPtr &s : e.body) {
    forEachStmt(*s, [&](Stmt &st) {
      if (st.kind != Stmt::Kind::Assign)
        return;
      if (st.target == Stmt::Target::Output) {
        diag.error(st.targetLoc, "internal reference '.O[" + std::to_string(st.outputIndex) +
                                     "]' in Expression Editor text; write the plug name "
                                     "(Node.attribute)", st.targetLength);
        ok = false;
        return;
      }
      if (st.target != Stmt::Target::Plug)
        return;
      auto [it, inserted] = outputIndex.emplace(st.targetName, e.outputs.size());
      if (inserted)
        e.outputs.push_back(st.targetName);
      st.target = Stmt::Target::Output;
      st.outputIndex = it->second;
    });
  }
  // Inputs: every other plug, numbered by first read. Reading an assigned
  // plug becomes an output read, which lowering rejects with the plug's name.
  for (ast::StmtPtr &s : e.body) {
    forEachExpr(*s, [&](Expr &ex) {
      if (ex.kind == Expr::Kind::Input || (ex.kind == Expr::Kind::Output && ex.name.empty())) {
        diag.error(ex.loc, std::string("internal reference '") +
                               (ex.kind == Expr::Kind::Input ? ".I[" : ".O[") +
                               std::to_string(ex.index) + "]' in Expression Editor text; write "
                               "the plug name (Node.attribute)", ex.length);
        ok = false;
        return;
      }
      if (ex.kind != Expr::Kind::Plug)
        return;
      if (auto out = outputIndex.find(ex.name); out != outputIndex.end()) {
        ex.kind = Expr::Kind::Output;
        ex.index = out->second;
        return;
      }
      auto [it, inserted] = inputIndex.emplace(ex.name, e.inputs.size());
      if (inserted)
        e.inputs.push_back(ex.name);
      ex.kind = Expr::Kind::Input;
      ex.index = it->second;
    });
  }
  e.init.assign(e.outputs.size(), 0.0);
  if (ok && e.outputs.empty()) {
    diag.errorInFile(sm.name(fileId), "the expression assigns no attribute (write "
                                      "Node.attribute = value;)");
    ok = false;
  }
  e.name = defaultName(e, name);
  out.push_back(std::move(e));
  return ok;
}

bool readFile(const std::string &path, SourceManager &sm, DiagnosticEngine &diag,
              std::vector<ast::Expression> &out) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char &c : ext)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".xml" && ext != ".expr" && ext != ".ma") {
    diag.errorInFile(path, "unsupported input type '" + ext + "': expected .xml (expression "
                           "export), .expr (Expression Editor text) or .ma (Maya ASCII scene)");
    return false;
  }
  std::string error;
  uint32_t fileId = sm.addFile(path, error);
  if (fileId == 0) {
    diag.errorInFile(path, error);
    return false;
  }
  if (ext == ".xml")
    return readXmlBuffer(fileId, sm, diag, out);
  if (ext == ".ma")
    return readMayaAsciiBuffer(fileId, sm, diag, out);
  return readExprBuffer(fileId, fileStem(path), sm, diag, out);
}

} // namespace rigc::frontend
