//===- JsonEmitter.cpp - the talk's "Example Output" slide as data ----------===//
#include "backend/JsonEmitter.h"

#include "backend/Bytecode.h"
#include "backend/SlideForm.h"
#include "ir/Printer.h"
#include "ir/Rig.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <ostream>

namespace rigc::backend {

namespace {

using Json = nlohmann::ordered_json;

/// The float32 as the double whose shortest spelling is the float's shortest
/// spelling, so the JSON text reads "0.05" rather than "0.05000000074505806".
Json floatValue(float v) {
  if (!std::isfinite(v))
    return ir::formatFloat(v);
  return std::stod(ir::formatFloat(v));
}

/// Pretty-prints like json::dump(indent), except that an array of scalars
/// stays on one line (`"bytecode": [4, 35, 16]`), as the slide writes it and
/// so FileCheck can match a whole array.
void write(const Json &value, int indent, int depth, std::ostream &os) {
  auto scalar = [](const Json &v) { return v.dump(-1, ' ', false, Json::error_handler_t::replace); };
  if (indent < 0 || !value.is_structured() || value.empty()) {
    os << scalar(value);
    return;
  }
  std::string inner(static_cast<size_t>(indent) * (depth + 1), ' ');
  std::string outer(static_cast<size_t>(indent) * depth, ' ');
  if (value.is_array()) {
    bool flat = std::none_of(value.begin(), value.end(),
                             [](const Json &v) { return v.is_structured(); });
    if (flat) {
      os << "[";
      for (size_t k = 0; k < value.size(); ++k)
        os << (k ? ", " : "") << scalar(value[k]);
      os << "]";
      return;
    }
    os << "[\n";
    for (size_t k = 0; k < value.size(); ++k) {
      os << inner;
      write(value[k], indent, depth + 1, os);
      os << (k + 1 < value.size() ? ",\n" : "\n");
    }
    os << outer << "]";
    return;
  }
  os << "{\n";
  size_t k = 0;
  for (auto it = value.begin(); it != value.end(); ++it, ++k) {
    os << inner << scalar(Json(it.key())) << ": ";
    write(it.value(), indent, depth + 1, os);
    os << (k + 1 < value.size() ? ",\n" : "\n");
  }
  os << outer << "}";
}

} // namespace

bool emitJson(const ir::Module &m, std::ostream &os, DiagnosticEngine &diag,
              const JsonOptions &options) {
  const auto order = ir::emissionOrder(m, "JSON", options.order, diag);
  if (!order)
    return false;
  bool ok = true;

  Json expressions = Json::array();
  size_t instructions = 0, constants = 0, bytes = 0, maxCodeLength = 0;
  for (size_t index : *order) {
    const ir::Function &f = m.functions[index];
    FunctionEncoder encoder(f, InputNumbering::Function);
    for (unsigned o = 0; o < f.outputs.size(); ++o) {
      std::vector<TreeNode> nodes;
      EncodedExpression encoded;
      std::string error;
      // Encoded first: a tree that fits the bytecode is small enough to unfold.
      if (!encoder.encode(o, encoded, error) || !unfoldOutputTree(f, o, nodes, error)) {
        diag.error(f.loc, "cannot emit JSON for output " + std::to_string(o) + " of '@" + f.name +
                              "': " + error);
        ok = false;
        continue;
      }
      std::vector<float> table = treeConstants(f, nodes);
      // "compiled" numbers constants by the slide walk, "bytecode" by the
      // encoder's: they must be one table for the record to read right.
      if (table.size() != encoded.constants.size() ||
          !std::equal(table.begin(), table.end(), encoded.constants.begin(),
                      [](float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; })) {
        diag.error(f.loc, "internal error: the constant tables of the slide form and the bytecode of '@" +
                              f.name + "' differ");
        ok = false;
        continue;
      }
      size_t operations = std::count_if(nodes.begin(), nodes.end(), [&](const TreeNode &n) {
        ir::Op op = f.body[n.value].op;
        return op != ir::Op::Const && op != ir::Op::Input;
      });
      Json record;
      record["expression"] = f.name;
      record["outputIndex"] = o;
      // The text once per expression, in its first record: repeated in every
      // output's record it made the JSON of n outputs n times the source.
      if (o == 0)
        record["source"] = f.source;
      record["output"] = f.outputs[o].plug;
      Json inputs = Json::array();
      for (const ir::InputDecl &in : f.inputs)
        inputs.push_back(in.plug);
      record["inputs"] = inputs;
      record["init"] = floatValue(f.outputs[o].init);
      Json constantList = Json::array();
      for (float c : table)
        constantList.push_back(floatValue(c));
      record["constants"] = constantList;
      record["compiled"] = slideForm(f, nodes, ConstantSpelling::Table);
      record["instructions"] = operations;
      record["bytecode"] = encoded.code;
      expressions.push_back(std::move(record));
      instructions += operations;
      constants += table.size();
      bytes += encoded.code.size();
      maxCodeLength = std::max(maxCodeLength, encoded.code.size());
    }
  }
  if (!ok)
    return false;
  Json totals;
  totals["expressions"] = expressions.size();
  totals["instructions"] = instructions;
  totals["constants"] = constants;
  totals["bytes"] = bytes;
  totals["averageCodeLength"] =
      expressions.empty() ? 0.0 : static_cast<double>(bytes) / static_cast<double>(expressions.size());
  totals["maxCodeLength"] = maxCodeLength;
  Json rig;
  rig["expressions"] = std::move(expressions);
  rig["totals"] = std::move(totals);
  // Invalid UTF-8 in a plug or source is replaced rather than thrown on.
  write(rig, options.indent, 0, os);
  os << "\n";
  return true;
}

} // namespace rigc::backend
