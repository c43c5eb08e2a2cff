//===- MayaNetwork.cpp - wiring utility nodes into one function per network -===//
//
// Reads the scene model (MayaScene.h): classifies each node, resolves every
// connection into a utility node through unitConversion nodes, groups the
// utility nodes into networks, and writes each network as an expression whose
// locals are the node outputs (MayaNodes.cpp computes each). The rules are in
// MayaNetwork.h.
//
//===----------------------------------------------------------------------===//
#include "frontend/MayaNetwork.h"

#include "frontend/MayaMatrix.h"
#include "frontend/MayaNodes.h"
#include "frontend/MayaScene.h"
#include "frontend/MayaSkeleton.h"
#include "rigc/PlugName.h"
#include "support/NameFilter.h"

#include <algorithm>
#include <charconv>
#include <deque>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

namespace rigc::frontend {

namespace {

using ast::ExprPtr;
using namespace maya_expr;

using namespace maya_units;
constexpr unsigned kMaxConversions = 16;
/// Bounds a hostile file: the keys one attribute path stands for, and the
/// depth of a chain of nodes the lowering follows (each level is a frame
/// of recursion; real networks are a few nodes deep).
constexpr size_t kMaxKeysPerAttr = 65536;
constexpr size_t kMaxNetworkDepth = 2000;
/// The DAG depth of a node whose matrix is composed: each ancestor is a
/// stage built inside the one below it, some kilobytes of stack (real
/// skeletons are under a hundred deep).
constexpr size_t kMaxMatrixAncestors = 256;


enum class NodeClass { Utility, Conversion, Expression, Driver, Other };

/// Where a value entering a utility node's attribute comes from, after the
/// unitConversion nodes on its wire.
struct Incoming {
  const MayaConnection *connection = nullptr; ///< the wire out of the source node
  uint32_t source = kNoMayaNode;
  std::string sourceKey;     ///< a utility output key, else the canonical plug (child for a compound)
  double factor = 1;         ///< product of the unitConversion factors
  unsigned conversions = 0;
  bool matrixElement = false; ///< sourceKey is element `.mRC` of a matrix plug (not a utility's)
};

/// One reason a network is not compiled, reported with the plugs it writes.
struct Failure {
  SourceLoc loc;
  std::string what;    ///< "node 'ik1' (ikHandle) is not compiled by rigc"
  std::string through; ///< the plug --input would declare
};

std::string leafName(std::string_view key) {
  std::string_view leaf = key.substr(key.rfind('.') == std::string_view::npos ? 0 : key.rfind('.') + 1);
  return std::string(leaf.substr(0, leaf.find('[')));
}

/// The keys (long names, MayaNodes.h) an attribute path of `type` stands
/// for: `i1` -> input1X, input1Y, input1Z; `i3[0:1]` -> six; false when a
/// part is not an attribute of the type.
bool expandKeys(const MayaNodeType &type, std::string_view attr, std::vector<std::string> &keys) {
  std::vector<MayaAttrPart> parts;
  if (!parseMayaAttr(attr, parts) || parts.empty())
    return false;
  std::vector<std::string> prefixes{""};
  const MayaNodeAttr *row = nullptr;
  for (const MayaAttrPart &p : parts) {
    row = findMayaNodeAttr(type, p.name);
    if (!row)
      return false;
    std::vector<std::string> next;
    for (const std::string &pre : prefixes) {
      const std::string base = appendMayaAttrPart(pre, row->longName);
      if (!p.indexed) {
        next.push_back(base);
        continue;
      }
      for (unsigned k = p.first; k <= p.last && next.size() < kMaxKeysPerAttr; ++k)
        next.push_back(base + "[" + std::to_string(k) + "]");
    }
    if (next.size() >= kMaxKeysPerAttr)
      return false;
    prefixes = std::move(next);
  }
  // A compound stands for its children (a ramp entry's children in order),
  // a matrix for its 16 elements.
  keys.clear();
  for (const std::string &pre : prefixes) {
    if (row->matrix) {
      for (unsigned k = 0; k < 16; ++k)
        keys.push_back(matrixElementKey(pre, k));
      continue;
    }
    if (row->children[0].empty()) {
      keys.push_back(pre);
      continue;
    }
    for (std::string_view child : row->children)
      if (!child.empty()) // `input3D[2]` -> `input3D[2].input3Dx`; `input1` -> `input1X`
        keys.push_back(appendMayaAttrPart(pre, child));
  }
  return true;
}

class NetworkLowering {
public:
  NetworkLowering(const MayaScene &scene, const std::vector<MayaExpressionNode> &expressions,
                  const std::vector<std::string> &engineInputs, const SourceManager &sm,
                  DiagnosticEngine &diag)
      : scene_(scene), expressions_(expressions), engineInputs_(engineInputs), sm_(sm), diag_(diag) {}

  bool run(std::vector<ast::Expression> &out, std::vector<MayaNetworkNode> *listing);

private:
  friend class NodeView;
  SourceLoc locAt(size_t offset) const { return sm_.locForOffset(scene_.fileId, offset); }
  NodeClass classOf(uint32_t node) const;
  double conversionFactor(uint32_t node) const;
  bool isEngineInput(const std::string &plug) const;
  PlugUnit unitOf(uint32_t node, const std::string &plug) const;
  bool upstream(const MayaConnection *c, Incoming &in) const;
  void classify();
  void list(const std::map<uint32_t, std::string> &functionOf, std::vector<MayaNetworkNode> &listing) const;
  void collectInputs();
  void addIncoming(uint32_t node, const MayaConnection &c);
  bool sourceKeys(const MayaConnection &c, const Incoming &up, size_t count, bool matrix,
                  std::vector<std::string> &out) const;
  void collectConstants(uint32_t node);
  const MayaAddedAttr *addedAttr(uint32_t node, std::string_view attr) const;
  std::optional<double> storedConstant(const Incoming &in, const std::string &sourceKey);
  const RigJoint *storedChannels(uint32_t node);
  double fileUnitFactor(const MayaNodeType &type, const std::string &key) const;
  void groupNetworks();
  void checkExpressionInputs();
  bool lowerNetwork(const std::vector<uint32_t> &members, ast::Expression &e);
  void lowerOutputs(uint32_t node, ast::Expression &e);
  void drive(const MayaConnection &c, uint32_t node, const std::vector<std::string> &keys,
             double factor, unsigned conversions, ast::Expression &e);
  void driveExpression(const MayaConnection &c, uint32_t node, const std::vector<std::string> &keys,
                       ast::Expression &e);
  void writePlug(const std::string &plug, ExprPtr value, size_t quote, ast::Expression &e);
  ExprPtr output(uint32_t node, const std::string &key);
  ExprPtr value(uint32_t node, const std::string &key);
  std::optional<double> constant(uint32_t node, const std::string &key) const;
  ExprPtr fromIncoming(const Incoming &in);
  ExprPtr readPlug(const std::string &plug, double factor);
  ExprPtr bind(ExprPtr value);
  std::vector<ExprPtr> shared(uint32_t node, const std::string &name,
                              const std::function<std::vector<ExprPtr>()> &make);
  std::vector<ExprPtr> staged(const std::string &name, const std::function<std::vector<ExprPtr>()> &make);
  struct Stage;
  Stage &stageOf(const std::string &name, const std::function<std::vector<ExprPtr>()> &make);
  ExprPtr readStage(Stage &stage, size_t k);
  Stage &nodeMatrixStage(uint32_t node, int which);
  void emitStages(std::vector<ast::Expression> &out);
  ExprPtr matrixPlugElement(const Incoming &in, const std::string &matrixPlug, unsigned k);
  enum class NodeMatrix { Local, Inverse, World, WorldInverse, Parent, ParentInverse };
  MatrixExprs nodeMatrix(uint32_t node, NodeMatrix which);
  MatrixExprs composeNodeMatrix(uint32_t node, NodeMatrix which);
  MatrixExprs localMatrix(uint32_t node);
  std::string plugNode(uint32_t node) const;
  void report(const ast::Expression &e);

