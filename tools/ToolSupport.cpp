#include "tools/ToolSupport.h"

#include "frontend/Frontend.h"
#include "ir/Printer.h"
#include "ir/Verifier.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

namespace rigc::tools {

bool loadExpressionFiles(const std::vector<std::string> &paths, SourceManager &sm,
                         DiagnosticEngine &diag, ir::Module &module) {
  // One file at a time: its trees are lowered (and freed) before the next
  // file is read, so only one file's AST is ever in memory with the IR.
  // After a read error nothing more is lowered, but every file is still
  // read, so one run reports every file's errors.
  bool readOk = true, ok = true;
  ir::UniqueNames used;
  for (const std::string &path : paths) {
    std::vector<ast::Expression> expressions;
    readOk &= frontend::readFile(path, sm, diag, expressions) && diag.errorCount() == 0;
    if (!readOk)
      continue;
    for (ast::Expression &e : expressions) {
      ir::Function f;
      if (!frontend::lowerToIR(std::move(e), diag, f)) {
        ok = false;
        continue;
      }
      // Names must be unique across files too: the IR and every emitter key on them.
      f.name = used.make(f.name.empty() ? std::string("expr") : f.name);
      module.functions.push_back(std::move(f));
    }
  }
  if (!readOk || !ok || diag.errorCount() != 0)
    return false;
  return ir::verify(module, diag);
}

bool writeOutput(const std::string &path, const std::string &data, DiagnosticEngine &diag) {
  if (path.empty() || path == "-") {
    std::cout << data;
    std::cout.flush();
    return static_cast<bool>(std::cout);
  }
  std::string tmp = path + ".tmp-rigc";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      diag.errorInFile(path, "cannot open output file for writing");
      return false;
    }
    out.write(data.data(), static_cast<std::streamsize>(data.size()));
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      diag.errorInFile(path, "cannot write output file");
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    diag.errorInFile(path, "cannot write output file: " + ec.message());
    return false;
  }
  return true;
}

bool readInputValues(const std::string &path, SourceManager &sm, DiagnosticEngine &diag,
                     std::map<std::string, float> &values) {
  std::string error;
  uint32_t id = sm.addFile(path, error);
  if (id == 0) {
    diag.errorInFile(path, error);
    return false;
  }
  const std::string &text = sm.text(id);
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error &e) {
    // e.byte is 1-based and points just past the offending character.
    size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    std::string msg = e.what();
    if (auto pos = msg.find("syntax error"); pos != std::string::npos)
      msg = msg.substr(pos);
    diag.error(sm.locForOffset(id, offset), "invalid JSON: " + msg);
    return false;
  } catch (const nlohmann::json::out_of_range &e) {
    // A number too large for a double ("1e999"): nlohmann names the token but gives no
    // offset; point at the token (it used to terminate rigc: uncaught).
    std::string msg = e.what();
    size_t open = msg.find('\''), close = msg.rfind('\'');
    std::string token = open < close ? msg.substr(open + 1, close - open - 1) : "";
    size_t offset = token.empty() ? std::string::npos : text.find(token);
    diag.error(sm.locForOffset(id, offset == std::string::npos ? 0 : offset),
               "invalid JSON: number '" + token + "' is out of range",
               static_cast<unsigned>(token.size()));
    return false;
  }
  if (!doc.is_object()) {
    diag.error(sm.locForOffset(id, text.find_first_not_of(" \t\r\n\xEF\xBB\xBF")),
               "expected a JSON object mapping plug names to numbers");
    return false;
  }
  bool ok = true;
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    if (!it.value().is_number()) {
      // nlohmann keeps no positions; find the key's first occurrence instead.
      size_t at = text.find("\"" + it.key() + "\"");
      SourceLoc loc = at == std::string::npos ? SourceLoc{id, 0, 0} : sm.locForOffset(id, at);
      diag.error(loc, "value of '" + it.key() + "' must be a number, not " +
                          std::string(it.value().type_name()),
                 static_cast<unsigned>(it.key().size() + 2));
      ok = false;
      continue;
    }
    values[it.key()] = it.value().get<float>();
  }
  return ok;
}

std::string formatOutputValues(const std::map<std::string, float> &values) {
  std::ostringstream os;
  os << "{";
  bool first = true;
  for (const auto &[plug, value] : values) {
    os << (first ? "\n" : ",\n") << "  " << nlohmann::json(plug).dump() << ": ";
    // JSON has no NaN or infinity; null says "no number" without lying.
    if (std::isfinite(value))
      os << ir::formatFloat(value);
    else
      os << "null";
    first = false;
  }
  os << (first ? "}\n" : "\n}\n");
  return os.str();
}

} // namespace rigc::tools
