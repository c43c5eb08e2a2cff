//===- MayaNodes.h - the utility node types rigc compiles, one table --------===//
//
// One row per Maya node type rigc compiles (docs/maya-nodes.md lists them
// with their formulas and sources): the type, its attributes with short and
// long names and Maya's documented defaults, its scalar outputs, and the
// function that lowers one output into an expression of its inputs.
//
// Attribute keys. A lowering names a scalar attribute by its long names, one
// per part of its path: `input1X`, `input1D[3]`, `input3D[2].input3Dx`,
// `value[0].value_Position` (appendMayaAttrPart). MayaNetwork.cpp turns whatever a file writes
// (`.i1x`, `.i1` (a compound), `.i3[2]`, `.vl[0:1]`) into these keys with the
// row's names, so a lowering never sees a short name.
//
// Values. A node's values are Maya's internal ones (radians for an angle,
// centimetres for a distance); MayaNetwork.cpp converts at the plugs where a
// network meets the rig (MayaAscii.h, "Units").
//
// A lowering may refuse an output (an unknown ramp interpolation, a
// connected selector, a divisor of 0): it returns null and says why, and the
// node is "not compiled" by name (docs/maya-nodes.md, "What rigc does not compile").
//
//===----------------------------------------------------------------------===//
#pragma once

