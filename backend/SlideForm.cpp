//===- SlideForm.cpp - output trees in the seed talk's slide notation -------===//
//
// Validation and sizing run over the DAG (each value once, memoized), so a
// malformed or exponentially shared function is refused before any unfolding
// allocates; only then is the tree unfolded with an explicit stack. Constants
// are numbered through a hash of their bits, so a tree with many distinct
// constants costs no scan of the table per node.
//
//===----------------------------------------------------------------------===//
#include "backend/SlideForm.h"

#include "ir/Printer.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>

namespace rigc::backend {

namespace {

/// Checks every value reachable from `root` and returns the size of its
/// unfolded tree, saturated at `limit + 1`; 0 after setting `error`. Only the
/// values the root reaches are visited (a function with many outputs pays
/// for each output's own DAG, not for the whole body each time).
uint64_t checkedTreeSize(const ir::Function &f, ir::ValueId root, uint64_t limit,
                         std::string &error) {
  std::vector<ir::ValueId> reached{root};
  std::unordered_map<ir::ValueId, uint64_t> size{{root, 0}};
  for (size_t k = 0; k < reached.size(); ++k) {
    const ir::ValueId v = reached[k];
    const ir::Instr &in = f.body[v];
    if (static_cast<unsigned>(in.op) >= ir::kNumOps) {
      error = "%" + std::to_string(v) + " has an invalid op";
      return 0;
    }
    if (in.operands.size() != ir::arity(in.op)) {
      error = "%" + std::to_string(v) + " (" + ir::mnemonic(in.op) + ") has " +
              std::to_string(in.operands.size()) + " operands, expected " +
              std::to_string(ir::arity(in.op));
      return 0;
    }
    for (ir::ValueId operand : in.operands) {
      if (operand >= v) {
        error = "%" + std::to_string(v) + " uses %" + std::to_string(operand) +
                ", which is not defined before it";
        return 0;
      }
      if (size.emplace(operand, 0).second)
        reached.push_back(operand);
    }
  }
  // Operands precede their users: sizing in id order sizes every operand first.
  std::sort(reached.begin(), reached.end());
  for (ir::ValueId v : reached) {
    uint64_t n = 1;
    for (ir::ValueId operand : f.body[v].operands)
      n += size[operand];
    size[v] = n > limit ? limit + 1 : n;
  }
  return size[root];
}

} // namespace

bool unfoldOutputTree(const ir::Function &f, unsigned outputIndex, std::vector<TreeNode> &nodes,
                      std::string &error, size_t maxNodes) {
  nodes.clear();
  if (outputIndex >= f.outputs.size()) {
    error = "function '" + f.name + "' has no output " + std::to_string(outputIndex);
    return false;
  }
  ir::ValueId root = f.outputs[outputIndex].value;
  if (root == ir::kNoValue || root >= f.body.size()) {
    error = "output " + std::to_string(outputIndex) + " of '" + f.name + "' has no value";
    return false;
  }
  std::string why;
  uint64_t size = checkedTreeSize(f, root, maxNodes, why);
  if (size == 0) {
    error = "'" + f.name + "': " + why;
    return false;
  }
  if (size > maxNodes) {
    error = "output " + std::to_string(outputIndex) + " of '" + f.name + "' unfolds to more than " +
            std::to_string(maxNodes) + " nodes";
    return false;
  }
  nodes.reserve(size);
  std::vector<TreeNode> pending{{root, -1}};
  while (!pending.empty()) {
    TreeNode node = pending.back();
    pending.pop_back();
    int index = static_cast<int>(nodes.size());
    nodes.push_back(node);
    const ir::Operands &operands = f.body[node.value].operands;
    // Reverse, so the first operand is popped (and printed) first.
    for (size_t k = operands.size(); k-- > 0;)
      pending.push_back({operands[k], index});
  }
  return true;
}

std::vector<float> treeConstants(const ir::Function &f, const std::vector<TreeNode> &nodes) {
  std::vector<float> constants;
  std::unordered_set<uint32_t> seen;
  for (const TreeNode &node : nodes) {
    const ir::Instr &in = f.body[node.value];
    if (in.op == ir::Op::Const && seen.insert(std::bit_cast<uint32_t>(in.imm)).second)
      constants.push_back(in.imm);
  }
  return constants;
}

std::string slideForm(const ir::Function &f, const std::vector<TreeNode> &nodes,
                      ConstantSpelling spelling) {
  std::unordered_map<uint32_t, size_t> constantIndex; // bits -> k of `.c[k]`
  if (spelling == ConstantSpelling::Table) {
    std::vector<float> constants = treeConstants(f, nodes);
    for (size_t k = 0; k < constants.size(); ++k)
      constantIndex.emplace(std::bit_cast<uint32_t>(constants[k]), k);
  }
  std::string out;
  std::vector<unsigned> remaining;  // per open call: operands still to print
  bool needComma = false;
  for (const TreeNode &node : nodes) {
    if (needComma)
      out += ", ";
    const ir::Instr &in = f.body[node.value];
    bool complete = true;
    if (in.op == ir::Op::Input) {
      out += ".i[" + std::to_string(in.index) + "]";
    } else if (in.op == ir::Op::Const) {
      if (spelling == ConstantSpelling::Number) {
        out += ir::formatFloat(in.imm);
      } else {
        out += ".c[" + std::to_string(constantIndex.at(std::bit_cast<uint32_t>(in.imm))) + "]";
      }
    } else {
      out += ir::mnemonic(in.op);
      out += '(';
      if (in.operands.empty()) {
        out += ')';
      } else {
        remaining.push_back(static_cast<unsigned>(in.operands.size()));
        complete = false;
        needComma = false;
      }
    }
    // A finished operand may finish its parent, and so on up.
    while (complete) {
      needComma = true;
      if (remaining.empty() || --remaining.back() != 0)
        break;
      out += ')';
      remaining.pop_back();
    }
  }
  return out;
}

bool slideForm(const ir::Function &f, unsigned outputIndex, ConstantSpelling spelling,
               std::string &out, std::string &error) {
  std::vector<TreeNode> nodes;
  if (!unfoldOutputTree(f, outputIndex, nodes, error))
    return false;
  out = slideForm(f, nodes, spelling);
  return true;
}

} // namespace rigc::backend
