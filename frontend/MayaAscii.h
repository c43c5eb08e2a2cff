//===- MayaAscii.h - expression nodes straight from Maya ASCII scenes -------===//
//
// A .ma file is a MEL script: `createNode`, `setAttr`, `connectAttr` and many
// other commands, one statement per `;`. The reader makes one pass over it,
// splitting statements without building a scene graph, and keeps only what
// expression nodes need:
//
//   createNode expression -n "jaw_driven_ex";         a node and its name
//     setAttr ".ixp" -type "string" ( "a" + "b" );    its internal text (MEL
//                                                     string escapes, split
//                                                     values joined)
//     setAttr ".in[17:21]" 10 0 30 0 30;              constants on inputs
//   createNode unitConversion -n "unitConversion5";
//     setAttr ".cf" 0.017453292519943295;             its factor
//   connectAttr "Tongue_M.rx" "unitConversion570.i";  the wiring
//   connectAttr "unitConversion570.o" "tongue_rotate_ex.in[0]";
//
// Wires through unitConversion nodes are followed to the real plug and their
// factor is folded into the expression: an input reads `plug * cf`, an output
// writes `value * cf`, so the compiled rig reads and writes Maya's internal
// units exactly as the scene does. An input with neither a connection nor a
// stored value reads 0, as in Maya. An unconnected output is named after the
// expression node's own plug (`node.output[3]`).
//
// Plug names are canonical (rigc/PlugName.h, canonicalPlugName): short
// attribute names become long ones (`rx` -> `rotateX`), so one channel has
// one name.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "frontend/AST.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rigc::frontend {

/// One expression node found in a scene, before its text is parsed.
struct MayaExpressionNode {
  std::string name;
  SourceLoc loc;                        ///< its createNode statement
  std::string ixp;                      ///< decoded internal text
  std::vector<size_t> ixpOffsets;       ///< file offset of each byte of ixp
  bool hasIxp = false;
  struct Input {
    std::string plug;                   ///< "" when unconnected
    double factor = 1.0;                ///< product of unitConversion factors
    std::optional<double> constant;     ///< a value stored with setAttr ".in[n]"
  };
  struct Output {
    std::string plug;
    double factor = 1.0;
    std::vector<std::string> extraPlugs;///< further destinations (fan-out)
  };
  std::vector<Input> inputs;
  std::vector<Output> outputs;
  bool timeConnected = false;           ///< .tim wired from a time node
};

/// Scans a registered .ma buffer. Reports malformed statements it needs
/// (an unterminated string in a setAttr of an expression node, say); skips
/// everything else.
bool scanMayaAscii(uint32_t fileId, const SourceManager &sm, DiagnosticEngine &diag,
                   std::vector<MayaExpressionNode> &out);

/// Parses one scanned node into an expression, unit factors and stored
/// constants folded in. Returns false after diagnosing.
bool expressionFromNode(MayaExpressionNode node, uint32_t fileId, SourceManager &sm,
                        DiagnosticEngine &diag, ast::Expression &e);

/// Scans and parses: one ast::Expression per expression node (nodes that do
/// not parse are diagnosed and left out; the result is then false).
bool readMayaAsciiBuffer(uint32_t fileId, SourceManager &sm, DiagnosticEngine &diag,
                         std::vector<ast::Expression> &out);

} // namespace rigc::frontend
