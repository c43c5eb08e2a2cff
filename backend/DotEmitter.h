//===- DotEmitter.h - Graphviz drawings of a rig --------------------------===//
//
// `rigc compile --emit=dot` writes one `digraph` with
//  - a cluster per expression tree (one per output), drawn as the talk's
//    slides draw them: the output plug on top, operation nodes by mnemonic,
//    operands left to right (`ordering=out`), inputs as boxes labelled with
//    their plug and `.i[n]`, constants as plain numbers with their `.c[k]`;
//    shared values are unfolded, as in the bytecode;
//  - a cluster "dependencies": every plug (ellipse) and every expression
//    (box, numbered in dependency order), with an edge from each plug an
//    expression reads to it and from it to each plug it writes, so a chain
//    A -> plug -> B shows which outputs drive other expressions.
// Node names are generated (t0n3, p5, x2); every name and number a user wrote
// is only ever inside a quoted, escaped label.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "ir/IR.h"
#include "support/Diagnostics.h"

#include <iosfwd>
#include <string>

namespace rigc::backend {

struct DotOptions {
  bool trees = true;         ///< a cluster per expression tree
  bool dependencies = true;  ///< the plug dependency graph
  std::string graphName = "rig";
};

/// Writes the digraph. Returns false after reporting through `diag` (a
/// dependency cycle, malformed IR, a tree over backend::kMaxTreeNodes nodes);
/// nothing is written then.
bool emitDot(const ir::Module &m, std::ostream &os, DiagnosticEngine &diag,
             const DotOptions &options = {});

/// Only the expression trees (e.g. to draw the IR after each pass).
bool emitDotTrees(const ir::Module &m, std::ostream &os, DiagnosticEngine &diag,
                  const std::string &graphName = "rig");

/// Only the dependency graph.
bool emitDotDependencies(const ir::Module &m, std::ostream &os, DiagnosticEngine &diag,
                         const std::string &graphName = "rig");

} // namespace rigc::backend