#include "frontend/AST.h"
#include "rigc/PlugName.h"

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rigc::frontend {

struct MayaScene;

/// One attribute of a node type. A compound lists its children's long
/// names; a multi (`input1D[k]`) is a row like any other, indexed in a key.
/// An angle or distance attribute's setAttr values are in the scene's
/// currentUnit (as Maya writes them) and become radians / centimetres.
/// A matrix attribute is 16 scalar keys (matrixElementKey), identity by
/// default; its setAttr (`-type "matrix"`, 16 numbers) is row-major.
struct MayaNodeAttr {
  std::string_view shortName, longName;
  double defaultValue = 0;
  std::array<std::string_view, 4> children{};
  PlugUnit unit = PlugUnit::Unitless;
  bool matrix = false;
};

/// Element k (row k / 4, column k % 4) of the matrix whose key is `matrix`:
/// `inputMatrix` -> `inputMatrix.m30` for k = 12, `matrixIn[1]` ->
/// `matrixIn[1].m30`. The same rule names a joint's or transform's matrix
/// plug element (`arm.worldMatrix[0].m30`).
std::string matrixElementKey(std::string_view matrix, unsigned k);
/// The inverse: false when `key` is not a matrix element key.
bool splitMatrixElementKey(std::string_view key, std::string &matrix, unsigned &k);

/// What a lowering reads of one node. Every value is a fresh tree.
class MayaNodeInputs {
public:
  virtual ~MayaNodeInputs() = default;
  /// Scalar attribute `key`: the connection into it, else its setAttr value,
  /// else the row's default.
  virtual ast::ExprPtr value(const std::string &key) = 0;
  /// Its value when it is not connected (setAttr or default), else nullopt.
  virtual std::optional<double> constant(const std::string &key) = 0;
  /// The element indices of multi `longName` the file sets or connects, ascending.
  virtual std::vector<unsigned> indices(std::string_view longName) = 0;
  /// Does the file set or connect `key`? (A lowering refuses an attribute
  /// whose Maya default is not documented when it is left unset.)
  virtual bool given(const std::string &key) = 0;
  /// A local holding `value`, so a tree used twice is computed once.
  virtual ast::ExprPtr bind(ast::ExprPtr value) = 0;
  /// Values the node's outputs share (a decomposition, a product): the
  /// first call for `name` binds each of make()'s trees to a local; every
  /// call returns copies of those locals (or numbers).
  virtual std::vector<ast::ExprPtr> shared(const std::string &name,
                                           const std::function<std::vector<ast::ExprPtr>()> &make) = 0;
  /// Like shared, but make() runs in a function of its own (a stage) whose
  /// outputs are plugs `node.name.mRC` (16 values) or `node.name[k]`, and
  /// every call returns reads of those plugs (a number stays a number).
  /// The bytecode is a tree, so a value shared inside one function is
  /// written once per use; a stage bounds that (docs/maya-nodes.md,
  /// "Matrices"). Only the elements something reads are written.
  virtual std::vector<ast::ExprPtr> staged(const std::string &name,
                                           const std::function<std::vector<ast::ExprPtr>()> &make) = 0;
  /// Adds a curve's resolved table (rigc/Curve.h) to the function being
  /// built and returns its index, for an ast::Expr::Kind::Curve.
  virtual unsigned addTable(std::vector<float> table) = 0;
  /// The scene time in seconds: the `time` input plug every expression's
  /// `time` keyword reads.
  virtual ast::ExprPtr sceneTime() = 0;
  virtual DiagnosticEngine &diag() = 0;
  virtual const MayaScene &scene() const = 0;
  virtual uint32_t node() const = 0;
  virtual SourceLoc loc() const = 0;
};

/// The value of output `output` (a long name) of the node `in` reads, or
/// null with `refusal` saying why rigc does not compile it.
using MayaNodeLowering = ast::ExprPtr (*)(MayaNodeInputs &in, std::string_view output,
                                          std::string &refusal);

struct MayaNodeType {
  std::string_view type;
  std::span<const MayaNodeAttr> attrs;     ///< inputs and outputs, compounds and their children
  std::span<const std::string_view> outputs; ///< the scalar outputs (long names)
  MayaNodeLowering lower;
  std::string_view source;                 ///< the Autodesk node reference it follows
};

/// The row of node type `type`, or nullptr when rigc does not compile it.
const MayaNodeType *findMayaNodeType(std::string_view type);
/// Every row, in table order (for docs and tests).
std::span<const MayaNodeType> mayaNodeTypes();
/// The attribute row whose short or long name is `name`, or nullptr.
const MayaNodeAttr *findMayaNodeAttr(const MayaNodeType &type, std::string_view name);

/// `path` (long names) with one more part `longName`: after an element
/// (`input3D[2]`) the part follows a '.'; otherwise it replaces the last
/// part, since Maya names a compound's children uniquely on their node
/// (`output3D` + `output3Dy` -> `output3Dy`, "" + `input1` -> `input1`).
std::string appendMayaAttrPart(std::string path, std::string_view longName);

/// The one name of plug `plug` (`node.attr...`) of a node of type
/// `nodeType` (docs/maya-nodes.md, "Plug names"). For a type of the table
/// whose row knows every part of the attribute path, the node, '.', and the
/// path in long names joined by appendMayaAttrPart, indices as written:
/// `pma.o3y` -> `pma.output3Dy`, `pma.o3.o3y` -> `pma.output3Dy`,
/// `pma.i3[0].i3x` -> `pma.input3D[0].input3Dx`, `md.i1` -> `md.input1`; so
/// a scalar's name is `node.` + its attribute key. Any other plug (another
/// type, "" for a node the file does not create, an attribute the row
/// does not list) is canonicalPlugName's.
std::string canonicalMayaPlug(std::string_view nodeType, std::string_view plug);


/// Tree builders the lowerings share.
namespace maya_expr {
ast::ExprPtr number(double v, SourceLoc loc);
/// A deep copy of a tree (a value a lowering uses twice).
ast::ExprPtr clone(const ast::Expr &e);
ast::ExprPtr binary(ast::BinaryOp op, ast::ExprPtr a, ast::ExprPtr b);
ast::ExprPtr call(std::string_view name, std::vector<ast::ExprPtr> args);
ast::ExprPtr ternary(ast::ExprPtr cond, ast::ExprPtr a, ast::ExprPtr b);
/// An enum attribute the lowering needs as a constant (`operation`) in
/// 0..last; false, with `refusal` set, when it is connected or out of range.
bool constantEnum(MayaNodeInputs &in, const std::string &key, int last, int &value,
                  std::string &refusal);
} // namespace maya_expr

} // namespace rigc::frontend
