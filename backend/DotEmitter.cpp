//===- DotEmitter.cpp - Graphviz drawings of a rig --------------------------===//
#include "backend/DotEmitter.h"

#include "ir/Printer.h"
#include "ir/Rig.h"

#include <bit>
#include <map>
#include <ostream>
#include <sstream>
#include <unordered_map>

namespace rigc::backend {

namespace {

/// A double-quoted DOT string: quotes and backslashes escaped (so a plug name
/// cannot form a \l or \N escape), line breaks as \n, other control
/// characters as spaces.
std::string quoted(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out + "\"";
}

/// The values the outputs of `f` reach, each once, in the order a prefix
/// walk (output 0's tree, operator before operands, operands left to right,
/// then output 1's, ...) first meets them, and the operand edges in the order
/// that walk follows them: an edge to a value met before points at its one
/// node instead of a copy. For one output with no shared value this is the
/// unfolded prefix walk the slides draw; shared values keep it linear in the
/// function, where unfolding doubles with every `if` on one local.
struct DrawnFunction {
  std::vector<ir::ValueId> nodes;              ///< node k draws value nodes[k]
  std::vector<std::pair<size_t, size_t>> edges; ///< (user node, operand node)
  std::vector<size_t> outputNode;              ///< the node of output k's value
};

DrawnFunction drawnFunction(const ir::Function &f) {
  DrawnFunction d;
  std::unordered_map<ir::ValueId, size_t> nodeOf;
  struct Visit {
    ir::ValueId value;
    size_t user; ///< the node whose operand this is; ~0 for an output
  };
  std::vector<Visit> pending;
  for (const ir::OutputDecl &o : f.outputs) {
    pending.push_back({o.value, ~size_t(0)});
    while (!pending.empty()) {
      Visit v = pending.back();
      pending.pop_back();
      auto [it, first] = nodeOf.emplace(v.value, d.nodes.size());
      if (first)
        d.nodes.push_back(v.value);
      if (v.user != ~size_t(0))
        d.edges.push_back({v.user, it->second});
      if (!first)
        continue;
      const ir::Operands &operands = f.body[v.value].operands;
      for (size_t k = operands.size(); k-- > 0;) // reversed: the first operand is visited first
        pending.push_back({operands[k], it->second});
    }
    d.outputNode.push_back(nodeOf.at(o.value));
  }
  return d;
}

void writeFunction(const ir::Function &f, const std::string &prefix, std::ostream &os) {
  DrawnFunction d = drawnFunction(f);
  // `.c[k]` numbers constants by first appearance, deduplicated by bits, as
  // the bytecode's constant table does for output 0 (the unfolded walk meets
  // no constant for the first time inside a repeated subtree, so the order is
  // the same; later outputs continue the numbering).
  std::unordered_map<uint32_t, size_t> constantIndex;
  os << "  subgraph cluster_" << prefix << " {\n"
     << "    label=" << quoted("@" + f.name) << ";\n";
  for (unsigned o = 0; o < f.outputs.size(); ++o)
    os << "    " << prefix << "out" << o << " [shape=house, label="
       << quoted(ir::outputPlugName(f, o) + "\n.o[" + std::to_string(o) + "]") << "];\n";
  for (size_t k = 0; k < d.nodes.size(); ++k) {
    const ir::Instr &in = f.body[d.nodes[k]];
    os << "    " << prefix << "n" << k << " [";
    if (in.op == ir::Op::Input) {
      os << "shape=box, label="
         << quoted(ir::inputPlugName(f, in.index) + "\n.i[" + std::to_string(in.index) + "]");
    } else if (in.op == ir::Op::Const) {
      size_t c = constantIndex.emplace(std::bit_cast<uint32_t>(in.imm), constantIndex.size())
                     .first->second;
      os << "shape=plaintext, label="
         << quoted(ir::formatFloat(in.imm) + "\n.c[" + std::to_string(c) + "]");
    } else {
      os << "shape=ellipse, label=" << quoted(ir::mnemonic(in.op));
    }
    os << "];\n";
  }
  for (unsigned o = 0; o < f.outputs.size(); ++o)
    os << "    " << prefix << "out" << o << " -> " << prefix << "n" << d.outputNode[o] << ";\n";
  for (const auto &[user, operand] : d.edges)
    os << "    " << prefix << "n" << user << " -> " << prefix << "n" << operand << ";\n";
  os << "  }\n";
}

void writeDependencies(const ir::Module &m, const std::vector<size_t> &order, std::ostream &os) {
  std::vector<std::string> plugs = ir::rigPlugNames(m);
  std::map<std::string, size_t> plugIndex;
  for (size_t i = 0; i < plugs.size(); ++i)
    plugIndex[plugs[i]] = i;
  os << "  subgraph cluster_dependencies {\n"
     << "    label=\"dependencies\";\n";
  for (size_t i = 0; i < plugs.size(); ++i)
    os << "    p" << i << " [shape=ellipse, label=" << quoted(plugs[i]) << "];\n";
  for (size_t rank = 0; rank < order.size(); ++rank) {
    const ir::Function &f = m.functions[order[rank]];
    std::string node = "x" + std::to_string(order[rank]);
    os << "    " << node << " [shape=box, style=filled, fillcolor=lightgrey, label="
       << quoted("#" + std::to_string(rank + 1) + " @" + f.name) << "];\n";
    for (unsigned i = 0; i < f.inputs.size(); ++i)
      os << "    p" << plugIndex[ir::inputPlugName(f, i)] << " -> " << node << " [label="
         << quoted(".i[" + std::to_string(i) + "]") << "];\n";
    for (unsigned o = 0; o < f.outputs.size(); ++o)
      os << "    " << node << " -> p" << plugIndex[ir::outputPlugName(f, o)] << " [label="
         << quoted(".o[" + std::to_string(o) + "]") << "];\n";
  }
  os << "  }\n";
}

} // namespace

bool emitDot(const ir::Module &m, std::ostream &os, DiagnosticEngine &diag,
             const DotOptions &options) {
  const auto order = ir::emissionOrder(m, "Graphviz", options.order, diag);
  if (!order)
    return false;
  bool ok = true;

  // Built in memory, so an error in a later tree leaves the stream untouched.
  std::ostringstream body;
  if (options.trees) {
    unsigned drawn = 0; // clusters are numbered in dependency order
    for (size_t index : *order) {
      const ir::Function &f = m.functions[index];
      for (unsigned o = 0; o < f.outputs.size(); ++o) {
        ir::ValueId root = f.outputs[o].value;
        if (root == ir::kNoValue || root >= f.body.size()) {
          diag.error(f.loc, "cannot draw output " + std::to_string(o) + " of '@" + f.name +
                                "': it has no value");
          ok = false;
        }
      }
      if (ok && !f.outputs.empty())
        writeFunction(f, "t" + std::to_string(drawn++), body);
    }
  }
  if (!ok)
    return false;
  if (options.dependencies)
    writeDependencies(m, *order, body);
  os << "digraph " << quoted(options.graphName) << " {\n"
     << "  ordering=out;\n"
     << "  node [fontname=\"Helvetica\"];\n"
     << "  edge [fontname=\"Helvetica\", fontsize=10];\n"
     << body.str() << "}\n";
  return true;
}

bool emitDotTrees(const ir::Module &m, std::ostream &os, DiagnosticEngine &diag,
                  const std::string &graphName) {
  return emitDot(m, os, diag, DotOptions{true, false, graphName});
}

bool emitDotDependencies(const ir::Module &m, std::ostream &os, DiagnosticEngine &diag,
                         const std::string &graphName) {
  return emitDot(m, os, diag, DotOptions{false, true, graphName});
}

} // namespace rigc::backend