  const MayaScene &scene_;
  const std::vector<MayaExpressionNode> &expressions_;
  const std::vector<std::string> &engineInputs_;
  const SourceManager &sm_;
  DiagnosticEngine &diag_;
  std::vector<NodeClass> class_;
  std::vector<const MayaNodeType *> type_;
  std::map<std::string, size_t> expressionByName_;
  std::vector<std::vector<const MayaConnection *>> from_; ///< connections out of each node
  std::vector<std::map<std::string, Incoming>> incoming_; ///< per utility node, by key
  std::vector<std::map<std::string, double>> constants_;  ///< per utility node, by key
  std::vector<std::string> refused_;                      ///< per node: why it is not compiled
  std::vector<uint32_t> network_;                         ///< union-find parent
  std::set<uint32_t> feeding_;                            ///< other-type nodes that feed something
  std::map<uint32_t, std::string> notCompiled_;           ///< node -> reason, for --list
  // The network being lowered.
  std::vector<ast::StmtPtr> *body_ = nullptr;
  std::vector<std::string> *inputs_ = nullptr;
  std::vector<std::vector<float>> *tables_ = nullptr;
  std::map<std::pair<uint32_t, std::string>, std::string> locals_;
  std::set<std::pair<uint32_t, std::string>> inProgress_;
  std::map<std::pair<uint32_t, std::string>, std::vector<ExprPtr>> shared_;
  /// A function of its own computing values other functions read as plugs.
  struct Stage {
    ast::Expression function;
    std::vector<ExprPtr> values; ///< locals (or numbers) of `function`
    std::vector<std::string> plugs;
    std::vector<bool> read;
  };
  std::deque<Stage> stages_; ///< of the whole scene: a joint's matrix is computed once
  std::string readingMatrix_; ///< the matrix plug a network is reading
  std::map<std::string, size_t> stageByName_;
  std::map<uint32_t, std::optional<RigJoint>> jointChannels_; ///< read once per run
  std::vector<Failure> failures_;
  std::set<std::string> written_;
  std::string networkName_;
  unsigned nextLocal_ = 0;
  SourceLoc loc_;
};

/// The MayaNodeInputs of one utility node.
class NodeView final : public MayaNodeInputs {
public:
  NodeView(NetworkLowering &l, uint32_t node) : l_(l), node_(node) {}
  ExprPtr value(const std::string &key) override { return l_.value(node_, key); }
  std::optional<double> constant(const std::string &key) override { return l_.constant(node_, key); }
  std::vector<unsigned> indices(std::string_view multi) override {
    std::set<unsigned> found;
    auto scan = [&](const std::string &key) {
      if (key.compare(0, multi.size() + 1, std::string(multi) + "[") != 0)
        return;
      unsigned k = 0;
      const char *at = key.data() + multi.size() + 1;
      if (std::from_chars(at, key.data() + key.size(), k).ec == std::errc())
        found.insert(k);
    };
    for (const auto &kv : l_.constants_[node_])
      scan(kv.first);
    for (const auto &kv : l_.incoming_[node_])
      scan(kv.first);
    return {found.begin(), found.end()};
  }
  bool given(const std::string &key) override {
    return l_.incoming_[node_].count(key) != 0 || l_.constants_[node_].count(key) != 0;
  }
  ExprPtr bind(ExprPtr v) override { return l_.bind(std::move(v)); }
  std::vector<ExprPtr> shared(const std::string &name,
                              const std::function<std::vector<ExprPtr>()> &make) override {
    return l_.shared(node_, name, make);
  }
  std::vector<ExprPtr> staged(const std::string &name,
                              const std::function<std::vector<ExprPtr>()> &make) override {
    return l_.staged(l_.scene_.nodes[node_].name + "." + name, make);
  }
  unsigned addTable(std::vector<float> table) override {
    l_.tables_->push_back(std::move(table));
    return static_cast<unsigned>(l_.tables_->size() - 1);
  }
  ExprPtr sceneTime() override { return l_.readPlug("time", 1.0); }
  DiagnosticEngine &diag() override { return l_.diag_; }
  const MayaScene &scene() const override { return l_.scene_; }
  uint32_t node() const override { return node_; }
  SourceLoc loc() const override { return l_.loc_; }

private:
  NetworkLowering &l_;
  uint32_t node_;
};

NodeClass NetworkLowering::classOf(uint32_t node) const {
  if (node == kNoMayaNode)
    return NodeClass::Driver; // not created in the file: a referenced node
  return class_[node];
}

double NetworkLowering::conversionFactor(uint32_t node) const {
  const MayaSetAttr *cf = scene_.nodes[node].lastSet("cf", "conversionFactor");
  std::optional<double> v = cf && !cf->values.empty() ? mayaNumber(cf->values[0]) : std::nullopt;
  return v ? *v : 1.0; // Maya's default conversionFactor is 1
}

bool NetworkLowering::isEngineInput(const std::string &plug) const {
  // A plug spelled exactly matches too: the `[0]` of `arm.worldMatrix[0]`,
  // the name an error suggests declaring, is a set in a glob.
  for (const std::string &glob : engineInputs_)
    if (glob == plug || globMatches(glob, plug))
      return true;
  return false;
}

PlugUnit NetworkLowering::unitOf(uint32_t node, const std::string &plug) const {
  const PlugUnit unit = plugUnit(plug);
  if (unit != PlugUnit::Unknown || node == kNoMayaNode)
    return unit;
  const std::string attr = plug.substr(plug.find('.') + 1);
  for (const MayaAddedAttr &a : scene_.nodes[node].addedAttrs)
    if (a.longName == attr || a.shortName == attr)
      return addedAttrUnit(a.type);
  return PlugUnit::Unknown;
}

/// Follows `c` up through unitConversion nodes to the wire out of a node
/// that is not one; false when a conversion has no input (unconnected).
bool NetworkLowering::upstream(const MayaConnection *c, Incoming &in) const {
  while (c && classOf(c->sourceNode) == NodeClass::Conversion && in.conversions < kMaxConversions) {
    in.factor *= conversionFactor(c->sourceNode);
    ++in.conversions;
    const MayaConnection *up = scene_.connectionInto(c->sourceNode, "i");
    c = up ? up : scene_.connectionInto(c->sourceNode, "input");
  }
  if (!c)
    return false;
  in.connection = c;
  in.source = c->sourceNode;
  return true;
}


//===----------------------------------------------------------------------===//
// Reading the scene
//===----------------------------------------------------------------------===//

/// Each connection into a utility node, keyed by the attributes it sets.
void NetworkLowering::collectInputs() {
  for (const MayaConnection &c : scene_.connections) {
    if (c.sourceNode != kNoMayaNode)
      from_[c.sourceNode].push_back(&c);
    if (c.destinationNode != kNoMayaNode && class_[c.destinationNode] == NodeClass::Utility)
      addIncoming(c.destinationNode, c);
  }
}

void NetworkLowering::addIncoming(uint32_t node, const MayaConnection &c) {
  std::vector<std::string> keys;
  if (const MayaAddedAttr *a = addedAttr(node, c.destinationAttr))
    keys.assign(1, a->longName); // a constraint's weight alias `w0`: a plug of the node's own
  else if (!expandKeys(*type_[node], c.destinationAttr, keys))
    return; // an attribute no formula reads (message, caching, a custom one)
  Incoming up;
  if (!upstream(&c, up))
    return; // fed by a conversion of nothing: the attribute keeps its value
  std::string matrixKey;
  unsigned element = 0;
  const MayaNodeAttr *row = keys.size() == 16 && splitMatrixElementKey(keys[0], matrixKey, element)
                                ? findMayaNodeAttr(*type_[node], leafName(matrixKey))
                                : nullptr;
  const bool matrix = row && row->matrix;
  std::vector<std::string> sources;
  if (!sourceKeys(*up.connection, up, keys.size(), matrix, sources)) {
    diag_.error(locAt(up.connection->sourceAt + 1),
                "'" + up.connection->source + "' cannot feed '" + c.destination +
                    "': rigc connects a compound only to a compound of as many children");
    return;
  }
  for (size_t k = 0; k < keys.size(); ++k) {
    Incoming in = up;
    in.sourceKey = sources[k];
    in.matrixElement = matrix && classOf(up.source) != NodeClass::Utility;
    if (std::optional<double> v = matrix ? std::nullopt : storedConstant(in, sources[k]))
      constants_[node][keys[k]] = *v;
    else
      incoming_[node][keys[k]] = in;
  }
}

/// What each of `count` destination children reads of the source plug: a
/// utility node's output keys, else canonical plug names (a compound's children).
bool NetworkLowering::sourceKeys(const MayaConnection &c, const Incoming &up, size_t count, bool matrix,
                                 std::vector<std::string> &out) const {
  const NodeClass cls = classOf(up.source);
  if (cls == NodeClass::Utility) {
    if (const MayaAddedAttr *a = addedAttr(up.source, c.sourceAttr)) {
      out.assign(1, a->longName);
      return count == 1;
    }
    if (!expandKeys(*type_[up.source], c.sourceAttr, out)) {
      out.assign(count, c.sourceAttr); // an output rigc does not know: output() refuses it
      return true;
    }
    return out.size() == count;
  }
  const std::string plug = canonicalPlugName(c.source);
  if (count == 1) {
    out.assign(1, plug);
    return true;
  }
  if (matrix) { // a matrix plug: `arm.wm` -> `arm.worldMatrix[0].m00` ...
    std::string matrix = plug;
    for (std::string_view name : {".worldMatrix", ".worldInverseMatrix", ".parentMatrix", ".parentInverseMatrix"})
      if (std::string_view(matrix).ends_with(name))
        matrix += "[0]"; // instance 0: `.wm` and `.wm[0]` are one plug
    out.clear();
    for (unsigned k = 0; k < 16; ++k)
      out.push_back(matrixElementKey(matrix, k));
    return true;
  }
  std::string children[3];
  if (count != 3 || !vectorPlugComponents(plug, children))
    return false;
  out.assign(children, children + 3);
  return true;
}

/// What a setAttr value of attribute `key` is multiplied by to be Maya's
/// internal value: Maya writes angles and distances in the scene's
/// currentUnit; inside they are radians and centimetres.
double NetworkLowering::fileUnitFactor(const MayaNodeType &type, const std::string &key) const {
  const MayaNodeAttr *row = findMayaNodeAttr(type, leafName(key));
  const PlugUnit unit = row ? row->unit : PlugUnit::Unitless;
  if (unit == PlugUnit::Angle)
    return degreesPer(scene_.units.angle).value_or(1.0) / kRadiansToDegrees;
  if (unit != PlugUnit::Distance)
    return 1.0;
  return centimetresPer(scene_.units.linear).value_or(1.0);
}

/// Why rigc does not read a `setAttr -type "matrix"`, or "" when it does:
/// 16 numbers, row-major. Maya also writes a matrix as `"xform"` and its
/// parts; and what unit a non-centimetre scene's matrix translation is in
/// is not documented, so a non-zero one there is refused.
std::string matrixSetAttrProblem(const MayaSetAttr &set, const std::string &linearUnit) {
  if (set.values.size() != 16 || !mayaNumber(set.values[0]))
    return "is not 16 numbers (rigc reads a matrix setAttr written as its 16 elements, not the "
           "\"xform\" form)";
  for (unsigned k = 12; k < 15; ++k)
    if (centimetresPer(linearUnit) != 1.0 && mayaNumber(set.values[k]).value_or(0) != 0)
      return "sets a matrix translation in a scene whose linear unit is '" + linearUnit +
             "', and the unit of a matrix setAttr there is not documented";
  return "";
}

/// A utility node's setAttr values by key (`setAttr ".vl[0:1]" 0 0 1 1 1 1`
/// fills value[0] and value[1], three children each), and its nodeState.
void NetworkLowering::collectConstants(uint32_t node) {
  const MayaNode &n = scene_.nodes[node];
  for (const MayaSetAttr &set : n.setAttrs) {
    std::vector<std::string> keys;
    if (const MayaAddedAttr *a = addedAttr(node, set.attr); a && !set.values.empty()) {
      if (std::optional<double> v = mayaNumber(set.values[0]))
        constants_[node][a->longName] = *v;
      continue;
    }
    if (set.type == "string" || !expandKeys(*type_[node], set.attr, keys))
      continue;
    if (std::string problem = set.type == "matrix" ? matrixSetAttrProblem(set, scene_.units.linear) : "";
        !problem.empty())
      refused_[node] = "its ." + set.attr + " " + problem;
    for (size_t k = 0; k < keys.size() && k < set.values.size(); ++k)
      if (std::optional<double> v = mayaNumber(set.values[k]))
        constants_[node][keys[k]] = *v * fileUnitFactor(*type_[node], keys[k]);
  }
  const MayaSetAttr *state = n.lastSet("nds", "nodeState");
  if (std::optional<double> v = state && !state->values.empty() ? mayaNumber(state->values[0]) : std::nullopt;
      v && *v != 0)
    refused_[node] = "its .nodeState is " + std::to_string(static_cast<int>(*v)) +
                     " (HasNoEffect or Blocking), not Normal";
}

/// The attribute `addAttr` gave utility node `node` under the name `attr`
/// (short or long, no index), or nullptr: a constraint's weight alias `w0`
/// is one, a plug whose value is its connection, else its setAttr, else its
/// `-dv`.
const MayaAddedAttr *NetworkLowering::addedAttr(uint32_t node, std::string_view attr) const {
  if (node == kNoMayaNode || class_[node] != NodeClass::Utility)
    return nullptr;
  for (const MayaAddedAttr &a : scene_.nodes[node].addedAttrs)
    if (a.shortName == attr || a.longName == attr)
      return &a;
  return nullptr;
}

/// The channels and constants of joint or transform `node` as the rig
/// composes them (read once per run; null after diagnosing).
const RigJoint *NetworkLowering::storedChannels(uint32_t node) {
  auto it = jointChannels_.find(node);
  if (it == jointChannels_.end()) {
    std::optional<RigJoint> joint(std::in_place);
    if (!readSceneJointChannels(scene_, node, sm_, diag_, *joint))
      joint.reset(); // diagnosed once
    it = jointChannels_.emplace(node, std::move(joint)).first;
  }
  return it->second ? &*it->second : nullptr;
}

/// A joint's or transform's attribute the rig holds constant (rotateOrder,
/// jointOrient, rotateAxis, segmentScaleCompensate; rotatePivot and
/// rotatePivotTranslate, zero where rigc composes the node), read by a
/// constraint's `.cro`, `.cjo`, `.crp`, ...: its stored value, Maya's
/// internal units, times the wire's conversions; nullopt for any other plug.
std::optional<double> NetworkLowering::storedConstant(const Incoming &in, const std::string &sourceKey) {
  if (in.source == kNoMayaNode || classOf(in.source) != NodeClass::Driver || isEngineInput(sourceKey))
    return std::nullopt;
  const std::string attr = sourceKey.substr(sourceKey.rfind('.') + 1);
  const bool pivot = attr.starts_with("rotatePivot");
  const bool angle = attr.starts_with("jointOrient") || attr.starts_with("rotateAxis");
  if (!pivot && !angle && attr != "rotateOrder" && attr != "segmentScaleCompensate")
    return std::nullopt;
  const std::string_view type = scene_.nodes[in.source].type;
  if (type != "joint" && type != "transform")
    return std::nullopt;
  const RigJoint *j = storedChannels(in.source);
  if (!j)
    return 0.0; // diagnosed
  const int k = attr.back() - 'X';
  double v = 0;
  if (attr == "rotateOrder")
    v = static_cast<double>(j->rotateOrder);
  else if (attr == "segmentScaleCompensate")
    v = j->segmentScaleCompensate ? 1 : 0;
  else if (angle && k >= 0 && k < 3) // degrees in the rig, radians inside a network
    v = (attr[0] == 'j' ? j->jointOrient[k] : j->rotateAxis[k]) / kRadiansToDegrees;
  return v * in.factor;
}

uint32_t findRoot(std::vector<uint32_t> &parent, uint32_t x) {
  while (parent[x] != x)
    x = parent[x] = parent[parent[x]];
  return x;
}

/// Utility nodes joined by a connection (through conversions) are one network.
void NetworkLowering::groupNetworks() {
  network_.resize(scene_.nodes.size());
  std::iota(network_.begin(), network_.end(), 0u);
  for (uint32_t n = 0; n < scene_.nodes.size(); ++n)
    for (const auto &kv : incoming_[n]) {
      const uint32_t s = kv.second.source;
      if (classOf(s) == NodeClass::Utility)
        network_[findRoot(network_, s)] = findRoot(network_, n);
      else if (classOf(s) == NodeClass::Other)
        feeding_.insert(s);
    }
}

/// §4 for expressions: an expression input fed by a node rigc does not
/// compile is an error unless --input declares its plug.
void NetworkLowering::checkExpressionInputs() {
  for (const MayaConnection &c : scene_.connections) {
    if (classOf(c.destinationNode) != NodeClass::Expression)
      continue;
    Incoming up;
    unsigned k = 0;
    const std::string_view attr = c.destinationAttr;
    const size_t br = attr.find('[');
    if (br == std::string_view::npos || (attr.substr(0, br) != "in" && attr.substr(0, br) != "input") ||
        std::from_chars(attr.data() + br + 1, attr.data() + attr.size(), k).ec != std::errc() ||
        !upstream(&c, up) || classOf(up.source) != NodeClass::Other)
      continue;
    feeding_.insert(up.source);
    auto e = expressionByName_.find(scene_.nodes[c.destinationNode].name);
    if (e == expressionByName_.end())
      continue;
    const MayaExpressionNode &x = expressions_[e->second];
    const std::string plug = k < x.inputs.size() ? x.inputs[k].plug : canonicalPlugName(up.connection->source);
    if (isEngineInput(plug))
      continue;
    std::string plugs;
    for (const auto &o : x.outputs)
      if (!o.plug.empty())
        plugs += (plugs.empty() ? "'" : ", '") + o.plug + "'";
    const MayaNode &src = scene_.nodes[up.source];
    notCompiled_[up.source] = "rigc does not compile " + src.type + " nodes (read by @" + x.name + ")";
    diag_.error(locAt(up.connection->sourceAt + 1),
                "node '" + src.name + "' (" + src.type + ") is not compiled by rigc; expression '" +
                    x.name + "'" + (plugs.empty() ? "" : " (writing " + plugs + ")") +
                    " reads it through '" + plug + "' (--input='" + plug +
                    "' makes that plug an engine input)");
  }
}

//===----------------------------------------------------------------------===//
// Lowering one network
//===----------------------------------------------------------------------===//

ExprPtr NetworkLowering::bind(ExprPtr v) {
  if (v->kind == ast::Expr::Kind::Local || v->kind == ast::Expr::Kind::Number)
    return v;
  const std::string name = "$n" + std::to_string(nextLocal_++);
  auto decl = std::make_unique<ast::Stmt>(ast::Stmt::Kind::Decl, loc_);
  decl->declType = ast::LocalType::Float;
  decl->targetName = name;
  decl->targetLoc = loc_;
  decl->value = std::move(v);
  body_->push_back(std::move(decl));
  auto ref = std::make_unique<ast::Expr>(ast::Expr::Kind::Local, loc_);
  ref->name = name;
  return ref;
}

std::vector<ExprPtr> NetworkLowering::shared(uint32_t node, const std::string &name,
                                             const std::function<std::vector<ExprPtr>()> &make) {
  const auto id = std::make_pair(node, name);
  auto it = shared_.find(id);
  if (it == shared_.end()) {
    std::vector<ExprPtr> values = make();
    for (ExprPtr &v : values)
      v = bind(std::move(v));
    it = shared_.emplace(id, std::move(values)).first;
  }
  std::vector<ExprPtr> copies;
  for (const ExprPtr &v : it->second)
    copies.push_back(clone(*v));
  return copies;
}

/// The stage `name` (built by make() the first time, in a context of its
/// own: body, inputs, tables, node locals and shared values), read through
/// its plugs.
std::vector<ExprPtr> NetworkLowering::staged(const std::string &name,
                                             const std::function<std::vector<ExprPtr>()> &make) {
  Stage &stage = stageOf(name, make);
  std::vector<ExprPtr> reads;
  for (size_t k = 0; k < stage.values.size(); ++k)
    reads.push_back(readStage(stage, k));
  return reads;
}

/// Element k of a stage in the function being built: a read of its plug
/// (which the stage then writes), or its number.
ExprPtr NetworkLowering::readStage(Stage &stage, size_t k) {
  if (stage.values[k]->kind == ast::Expr::Kind::Number)
    return clone(*stage.values[k]);
  stage.read[k] = true;
  return readPlug(stage.plugs[k], 1.0);
}

NetworkLowering::Stage &NetworkLowering::stageOf(const std::string &name,
                                                 const std::function<std::vector<ExprPtr>()> &make) {
  auto found = stageByName_.find(name);
  if (found == stageByName_.end()) {
    const size_t index = stages_.size();
    Stage &stage = stages_.emplace_back(); // a deque: nested stages leave it in place
    stage.function.name = name;
    stage.function.loc = loc_;
    stage.function.fileId = scene_.fileId;
    auto *body = body_;
    auto *inputs = inputs_;
    auto *tables = tables_;
    auto locals = std::move(locals_); // node locals and shared values: the caller's
    locals_.clear();
    auto shared = std::move(shared_);
    shared_.clear();
    body_ = &stage.function.body;
    inputs_ = &stage.function.inputs;
    tables_ = &stage.function.tables;
    std::vector<ExprPtr> values = make();
    for (ExprPtr &v : values)
      v = bind(std::move(v));
    body_ = body;
    inputs_ = inputs;
    tables_ = tables;
    locals_ = std::move(locals);
    shared_ = std::move(shared);
    for (size_t k = 0; k < values.size(); ++k)
      stage.plugs.push_back(values.size() == 16 ? matrixElementKey(name, static_cast<unsigned>(k))
                                                : name + "[" + std::to_string(k) + "]");
    stage.values = std::move(values);
    stage.read.assign(stage.values.size(), false);
    found = stageByName_.emplace(name, index).first;
  }
  return stages_[found->second];
}

/// Each stage something reads, writing the plugs something reads.
void NetworkLowering::emitStages(std::vector<ast::Expression> &out) {
  for (Stage &stage : stages_) {
    ast::Expression &e = stage.function;
    for (size_t k = 0; k < stage.values.size(); ++k) {
      if (!stage.read[k])
        continue;
      auto assign = std::make_unique<ast::Stmt>(ast::Stmt::Kind::Assign, e.loc);
      assign->target = ast::Stmt::Target::Output;
      assign->outputIndex = static_cast<unsigned>(e.outputs.size());
      assign->targetLoc = e.loc;
      assign->value = std::move(stage.values[k]);
      e.body.push_back(std::move(assign));
      e.outputs.push_back(stage.plugs[k]);
      e.init.push_back(0.0);
    }
    if (!e.outputs.empty())
      out.push_back(std::move(e));
  }
}

//===----------------------------------------------------------------------===//
// The matrices of joints and transforms (docs/maya-nodes.md, "Matrices")
//===----------------------------------------------------------------------===//

/// How a network names node `node`'s plugs: its name when that is unique
/// in the scene, else its DAG path (renameJointPlugs then spells a joint's
/// as the character does).
std::string NetworkLowering::plugNode(uint32_t node) const {
  const MayaNode &n = scene_.nodes[node];
  uint32_t found = kNoMayaNode;
  return scene_.find(n.name, found) == MayaScene::Lookup::Found ? n.name : n.path;
}

/// S * RA * R * JO * IS * T (rigc/Transform.h composeLocal) of a joint or
/// transform: translate, rotate and scale are the plugs the rig reads (a
/// function's outputs when one drives them, so the rig's dependency order
/// puts the driver first), the rest the scene's stored constants.
MatrixExprs NetworkLowering::localMatrix(uint32_t node) {
  MatrixAlgebra A([this](ExprPtr v) { return bind(std::move(v)); }, loc_);
  const RigJoint *stored = storedChannels(node);
  if (!stored)
    return A.identity();
  const RigJoint &j = *stored;
  const std::string name = plugNode(node);
  auto plugs = [&](const char *attr, double factor) {
    Vector3Exprs v;
    for (int k = 0; k < 3; ++k)
      v[k] = readPlug(name + "." + attr + "XYZ"[k], factor);
    return v;
  };
  Vector3Exprs t = plugs("translate", 1.0), r = plugs("rotate", 1.0 / kRadiansToDegrees),
               sc = plugs("scale", 1.0);
  for (ExprPtr &e : r)
    e = bind(std::move(e));
  MatrixExprs m = A.eulerRotation(r, j.rotateOrder);
  if (j.jointOrient[0] != 0 || j.jointOrient[1] != 0 || j.jointOrient[2] != 0)
    m = A.multiply(m, A.constantRotation(j.jointOrient));
  if (j.rotateAxis[0] != 0 || j.rotateAxis[1] != 0 || j.rotateAxis[2] != 0)
    m = A.multiply(A.constantRotation(j.rotateAxis), m);
  const uint32_t parent = scene_.nodes[node].parent;
  Vector3Exprs inverseScale; // IS divides column k by the parent's scale, a zero one by nothing
  for (int k = 0; k < 3; ++k)
    if (j.segmentScaleCompensate && parent != kNoMayaNode) {
      ExprPtr s = bind(readPlug(plugNode(parent) + ".scale" + "XYZ"[k], 1.0));
      ExprPtr isZero = binary(ast::BinaryOp::Eq, clone(*s), number(0, loc_));
      inverseScale[k] = bind(ternary(std::move(isZero), number(1, loc_), std::move(s)));
    }
  for (int row = 0; row < 3; ++row)
    for (int k = 0; k < 3; ++k) {
      ExprPtr e = A.mul(clone(*sc[row]), std::move(m[row * 4 + k]));
      if (inverseScale[k])
        e = A.div(std::move(e), clone(*inverseScale[k]));
      m[row * 4 + k] = bind(std::move(e));
    }
  for (int k = 0; k < 3; ++k)
    m[12 + k] = std::move(t[k]);
  return m;
}

/// One of the matrices a joint or transform has, its atoms bound once per
/// network: matrix (= xformMatrix), worldMatrix = matrix * parent's
/// worldMatrix, parentMatrix = the parent's worldMatrix, and the inverses.
MatrixExprs NetworkLowering::nodeMatrix(uint32_t node, NodeMatrix which) {
  Stage &stage = nodeMatrixStage(node, static_cast<int>(which));
  MatrixExprs m;
  for (int k = 0; k < 16; ++k)
    m[k] = bind(readStage(stage, k));
  return m;
}

NetworkLowering::Stage &NetworkLowering::nodeMatrixStage(uint32_t node, int which) {
  static constexpr std::string_view kPlugOf[] = {"matrix", "inverseMatrix", "worldMatrix[0]",
                                                 "worldInverseMatrix[0]", "parentMatrix[0]",
                                                 "parentInverseMatrix[0]"};
  const uint32_t parent = scene_.nodes[node].parent;
  if (which == static_cast<int>(NodeMatrix::Parent) && parent != kNoMayaNode && classOf(parent) == NodeClass::Driver)
    return nodeMatrixStage(parent, static_cast<int>(NodeMatrix::World)); // the parent's own plugs
  return stageOf(plugNode(node) + "." + std::string(kPlugOf[which]), [&] {
    MatrixExprs m = composeNodeMatrix(node, static_cast<NodeMatrix>(which));
    return toVector(std::move(m));
  });
}

MatrixExprs NetworkLowering::composeNodeMatrix(uint32_t node, NodeMatrix which) {
  MatrixAlgebra A([this](ExprPtr v) { return bind(std::move(v)); }, loc_);
  const uint32_t parent = scene_.nodes[node].parent;
  MatrixExprs m;
  switch (which) {
  case NodeMatrix::Local: {
    const MayaNode &n = scene_.nodes[node];
    const MayaSetAttr *inherits = n.lastSet("it", "inheritsTransform");
    if ((inherits && !inherits->values.empty() && mayaNumber(inherits->values[0]) != 1.0) ||
        n.lastSet("opm", "offsetParentMatrix") || scene_.connectionInto(node, "opm") ||
        scene_.connectionInto(node, "offsetParentMatrix")) {
      // Where offsetParentMatrix enters the matrices is not sourced (docs/maya-nodes.md).
      failures_.push_back({locAt(n.nameAt), "'" + n.path + "' sets inheritsTransform or offsetParentMatrix, "
                                            "whose part in its matrices rigc does not compose",
                           readingMatrix_});
      m = A.identity();
    } else {
      m = localMatrix(node);
    }
    break;
  }
  case NodeMatrix::World: // the local matrix inline (a small tree), the parent's world its plugs
    m = composeNodeMatrix(node, NodeMatrix::Local);
    if (parent != kNoMayaNode)
      m = A.multiply(A.atoms(std::move(m)), nodeMatrix(node, NodeMatrix::Parent));
    break;
  case NodeMatrix::Parent:
    if (parent == kNoMayaNode)
      m = A.identity();
    else if (classOf(parent) == NodeClass::Driver)
      m = nodeMatrix(parent, NodeMatrix::World);
    else {
      const MayaNode &p = scene_.nodes[parent];
      failures_.push_back({locAt(p.nameAt), "'" + p.path + "' (a node of type " + p.type + ") is above '" +
                                                scene_.nodes[node].path + "', whose matrix a node reads; rigc "
                                                "composes the matrices of joints and transforms only",
                           readingMatrix_});
      m = A.identity();
    }
    break;
  case NodeMatrix::Inverse:
    m = A.inverse(nodeMatrix(node, NodeMatrix::Local));
    break;
  case NodeMatrix::WorldInverse:
    m = A.inverse(nodeMatrix(node, NodeMatrix::World));
    break;
  case NodeMatrix::ParentInverse:
    m = A.inverse(nodeMatrix(node, NodeMatrix::Parent));
    break;
  }
  return m;
}

/// Element k of matrix plug `matrixPlug` (`arm.worldMatrix[0]`) read from
/// outside the network: a joint's or transform's composed matrix, an engine
/// input when --input declares the plug, else a failure.
ExprPtr NetworkLowering::matrixPlugElement(const Incoming &in, const std::string &matrixPlug, unsigned k) {
  if (isEngineInput(matrixPlug))
    return readPlug(in.sourceKey, 1.0);
  static const std::pair<std::string_view, NodeMatrix> kPlugs[] = {
      {"matrix", NodeMatrix::Local},
      {"xformMatrix", NodeMatrix::Local},
      {"inverseMatrix", NodeMatrix::Inverse},
      {"worldMatrix[0]", NodeMatrix::World},
      {"worldInverseMatrix[0]", NodeMatrix::WorldInverse},
      {"parentMatrix[0]", NodeMatrix::Parent},
      {"parentInverseMatrix[0]", NodeMatrix::ParentInverse}};
  const std::string attr = matrixPlug.substr(matrixPlug.find('.') + 1);
  std::string why;
  size_t depth = 0; // each ancestor is a frame of recursion: bound a hostile file's DAG
  for (uint32_t n = in.source; n != kNoMayaNode && depth <= kMaxMatrixAncestors; n = scene_.nodes[n].parent)
    ++depth;
  if (classOf(in.source) != NodeClass::Driver)
    why = "node '" + scene_.nodes[in.source].name + "' (" + scene_.nodes[in.source].type +
          ") is not compiled by rigc";
  else if (in.source == kNoMayaNode)
    why = "'" + matrixPlug + "' is the matrix of a node the scene does not create, which rigc cannot compose";
  else if (depth > kMaxMatrixAncestors)
    why = "'" + matrixPlug + "' is the matrix of a node more than " + std::to_string(kMaxMatrixAncestors) +
          " levels deep in its DAG";
  for (const auto &[name, which] : kPlugs)
    if (why.empty() && attr == name) {
      readingMatrix_ = matrixPlug; // what --input would declare, should a failure arise
      return readStage(nodeMatrixStage(in.source, static_cast<int>(which)), k);
    }
  if (why.empty())
    why = "'" + matrixPlug + "' is not a matrix rigc composes (matrix, xformMatrix, inverseMatrix and the "
          "world, parent and inverse matrices of instance 0)";
  failures_.push_back({locAt(in.connection->sourceAt + 1), why, matrixPlug});
  return number(k % 5 == 0 ? 1 : 0, loc_);
}

/// Plug `plug` as an input of the network, times `factor` (none when 1).
ExprPtr NetworkLowering::readPlug(const std::string &plug, double factor) {
  auto it = std::find(inputs_->begin(), inputs_->end(), plug);
  auto in = std::make_unique<ast::Expr>(ast::Expr::Kind::Input, loc_);
  in->index = static_cast<unsigned>(it - inputs_->begin());
  if (it == inputs_->end())
    inputs_->push_back(plug);
  if (near(factor, 1.0, kFactorIsOne))
    return in;
  return binary(ast::BinaryOp::Mul, std::move(in), number(factor, loc_));
}

ExprPtr NetworkLowering::fromIncoming(const Incoming &in) {
  const MayaConnection &c = *in.connection;
  std::string matrixPlug;
  unsigned element = 0;
  if (in.matrixElement && splitMatrixElementKey(in.sourceKey, matrixPlug, element))
    return matrixPlugElement(in, matrixPlug, element);
  switch (classOf(in.source)) {
  case NodeClass::Utility: {
    ExprPtr v = output(in.source, in.sourceKey);
    if (near(in.factor, 1.0, kFactorIsOne))
      return v;
    return binary(ast::BinaryOp::Mul, std::move(v), number(in.factor, loc_));
  }
  case NodeClass::Expression: {
    // The plug the expression's output writes holds (its value) * g.
    auto e = expressionByName_.find(scene_.nodes[in.source].name);
    unsigned k = 0;
    const size_t br = c.sourceAttr.find('[');
    if (e != expressionByName_.end() && br != std::string::npos &&
        std::from_chars(c.sourceAttr.data() + br + 1, c.sourceAttr.data() + c.sourceAttr.size(), k).ec ==
            std::errc()) {
      const MayaExpressionNode &x = expressions_[e->second];
      if (!x.hasIxp && !isEngineInput(x.name + ".output[" + std::to_string(k) + "]")) {
        failures_.push_back({locAt(c.sourceAt + 1),
                             "expression '" + x.name + "' has no .ixp text, so it computes nothing",
                             x.name + ".output[" + std::to_string(k) + "]"});
        return number(0, loc_);
      }
      const auto *o = k < x.outputs.size() ? &x.outputs[k] : nullptr;
      const bool named = o && !o->plug.empty();
      const double g = named ? o->factor : 1.0;
      if (g != 0)
        return readPlug(named ? o->plug : x.name + ".output[" + std::to_string(k) + "]", in.factor / g);
    }
    break;
  }
  case NodeClass::Other:
    if (!isEngineInput(in.sourceKey)) {
      const MayaNode &src = scene_.nodes[in.source];
      failures_.push_back({locAt(c.sourceAt + 1),
                           "node '" + src.name + "' (" + src.type + ") is not compiled by rigc",
                           in.sourceKey});
      notCompiled_[in.source] = "rigc does not compile " + src.type + " nodes (read by @" + networkName_ + ")";
      return number(0, loc_);
    }
    [[fallthrough]];
  case NodeClass::Driver:
  case NodeClass::Conversion: {
    // An angle plug holds degrees; Maya's internal value is radians.
    const PlugUnit unit = unitOf(in.source, in.sourceKey);
    const bool angular = angularWire(unit, in.conversions, in.factor, /*reads=*/true);
    return readPlug(in.sourceKey, angular ? in.factor / kRadiansToDegrees : in.factor);
  }
  }
  if (isEngineInput(c.source))
    return readPlug(c.source, in.factor);
  failures_.push_back({locAt(c.sourceAt + 1), "'" + c.source + "' is not an output rigc can read", c.source});
  return number(0, loc_);
}

std::optional<double> NetworkLowering::constant(uint32_t node, const std::string &key) const {
  if (auto in = incoming_[node].find(key); in != incoming_[node].end()) {
    // A weight alias of the node's own (`w0` -> `.tg[0].tw`) that nothing
    // drives: its setAttr or default, so a lowering sees it as a constant.
    const Incoming &up = in->second;
    if (up.source == node && addedAttr(node, up.sourceKey) && !incoming_[node].count(up.sourceKey))
      return constant(node, up.sourceKey).value_or(0) * up.factor;
    return std::nullopt;
  }
  auto it = constants_[node].find(key);
  if (it != constants_[node].end())
    return it->second;
  std::string matrix;
  unsigned k = 0;
  if (splitMatrixElementKey(key, matrix, k))
    if (const MayaNodeAttr *m = findMayaNodeAttr(*type_[node], leafName(matrix)); m && m->matrix)
      return k % 5 == 0 ? 1.0 : 0.0; // a matrix's default is the identity
  if (const MayaAddedAttr *a = addedAttr(node, key))
    return a->defaultValue.value_or(0); // addAttr's -dv, else Maya's default 0
  const MayaNodeAttr *row = findMayaNodeAttr(*type_[node], leafName(key));
  return row ? row->defaultValue : 0.0;
}

ExprPtr NetworkLowering::value(uint32_t node, const std::string &key) {
  if (std::optional<double> c = constant(node, key))
    return number(*c, loc_);
  return fromIncoming(incoming_[node].find(key)->second);
}

/// Output `key` of utility node `node`: a local computed once; a refused
/// node's output is an engine input when --input declares it, else a failure.
ExprPtr NetworkLowering::output(uint32_t node, const std::string &key) {
  const auto id = std::make_pair(node, key);
  if (auto it = locals_.find(id); it != locals_.end()) {
    auto ref = std::make_unique<ast::Expr>(ast::Expr::Kind::Local, loc_);
    ref->name = it->second;
    return ref;
  }
  const MayaNode &n = scene_.nodes[node];
  const std::string plug = n.name + "." + key;
  std::string refusal = refused_[node];
  ExprPtr v;
  const MayaNodeType &type = *type_[node];
  const bool known = std::find(type.outputs.begin(), type.outputs.end(), key) != type.outputs.end();
  if (refusal.empty() && !known && !addedAttr(node, key))
    refusal = "'" + key + "' is not an output of " + n.type + " rigc compiles";
  if (refusal.empty() && inProgress_.size() >= kMaxNetworkDepth)
    refusal = "it is more than " + std::to_string(kMaxNetworkDepth) + " nodes deep in its network";
  if (refusal.empty() && !inProgress_.insert(id).second)
    refusal = "its ." + key + " depends on itself (a dependency cycle)";
  if (refusal.empty()) {
    NodeView view(*this, node);
    v = addedAttr(node, key) ? value(node, key) : type.lower(view, key, refusal);
    inProgress_.erase(id);
  }
  if (!v) {
    if (isEngineInput(plug))
      return readPlug(plug, 1.0);
    failures_.push_back({locAt(n.at), "node '" + n.name + "' (" + n.type + ") is not compiled: " + refusal, plug});
    notCompiled_[node] = refusal;
    return number(0, loc_);
  }
  ExprPtr local = bind(std::move(v));
  if (local->kind == ast::Expr::Kind::Local)
    locals_[id] = local->name;
  return local;
}

void NetworkLowering::writePlug(const std::string &plug, ExprPtr value, size_t quote,
                                ast::Expression &e) {
  size_t bad;
  std::string message;
  if (!checkPlugName(plug, bad, message)) {
    diag_.error(locAt(quote + 1), message);
    return;
  }
  if (!written_.insert(plug).second)
    return; // one plug, one writer (Maya connects one source to a plug)
  auto assign = std::make_unique<ast::Stmt>(ast::Stmt::Kind::Assign, loc_);
  assign->target = ast::Stmt::Target::Output;
  assign->outputIndex = static_cast<unsigned>(e.outputs.size());
  assign->targetLoc = loc_;
  assign->value = std::move(value);
  body_->push_back(std::move(assign));
  e.outputs.push_back(plug);
  e.init.push_back(0.0);
}

ExprPtr scaledBy(ExprPtr v, double factor, SourceLoc loc) {
  if (near(factor, 1.0, kFactorIsOne))
    return v;
  return binary(ast::BinaryOp::Mul, std::move(v), number(factor, loc));
}

/// An expression input a network output feeds: the expression reads the
/// plug named after that output (MayaAscii.h) and applies the conversions
/// on the wire itself; an angle plug holds degrees.
void NetworkLowering::driveExpression(const MayaConnection &c, uint32_t node,
                                      const std::vector<std::string> &keys, ast::Expression &e) {
  auto x = expressionByName_.find(scene_.nodes[c.destinationNode].name);
  unsigned k = 0;
  const size_t br = c.destinationAttr.find('[');
  if (x == expressionByName_.end() || br == std::string::npos || keys.size() != 1 ||
      std::from_chars(c.destinationAttr.data() + br + 1,
                      c.destinationAttr.data() + c.destinationAttr.size(), k).ec != std::errc())
    return;
  const auto &inputs = expressions_[x->second].inputs;
  if (k >= inputs.size() || inputs[k].plug.empty())
    return;
  ExprPtr v = output(node, keys[0]);
  if (v->kind == ast::Expr::Kind::Input && (*inputs_)[v->index] == inputs[k].plug)
    return; // a refused output declared an engine input: the expression reads that plug itself
  writePlug(inputs[k].plug, scaledBy(std::move(v), inputs[k].angular ? kRadiansToDegrees : 1.0, loc_),
            c.destinationAt, e);
}

/// The plugs connection `c` (out of utility node `node`'s outputs `keys`,
/// through conversions of product `factor`) drives.
void NetworkLowering::drive(const MayaConnection &c, uint32_t node, const std::vector<std::string> &keys,
                            double factor, unsigned conversions, ast::Expression &e) {
  const uint32_t d = c.destinationNode;
  switch (classOf(d)) {
  case NodeClass::Utility:
    return; // an edge inside the network
  case NodeClass::Conversion:
    if (conversions < kMaxConversions)
      for (const MayaConnection *down : from_[d])
        if (down->sourceAttr == "o" || down->sourceAttr == "output")
          drive(*down, node, keys, factor * conversionFactor(d), conversions + 1, e);
    return;
  case NodeClass::Expression:
    driveExpression(c, node, keys, e);
    return;
  case NodeClass::Driver:
  case NodeClass::Other:
    break;
  }
  std::vector<std::string> plugs{canonicalPlugName(c.destination)};
  std::string children[3];
  if (keys.size() == 3 && vectorPlugComponents(plugs[0], children)) {
    plugs.assign(children, children + 3);
  } else if (keys.size() != 1) {
    diag_.error(locAt(c.destinationAt + 1), "'" + c.source + "' cannot drive '" + c.destination +
                                            "': rigc connects a compound only to a compound of as "
                                            "many children");
    return;
  }
  for (size_t k = 0; k < plugs.size(); ++k) {
    const PlugUnit unit = unitOf(d, plugs[k]);
    const bool angular = angularWire(unit, conversions, factor, /*reads=*/false);
    writePlug(plugs[k], scaledBy(output(node, keys[k]), angular ? factor * kRadiansToDegrees : factor, loc_),
              c.destinationAt, e);
  }
}

/// Every wire out of utility node `node` that leaves its network.
void NetworkLowering::lowerOutputs(uint32_t node, ast::Expression &e) {
  for (const MayaConnection *c : from_[node]) {
    if (c->sourceAttr == "msg" || c->sourceAttr == "message")
      continue; // Maya's bookkeeping (defaultRenderUtilityList), no value
    std::vector<std::string> keys;
    if (!expandKeys(*type_[node], c->sourceAttr, keys))
      keys.assign(1, c->sourceAttr); // output() names it as no output rigc compiles
    drive(*c, node, keys, 1.0, 0, e);
  }
}

void NetworkLowering::report(const ast::Expression &e) {
  std::string plugs;
  for (const std::string &p : e.outputs)
    plugs += (plugs.empty() ? "'" : ", '") + p + "'";
  std::set<std::string> said;
  for (const Failure &f : failures_) {
    if (!said.insert(f.what + f.through).second)
      continue;
    diag_.error(f.loc, f.what + "; " + plugs + (e.outputs.size() == 1 ? " depends" : " depend") +
                           " on it (--input='" + f.through + "' makes that plug an engine input)");
  }
}

bool NetworkLowering::lowerNetwork(const std::vector<uint32_t> &members, ast::Expression &e) {
  const MayaNode &first = scene_.nodes[members.front()];
  loc_ = locAt(first.at);
  e.name = first.name;
  networkName_ = e.name;
  e.loc = loc_;
  e.fileId = scene_.fileId;
  body_ = &e.body;
  inputs_ = &e.inputs;
  tables_ = &e.tables;
  failures_.clear();
  written_.clear();
  shared_.clear();
  for (uint32_t n : members)
    lowerOutputs(n, e);
  if (failures_.empty() || e.outputs.empty())
    return failures_.empty();
  report(e);
  return false;
}

/// Each node's class and table row; the per-node tables sized.
void NetworkLowering::classify() {
  const size_t count = scene_.nodes.size();
  class_.resize(count);
  type_.assign(count, nullptr);
  for (uint32_t n = 0; n < count; ++n) {
    const std::string &t = scene_.nodes[n].type;
    type_[n] = findMayaNodeType(t);
    class_[n] = t == "expression" ? NodeClass::Expression
                : t == "unitConversion" ? NodeClass::Conversion
                : t == "joint" || t == "transform" ? NodeClass::Driver
                : type_[n] ? NodeClass::Utility
                           : NodeClass::Other;
  }
  for (size_t k = 0; k < expressions_.size(); ++k)
    expressionByName_[expressions_[k].name] = k;
  from_.resize(count);
  incoming_.resize(count);
  constants_.resize(count);
  refused_.resize(count);
}

bool NetworkLowering::run(std::vector<ast::Expression> &out, std::vector<MayaNetworkNode> *listing) {
  const unsigned errorsBefore = diag_.errorCount();
  const size_t count = scene_.nodes.size();
  classify();
  for (uint32_t n = 0; n < count; ++n)
    if (class_[n] == NodeClass::Utility)
      collectConstants(n);
  collectInputs();
  groupNetworks();
  checkExpressionInputs();
  std::map<uint32_t, std::vector<uint32_t>> networks; // root -> members in createNode order
  std::vector<uint32_t> order;
  for (uint32_t n = 0; n < count; ++n)
    if (class_[n] == NodeClass::Utility) {
      auto &members = networks[findRoot(network_, n)];
      if (members.empty())
        order.push_back(findRoot(network_, n));
      members.push_back(n);
    }
  std::map<uint32_t, std::string> functionOf;
  for (uint32_t root : order) {
    ast::Expression e;
    const bool ok = lowerNetwork(networks[root], e);
    if (!ok)
      for (uint32_t n : networks[root])
        notCompiled_.emplace(n, "its network reads a node rigc does not compile");
    if (ok && !e.outputs.empty()) {
      for (uint32_t n : networks[root])
        functionOf[n] = e.name;
      out.push_back(std::move(e));
    }
  }
  emitStages(out);
  if (listing)
    list(functionOf, *listing);
  return diag_.errorCount() == errorsBefore;
}

/// The nodes --list shows: every utility node, and each node of another
/// type that feeds a network or an expression.
void NetworkLowering::list(const std::map<uint32_t, std::string> &functionOf,
                           std::vector<MayaNetworkNode> &listing) const {
  for (uint32_t n = 0; n < scene_.nodes.size(); ++n) {
    if (class_[n] != NodeClass::Utility && !feeding_.count(n))
      continue;
    MayaNetworkNode row;
    row.node = n;
    auto why = notCompiled_.find(n);
    row.compiled = class_[n] == NodeClass::Utility && why == notCompiled_.end();
    row.reason = why != notCompiled_.end() ? why->second
                 : row.compiled           ? ""
                                          : "rigc does not compile " + scene_.nodes[n].type + " nodes";
    if (auto f = functionOf.find(n); f != functionOf.end())
      row.function = f->second;
    listing.push_back(std::move(row));
  }
}

} // namespace

bool hasMayaNetworkNodes(const MayaScene &scene) {
  for (const MayaNode &n : scene.nodes)
    if (findMayaNodeType(n.type))
      return true;
  return false;
}

bool lowerMayaNetworks(const MayaScene &scene, const std::vector<MayaExpressionNode> &expressions,
                       const std::vector<std::string> &engineInputs, const SourceManager &sm,
                       DiagnosticEngine &diag, std::vector<ast::Expression> &out,
                       std::vector<MayaNetworkNode> *listing) {
  return NetworkLowering(scene, expressions, engineInputs, sm, diag).run(out, listing);
}

} // namespace rigc::frontend
