//===- DotEmitter.cpp - Graphviz drawings of a rig --------------------------===//
#include "backend/DotEmitter.h"

#include "backend/CppEmitter.h"
#include "backend/SlideForm.h"
#include "ir/Printer.h"
#include "ir/Rig.h"
#include "ir/Verifier.h"

#include <cstring>
#include <map>
#include <ostream>
#include <sstream>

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

void writeTree(const ir::Function &f, unsigned output, const std::vector<TreeNode> &nodes,
               const std::string &prefix, std::ostream &os) {
  std::vector<float> constants = treeConstants(f, nodes);
  os << "  subgraph cluster_" << prefix << " {\n"
     << "    label=" << quoted("@" + f.name + " .o[" + std::to_string(output) + "]") << ";\n"
     << "    " << prefix << "out [shape=house, label=" << quoted(outputPlugName(f, output))
     << "];\n";
  for (size_t k = 0; k < nodes.size(); ++k) {
    const ir::Instr &in = f.body[nodes[k].value];
    os << "    " << prefix << "n" << k << " [";
    if (in.op == ir::Op::Input) {
      os << "shape=box, label="
         << quoted(inputPlugName(f, in.index) + "\n.i[" + std::to_string(in.index) + "]");
    } else if (in.op == ir::Op::Const) {
      size_t c = 0;
      while (std::memcmp(&constants[c], &in.imm, sizeof(float)) != 0)
        ++c;
      os << "shape=plaintext, label="
         << quoted(ir::formatFloat(in.imm) + "\n.c[" + std::to_string(c) + "]");
    } else {
      os << "shape=ellipse, label=" << quoted(ir::mnemonic(in.op));
    }
    os << "];\n";
  }
  os << "    " << prefix << "out -> " << prefix << "n0;\n";
  for (size_t k = 1; k < nodes.size(); ++k)
    os << "    " << prefix << "n" << nodes[k].parent << " -> " << prefix << "n" << k << ";\n";
  os << "  }\n";
}

void writeDependencies(const ir::Module &m, const std::vector<size_t> &order, std::ostream &os) {
  std::vector<std::string> plugs = rigPlugNames(m);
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
      os << "    p" << plugIndex[inputPlugName(f, i)] << " -> " << node << " [label="
         << quoted(".i[" + std::to_string(i) + "]") << "];\n";
    for (unsigned o = 0; o < f.outputs.size(); ++o)
      os << "    " << node << " -> p" << plugIndex[outputPlugName(f, o)] << " [label="
         << quoted(".o[" + std::to_string(o) + "]") << "];\n";
  }
  os << "  }\n";
}

} // namespace

bool emitDot(const ir::Module &m, std::ostream &os, DiagnosticEngine &diag,
             const DotOptions &options) {
  bool ok = true;
  for (const ir::Function &f : m.functions) {
    std::string error;
    if (!ir::verify(f, error)) {
      diag.error(f.loc, "cannot emit Graphviz: " + error);
      ok = false;
    }
  }
  std::vector<size_t> order;
  if (!ok || !ir::orderByDependency(m, order, diag))
    return false;

  // Built in memory, so an error in a later tree leaves the stream untouched.
  std::ostringstream body;
  if (options.trees) {
    unsigned tree = 0;
    for (size_t index : order) {
      const ir::Function &f = m.functions[index];
      for (unsigned o = 0; o < f.outputs.size(); ++o, ++tree) {
        std::vector<TreeNode> nodes;
        std::string error;
        if (!unfoldOutputTree(f, o, nodes, error)) {
          diag.error(f.loc, "cannot draw output " + std::to_string(o) + " of '@" + f.name +
                                "': " + error);
          ok = false;
          continue;
        }
        writeTree(f, o, nodes, "t" + std::to_string(tree), body);
      }
    }
  }
  if (!ok)
    return false;
  if (options.dependencies)
    writeDependencies(m, order, body);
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
