//===- Character.cpp - the .rigc loader and the pose job --------------------===//
//
// The loader reads the layout of docs/rig-format.md with explicit bounds
// checks before every read, sizes nothing from a count before checking the
// count fits in the bytes left, hands the embedded .rigb to Program::load,
// and then checks the skeleton against the program: each channel's plug must
// be the plug named "<joint>.<channel>" (in either spelling:
// canonicalPlugName), and every plug the rig reads without writing it must be
// some joint's channel, so no channel is ever left undefined. Everything the job needs per frame that
// does not depend on the pose (bind locals, bind models and their inverses,
// which animated joints need channels) is computed here, once.
//
// The job does only the work its outputs depend on, and gives the same bits
// as the straightforward version (every skipped computation's result was
// unused, every kept one is the same operations in the same order; checked
// on bench/JobBench.cpp's character and examples/female-retarget):
//   * each joint's joint-orient matrix is built at load (OrientMatrix), not
//     from six sin/cos in every compose and decompose;
//   * decomposeLocal produces only the channels the rig reads (all nine for a
//     joint it also drives): no asin/atan2 for an angle nobody reads, no
//     rotation at all for a joint whose rotation is not read;
//   * the animation model of a joint that is not animated is composed only if
//     an animated descendant needs it, and the inverse of a parent's
//     animation model is computed once, not once per animated child;
//   * an animated joint's local is computed once and reused by step 3
//     (parked in its renderModel slot in between);
//   * a helper whose rig-driven channels are all translations takes the
//     bind local's rotation and scale rows (exactly what composeLocal would
//     recompute from the bind channels) and only the new translation row;
//   * the rig runs as a FastProgram (rigc/FastProgram.h) on a frame whose
//     first plugCount floats are the channel array;
//   * an engine whose basis is Maya's (row vectors, Y-up, right-handed)
//     converts nothing at the boundary; any other converts the pose once
//     into scratch and the results in place, with moves and sign flips
//     (rigc/EngineConvention.h).
//
//===----------------------------------------------------------------------===//
#include "rigc/Character.h"

#include "CloneForAvx2.h"

#include "rigc/PlugName.h"
#include "rigc/ThreadPool.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace rigc {

namespace {

uint32_t readU32(std::span<const uint8_t> b, size_t at) {
  return uint32_t(b[at]) | uint32_t(b[at + 1]) << 8 | uint32_t(b[at + 2]) << 16 |
         uint32_t(b[at + 3]) << 24;
}
float readF32(std::span<const uint8_t> b, size_t at) { return std::bit_cast<float>(readU32(b, at)); }

CharacterLoadStatus fail(std::string message) { return CharacterLoadStatus{false, std::move(message)}; }

/// Translation row from Maya units to engine units (a division, not a
/// multiplication by the rounded reciprocal: 10 cm is exactly 0.1f m).
Mat4 toEngineUnits(Mat4 m, float mayaUnitsPerEngineUnit) {
  m[12] /= mayaUnitsPerEngineUnit;
  m[13] /= mayaUnitsPerEngineUnit;
  m[14] /= mayaUnitsPerEngineUnit;
  return m;
}

/// multiply(local, parent) into `out`, where `local` is `rotationRows` with
/// its translation row replaced by (t[0], t[1], t[2], rotationRows[15]), t
/// by value (in registers): the same sums in the same order as multiply (so
/// the same bits), but the translated local is never stored. Storing it takes three 4-byte stores
/// that the multiply's 16-byte row load cannot forward from, a stall that
/// cost more than the whole multiply.
inline void multiplyTranslated(const Mat4 &rotationRows, const std::array<float, 3> t, const Mat4 &parent,
                               Mat4 &out) {
  const Mat4 &a = rotationRows, &b = parent;
  Mat4 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j)
      r[i * 4 + j] = a[i * 4 + 0] * b[0 * 4 + j] + a[i * 4 + 1] * b[1 * 4 + j] +
                     a[i * 4 + 2] * b[2 * 4 + j] + a[i * 4 + 3] * b[3 * 4 + j];
  for (int j = 0; j < 4; ++j)
    r[12 + j] = t[0] * b[0 * 4 + j] + t[1] * b[1 * 4 + j] + t[2] * b[2 * 4 + j] + a[15] * b[3 * 4 + j];
  out = r;
}

/// Channel k (translateX .. scaleZ) of `c`.
inline float channelValue(const JointChannels &c, int k) {
  return k < 3 ? c.translate[k] : k < 6 ? c.rotate[k - 3] : c.scale[k - 6];
}

} // namespace

std::string_view Character::jointName(uint32_t j) const {
  return std::string_view(names_).substr(nameBegin_[j], nameLength_[j]);
}

uint32_t Character::findJoint(std::string_view name) const {
  // A binary search of the joints sorted by name (built at load): a pose
  // names every animated joint, and a scan per name made that quadratic.
  auto it = std::lower_bound(byName_.begin(), byName_.end(), name,
                             [&](uint32_t j, std::string_view n) { return jointName(j) < n; });
  return it != byName_.end() && jointName(*it) == name ? *it : character_format::kNoIndex;
}

size_t Character::scratchFloats() const {
  // The rig's frame (the channel array, constants, temporaries), then per
  // joint 9 channels, an animation model and its inverse, then the pose in
  // Maya's basis when the engine's is another.
  const size_t convertedPose = engine_.hasMayaBasis() ? 0 : size_t(animatedCount()) * 16;
  return size_t(fast_.frameSize()) + size_t(jointCount()) * (9 + 16 + 16) + convertedPose;
}

namespace {

/// The fixed header up to the checksum and the convention, in the order that
/// lets each check trust the one before (as Program::load's): magic and
/// version, endianness, the declared size, the checksum over every other
/// byte, the engine flags, the bind channels' convention.
CharacterLoadStatus checkHeader(std::span<const uint8_t> bytes) {
  using namespace character_format;
  if (bytes.size() < kPreambleSize)
    return fail("the file has " + std::to_string(bytes.size()) + " bytes, fewer than the " +
                std::to_string(kPreambleSize) + " bytes of magic, version and endianness");
  if (std::memcmp(bytes.data(), kMagic, 4) != 0)
    return fail("not a .rigc character file (the magic is not 'RIGC')");
  const uint16_t version = static_cast<uint16_t>(bytes[4] | bytes[5] << 8);
  if (version != kVersion)
    return fail("version " + std::to_string(version) +
                " is not supported (this runtime reads version " + std::to_string(kVersion) + ")");
  if (bytes[6] != 1)
    return fail("endianness flag " + std::to_string(bytes[6]) + " is not 1 (little-endian)");
  if (bytes.size() < kHeaderSize)
    return fail("the file has " + std::to_string(bytes.size()) + " bytes, fewer than the " +
                std::to_string(kHeaderSize) + "-byte header");
  const uint32_t fileSize = readU32(bytes, kFileSizeOffset);
  if (fileSize != bytes.size())
    return fail("the header declares " + std::to_string(fileSize) + " bytes but the file has " +
                std::to_string(bytes.size()) +
                (fileSize > bytes.size() ? ": it is cut short" : ""));
  const uint32_t stored = readU32(bytes, kChecksumOffset);
  const uint32_t computed = format::fileChecksum(bytes, kChecksumOffset);
  if (computed != stored)
    return fail("the file is damaged: its bytes give the checksum " + format::hex32(computed) +
                ", not the " + format::hex32(stored) + " it stores (CRC-32C, at byte 12)");
  if (const uint8_t flags = bytes[kEngineFlagsOffset]; flags & ~engine_flags::kKnown)
    return fail("the engine convention byte (byte 7) is " + std::to_string(flags) +
                "; only its bits 0 (column vectors), 1 (Z-up) and 2 (left-handed) have a meaning");
  std::string message;
  if (!format::checkConvention(format::readConvention(bytes, kConventionOffset), message))
    return fail(message + " (at byte " + std::to_string(kConventionOffset) + ")");
  return CharacterLoadStatus{true, {}};
}

} // namespace

bool checkJointName(std::string_view name, size_t &offset, std::string &message) {
  if (!checkPlugName(name, offset, message)) {
    // Its message, about the joint's name rather than a plug's, and naming
    // the bytes a joint name may hold (a plug name's, less . [ ]).
    if (const size_t at = message.find("plug name"); at <= 6)
      message.replace(at, 4, "joint");
    const std::string_view plugBytes = "; plug names are ASCII letters, digits and _ : | . [ ]";
    if (message.ends_with(plugBytes))
      message.replace(message.size() - plugBytes.size(), plugBytes.size(),
                      "; joint names are ASCII letters, digits and _ : |");
    return false;
  }
  offset = name.find_first_of(".[]");
  if (offset == std::string_view::npos)
    return true;
  message = "joint name '" + std::string(name) + "' has '" + name[offset] + "' at offset " +
            std::to_string(offset) + "; a joint name is a node name, without . [ ]";
  return false;
}

/// Character::load's steps, in the file's order; each reads its part and
/// refuses it, or fills in the character being built.
class CharacterLoader {
public:
  explicit CharacterLoader(std::span<const uint8_t> bytes) : bytes_(bytes) {}

  CharacterLoadStatus load(Character &out) {
    CharacterLoadStatus s = checkHeader(bytes_);
    if (s.ok)
      s = readSections();
    if (s.ok)
      s = loadProgram();
    for (uint32_t j = 0; s.ok && j < jointCount_; ++j)
      s = readJoint(j);
    if (s.ok)
      s = readRemapTable();
    if (s.ok)
      s = checkInputsMapped();
    if (!s.ok)
      return s;
    sortJointsByName();
    buildJob();
    out = std::move(c_);
    return s;
  }

private:
  CharacterLoadStatus readSections();
  CharacterLoadStatus checkPadding(uint64_t begin, uint64_t end) const;
  CharacterLoadStatus loadProgram();
  CharacterLoadStatus readJoint(uint32_t j);
  CharacterLoadStatus readJointName(uint32_t j, size_t at, const std::string &where);
  CharacterLoadStatus readChannelPlugs(uint32_t j, size_t at, const std::string &where);
  CharacterLoadStatus readRemapTable();
  CharacterLoadStatus checkInputsMapped() const;
  void sortJointsByName();
  void buildJob();
  void buildJobJoint(uint32_t j);

  std::span<const uint8_t> bytes_;
  Character c_;
  uint32_t fileSize_ = 0, jointCount_ = 0, animatedCount_ = 0;
  uint32_t namesOffset_ = 0, namesSize_ = 0, rigbOffset_ = 0, rigbSize_ = 0;
  EngineConvention engine_; ///< from byte 7 and the unit scale
  std::vector<uint8_t> plugMapped_; ///< plug -> some joint's channel is it
  std::unordered_map<std::string_view, uint32_t> byName_;
};

/// The header's counts and section offsets: the units, the limits, the
/// sections in order inside the file and zero padding between them.
CharacterLoadStatus CharacterLoader::readSections() {
  using namespace character_format;
  fileSize_ = readU32(bytes_, kFileSizeOffset);
  jointCount_ = readU32(bytes_, kJointCountOffset);
  animatedCount_ = readU32(bytes_, kAnimatedCountOffset);
  namesOffset_ = readU32(bytes_, kNamesOffset);
  namesSize_ = readU32(bytes_, kNamesOffset + 4);
  rigbOffset_ = readU32(bytes_, kProgramOffset);
  rigbSize_ = readU32(bytes_, kProgramOffset + 4);
  const float units = readF32(bytes_, kUnitsOffset);
  if (!(std::isfinite(units) && units > 0))
    return fail("mayaUnitsPerEngineUnit is not a positive finite number");
  engine_ = engineConventionFromFlags(bytes_[kEngineFlagsOffset], units);
  if (jointCount_ > kMaxJoints || animatedCount_ > jointCount_)
    return fail(std::to_string(jointCount_) + " joints and " + std::to_string(animatedCount_) +
                " animated joints exceed the limits (" + std::to_string(kMaxJoints) +
                " joints, no more animated joints than joints)");
  const uint64_t tableEnd =
      kHeaderSize + uint64_t(jointCount_) * kJointRecordSize + uint64_t(animatedCount_) * 4;
  if (tableEnd > namesOffset_ || uint64_t(namesOffset_) + namesSize_ > rigbOffset_ ||
      rigbOffset_ % 4 != 0 || uint64_t(rigbOffset_) + rigbSize_ != fileSize_)
    return fail("the sections are not in order inside the file (joints and remap table end at " +
                std::to_string(tableEnd) + ", names at " + std::to_string(namesOffset_) + "+" +
                std::to_string(namesSize_) + ", program at " + std::to_string(rigbOffset_) + "+" +
                std::to_string(rigbSize_) + ", file " + std::to_string(fileSize_) + ")");
  CharacterLoadStatus s = checkPadding(tableEnd, namesOffset_);
  return s.ok ? checkPadding(uint64_t(namesOffset_) + namesSize_, rigbOffset_) : s;
}

CharacterLoadStatus CharacterLoader::checkPadding(uint64_t begin, uint64_t end) const {
  for (uint64_t i = begin; i < end; ++i)
    if (bytes_[i] != 0)
      return fail("padding byte " + std::to_string(i) + " is not zero");
  return CharacterLoadStatus{true, {}};
}

/// The embedded .rigb, its FastProgram, and the tables the joints fill.
CharacterLoadStatus CharacterLoader::loadProgram() {
  LoadStatus s = Program::load(bytes_.subspan(rigbOffset_, rigbSize_), c_.program_);
  if (!s.ok())
    return fail("the embedded rig program is refused: " + std::string(loadErrorName(s.error)) + ": " +
                s.message);
  c_.fast_ = FastProgram(c_.program_);
  c_.engine_ = engine_;
  c_.basis_ = EngineBasis(engine_);
  c_.names_.assign(reinterpret_cast<const char *>(bytes_.data()) + namesOffset_, namesSize_);
  c_.joints_.resize(jointCount_);
  c_.nameBegin_.resize(jointCount_);
  c_.nameLength_.resize(jointCount_);
  plugMapped_.assign(c_.program_.plugCount(), 0);
  return CharacterLoadStatus{true, {}};
}

/// One joint record: name, parent, animated index, rotate order, bind
/// channels and the plugs of its channels.
CharacterLoadStatus CharacterLoader::readJoint(uint32_t j) {
  using namespace character_format;
  const size_t at = kHeaderSize + size_t(j) * kJointRecordSize;
  const std::string where = "joint " + std::to_string(j) + " (record at byte " + std::to_string(at) + ")";
  if (CharacterLoadStatus s = readJointName(j, at, where); !s.ok)
    return s;
  CharacterJoint &joint = c_.joints_[j];
  const std::string_view name = c_.jointName(j);
  joint.parent = readU32(bytes_, at + 8);
  if (joint.parent != kNoIndex && joint.parent >= j)
    return fail(where + " '" + std::string(name) + "': parent " + std::to_string(joint.parent) +
                " is not an earlier joint");
  joint.animatedIndex = readU32(bytes_, at + 12);
  if (joint.animatedIndex != kNoIndex && joint.animatedIndex >= animatedCount_)
    return fail(where + ": animated index " + std::to_string(joint.animatedIndex) + " is not below the " +
                std::to_string(animatedCount_) + " animated joints");
  if (bytes_[at + 16] > 5 || (bytes_[at + 17] & ~kSegmentScaleCompensate) || bytes_[at + 18] ||
      bytes_[at + 19])
    return fail(where + ": rotate order " + std::to_string(bytes_[at + 16]) +
                " is not 0..5, or flags " + std::to_string(bytes_[at + 17]) +
                " are not 0 or 1, or the reserved bytes are not zero");
  joint.rotateOrder = static_cast<RotateOrder>(bytes_[at + 16]);
  joint.segmentScaleCompensate = bytes_[at + 17] & kSegmentScaleCompensate;
  float values[15];
  for (int k = 0; k < 15; ++k) {
    values[k] = readF32(bytes_, at + 20 + 4 * k);
    if (!std::isfinite(values[k]))
      return fail(where + ": a bind channel is not finite");
  }
  for (int k = 0; k < 3; ++k) {
    joint.bind.translate[k] = values[k];
    joint.bind.rotate[k] = values[3 + k];
    joint.jointOrient[k] = values[6 + k];
    joint.bind.scale[k] = values[9 + k];
    joint.rotateAxis[k] = values[12 + k];
  }
  return readChannelPlugs(j, at, where);
}

/// The joint's name: inside the pool, a valid joint name, used once.
CharacterLoadStatus CharacterLoader::readJointName(uint32_t j, size_t at, const std::string &where) {
  const uint32_t nameBegin = readU32(bytes_, at), nameLength = readU32(bytes_, at + 4);
  if (nameLength == 0 || nameBegin > namesSize_ || nameLength > namesSize_ - nameBegin)
    return fail(where + ": the name is empty or outside the name pool");
  c_.nameBegin_[j] = nameBegin;
  c_.nameLength_[j] = nameLength;
  const std::string_view name = c_.jointName(j);
  size_t bad = 0;
  std::string why;
  if (!checkJointName(name, bad, why))
    return fail(where + ": " + why + " (at byte " + std::to_string(size_t(namesOffset_) + nameBegin + bad) +
                ")");
  if (!byName_.emplace(name, j).second)
    return fail(where + ": the name '" + std::string(name) + "' is used by joint " +
                std::to_string(byName_[name]) + " too");
  return CharacterLoadStatus{true, {}};
}

/// Each channel's plug: none, or the plug "<joint>.<channel>", mapped once.
CharacterLoadStatus CharacterLoader::readChannelPlugs(uint32_t j, size_t at, const std::string &where) {
  using namespace character_format;
  CharacterJoint &joint = c_.joints_[j];
  const uint32_t plugCount = c_.program_.plugCount();
  const std::string prefix = std::string(c_.jointName(j)) + ".";
  for (int ch = 0; ch < 9; ++ch) {
    const uint32_t plug = readU32(bytes_, at + 80 + 4 * ch);
    joint.channelPlug[ch] = plug;
    if (plug == Program::kNoPlug)
      continue;
    if (plug >= plugCount)
      return fail(where + ": the plug of " + kChannelNames[ch] + " is " + std::to_string(plug) +
                  ", not below the program's " + std::to_string(plugCount) + " plugs");
    std::string_view plugName = c_.program_.plugName(plug);
    if (canonicalPlugName(plugName) != prefix + kChannelNames[ch])
      return fail(where + ": the plug of " + kChannelNames[ch] + " is '" + std::string(plugName) +
                  "', not '" + prefix + kChannelNames[ch] + "'");
    if (plugMapped_[plug])
      return fail(where + ": plug '" + std::string(plugName) + "' is mapped twice");
    plugMapped_[plug] = 1;
  }
  return CharacterLoadStatus{true, {}};
}

void CharacterLoader::sortJointsByName() {
  c_.byName_.resize(jointCount_);
  for (uint32_t j = 0; j < jointCount_; ++j)
    c_.byName_[j] = j;
  std::sort(c_.byName_.begin(), c_.byName_.end(),
            [&](uint32_t a, uint32_t b) { return c_.jointName(a) < c_.jointName(b); });
}

/// The remap table: pose matrix k is joint animated_[k], whose animated
/// index is k, and every animated joint is where the table puts it.
CharacterLoadStatus CharacterLoader::readRemapTable() {
  using namespace character_format;
  c_.animated_.resize(animatedCount_);
  for (uint32_t k = 0; k < animatedCount_; ++k) {
    const uint32_t j = readU32(bytes_, kHeaderSize + size_t(jointCount_) * kJointRecordSize + 4 * k);
    if (j >= jointCount_ || c_.joints_[j].animatedIndex != k)
      return fail("remap table entry " + std::to_string(k) + " names joint " + std::to_string(j) +
                  ", which is not a joint whose animated index is " + std::to_string(k));
    c_.animated_[k] = j;
  }
  for (uint32_t j = 0; j < jointCount_; ++j)
    if (c_.joints_[j].animatedIndex != kNoIndex && c_.animated_[c_.joints_[j].animatedIndex] != j)
      return fail("joint " + std::to_string(j) + " is not where the remap table puts its matrix");
  return CharacterLoadStatus{true, {}};
}

/// Every plug the rig reads without writing it is some joint's channel.
CharacterLoadStatus CharacterLoader::checkInputsMapped() const {
  for (uint32_t p = 0; p < c_.program_.plugCount(); ++p)
    if (!c_.program_.isOutput(p) && !plugMapped_[p])
      return fail("the rig reads plug '" + std::string(c_.program_.plugName(p)) +
                  "', which no expression writes and which is no joint's channel");
  return CharacterLoadStatus{true, {}};
}

/// Per-character constants of the job, then which animation models (and
/// their inverses) anything uses: children come after parents, so one
/// backwards sweep propagates the needs up the tree.
void CharacterLoader::buildJob() {
  using character_format::kNoIndex;
  c_.bindLocal_.resize(jointCount_);
  c_.bindModel_.resize(jointCount_);
  c_.inverseBindModel_.resize(jointCount_);
  c_.orient_.resize(jointCount_);
  c_.job_.assign(jointCount_, Character::JobJoint{});
  for (uint32_t j = 0; j < jointCount_; ++j)
    buildJobJoint(j);
  for (uint32_t j = jointCount_; j-- > 0;) {
    const CharacterJoint &joint = c_.joints_[j];
    if (joint.parent == kNoIndex)
      continue;
    Character::JobJoint &parent = c_.job_[joint.parent];
    const bool parentAnimated = c_.joints_[joint.parent].animatedIndex != kNoIndex;
    if (c_.job_[j].needsLocal)
      parent.needsInverse = true;
    if (!parentAnimated && (c_.job_[j].needsLocal || c_.job_[j].needsAnimModel))
      parent.needsAnimModel = true;
    // A compensating child composed or decomposed divides by the parent's
    // current scale, which an animated parent's decomposition must give.
    if (joint.segmentScaleCompensate &&
        (c_.job_[j].localFrom == Character::LocalFrom::DrivenCompose || c_.job_[j].decomposeMask)) {
      parent.needsScale = true;
      if (parentAnimated) {
        parent.decomposeMask |= uint16_t(0x1C0);
        parent.needsLocal = true;
      }
    }
  }
  // bindModel_ was built in Maya's basis (children from parents); the job
  // does not use it, the engine reads it in its own convention.
  if (!engine_.hasMayaBasis())
    c_.basis_.toEngine(c_.bindModel_);
  c_.prepareBatch();
}

/// One joint's bind matrices and what the job does with it.
void CharacterLoader::buildJobJoint(uint32_t j) {
  using namespace character_format;
  using LocalFrom = Character::LocalFrom;
  const CharacterJoint &joint = c_.joints_[j];
  c_.orient_[j] = orientMatrix(joint.jointOrient, joint.rotateAxis);
  const bool compensates = joint.segmentScaleCompensate && joint.parent != kNoIndex;
  const float *parentBindScale = compensates ? c_.joints_[joint.parent].bind.scale : nullptr;
  c_.bindLocal_[j] = toEngineUnits(composeLocal(joint.bind, c_.orient_[j], joint.rotateOrder, parentBindScale),
                                   engine_.mayaUnitsPerEngineUnit);
  c_.bindModel_[j] =
      joint.parent == kNoIndex ? c_.bindLocal_[j] : multiply(c_.bindLocal_[j], c_.bindModel_[joint.parent]);
  c_.inverseBindModel_[j] = inverseAffine(c_.bindModel_[j]);
  Character::JobJoint &job = c_.job_[j];
  for (int ch = 0; ch < 9; ++ch) {
    const uint32_t plug = joint.channelPlug[ch];
    if (plug != Program::kNoPlug)
      (c_.program_.isOutput(plug) ? job.writeMask : job.readMask) |= uint16_t(1u << ch);
  }
  const bool animated = joint.animatedIndex != kNoIndex, driven = job.writeMask != 0;
  // Compensating a parent scale the pose or the rig changes: the bind
  // local's inverse scale no longer holds, so the local is composed.
  const bool parentScaleVaries =
      compensates && (c_.joints_[joint.parent].animatedIndex != kNoIndex ||
                      (c_.job_[joint.parent].writeMask & 0x1C0u) != 0);
  if (!driven && (animated || !parentScaleVaries))
    job.localFrom = animated ? LocalFrom::AnimatedLocal : LocalFrom::Bind;
  else if (!animated && (job.writeMask & ~0x7u) == 0 && !parentScaleVaries)
    job.localFrom = LocalFrom::DrivenTranslate;
  else
    job.localFrom = LocalFrom::DrivenCompose;
  // A driven animated joint is composed from all nine channels (the
  // unwritten ones from its animated local); an undriven one only needs
  // the channels the rig reads.
  if (animated)
    job.decomposeMask = driven ? uint16_t(kAllChannels) : job.readMask;
  job.needsLocal = animated && (job.decomposeMask != 0 || !driven);
}

CharacterLoadStatus Character::load(std::span<const uint8_t> bytes, Character &out) {
  out = Character();
  return CharacterLoader(bytes).load(out);
}

bool Character::evaluate(std::span<const Mat4> animPose, std::span<Mat4> renderModel,
                         std::span<Mat4> skinning, std::span<float> scratch) const {
  const uint32_t n = jointCount();
  if (animPose.size() < animatedCount() || renderModel.size() < n ||
      (!skinning.empty() && skinning.size() < n) || scratch.size() < scratchFloats())
    return false;
  if (engine_.hasMayaBasis()) {
    evaluateInMayaBasis(animPose, renderModel, skinning, scratch);
    return true;
  }
  // The boundary: the pose into Maya's basis (after everything else the
  // scratch holds), the results back into the engine's, in place. Each is
  // a conjugation, so products such as skinning convert as wholes.
  const std::span<Mat4> mayaPose(
      reinterpret_cast<Mat4 *>(scratch.data() + scratchFloats()) - animatedCount(), animatedCount());
  basis_.toMaya(animPose.first(animatedCount()), mayaPose);
  evaluateInMayaBasis(mayaPose, renderModel, skinning, scratch);
  basis_.toEngine(renderModel.first(n));
  if (!skinning.empty())
    basis_.toEngine(skinning.first(n));
  return true;
}

RIGC_CLONE_FOR_AVX2 void Character::evaluateInMayaBasis(std::span<const Mat4> animPose, std::span<Mat4> renderModel,
                                    std::span<Mat4> skinning, std::span<float> scratch) const {
  using character_format::kNoIndex;
  const uint32_t n = jointCount();
  std::span<float> frame = scratch.first(fast_.frameSize());
  std::span<float> channels = frame.first(program_.plugCount());
  float *jointChannels = scratch.data() + fast_.frameSize();
  Mat4 *animModel = reinterpret_cast<Mat4 *>(jointChannels + size_t(n) * 9);
  Mat4 *inverseAnimModel = animModel + n;
  static_assert(sizeof(Mat4) == 16 * sizeof(float) && alignof(Mat4) == alignof(float));
  // The scale a compensating joint divides out: its parent's channels as
  // this job has them (step 1 stores them, step 3 updates a composed parent's
  // before its children, parent-first).
  auto parentScaleOf = [&](uint32_t j) -> const float * {
    const CharacterJoint &joint = joints_[j];
    return joint.segmentScaleCompensate && joint.parent != kNoIndex
               ? jointChannels + size_t(joint.parent) * 9 + 6
               : nullptr;
  };
  auto animationModel = [&](uint32_t j) -> const Mat4 & {
    const uint32_t k = joints_[j].animatedIndex;
    return k != kNoIndex ? animPose[k] : animModel[j];
  };

  // 1. Into Maya space, parent-first: the animation models something uses
  // (an animated joint's is its pose matrix), the inverses its animated
  // children need, each animated joint's local (kept in renderModel[j] until
  // step 3 replaces it by the render model) and the channels it gives.
  for (uint32_t j = 0; j < n; ++j) {
    const CharacterJoint &joint = joints_[j];
    const JobJoint &job = job_[j];
    if (job.needsAnimModel)
      animModel[j] = joint.parent == kNoIndex ? bindLocal_[j]
                                              : multiply(bindLocal_[j], animationModel(joint.parent));
    if (job.needsInverse)
      inverseAnimModel[j] = inverseAffine(animationModel(j));
    // Most helpers: nothing read, nothing to decompose or keep.
    if (!job.readMask && !job.needsLocal && job.localFrom != LocalFrom::DrivenCompose &&
        !job.needsScale)
      continue;
    JointChannels ch = joint.bind;
    if (job.needsLocal) {
      // The local goes straight to where it is kept (or to a temporary) and
      // is decomposed from there: a copy of it would be read back wider than
      // it was stored, which stalls. The translation channels are taken here,
      // times the units (engine units to Maya's).
      const Mat4 &model = animPose[joint.animatedIndex];
      Mat4 temporary;
      Mat4 &local = job.localFrom == LocalFrom::AnimatedLocal ? renderModel[j] : temporary;
      local = joint.parent == kNoIndex ? model : multiply(model, inverseAnimModel[joint.parent]);
      if (job.decomposeMask) {
        decomposeLocal(local, orient_[j], joint.rotateOrder, job.decomposeMask & ~7u, ch, parentScaleOf(j));
        for (int k = 0; k < 3; ++k)
          if (job.decomposeMask >> k & 1)
            ch.translate[k] = local[12 + k] * engine_.mayaUnitsPerEngineUnit;
      }
    }
    // Only the channels the rig reads go into the channel array (outputs are
    // set from their init values below); a composed joint keeps all nine.
    // Channel by channel, not through a copied float[9]: decomposeLocal has
    // just stored them one by one, and a wider reload could not be forwarded
    // from those stores (a stall as long as the decomposition's arithmetic).
    for (unsigned mask = job.readMask; mask; mask &= mask - 1) {
      const int k = std::countr_zero(mask);
      channels[joint.channelPlug[k]] = channelValue(ch, k);
    }
    if (job.localFrom == LocalFrom::DrivenCompose)
      for (int k = 0; k < 9; ++k)
        jointChannels[size_t(j) * 9 + k] = channelValue(ch, k);
    else if (job.needsScale)
      for (int k = 6; k < 9; ++k)
        jointChannels[size_t(j) * 9 + k] = channelValue(ch, k);
  }

  // 2. The rig: outputs start at their init values, then every expression in
  // order. The frame is initialized every job (constants included), since the
  // caller may reuse scratch for another character between jobs.
  fast_.initializeFrame(frame);
  fast_.evaluate(frame);

  // 3. Out of Maya space, parent-first.
  const float units = engine_.mayaUnitsPerEngineUnit;
  for (uint32_t j = 0; j < n; ++j) {
    const CharacterJoint &joint = joints_[j];
    const JobJoint &job = job_[j];
    // The local is multiplied where it lies (the bind local, or the
    // animated local parked in renderModel[j]), not first copied into one
    // variable for every case: with the copy the compiler kept half of it
    // in scalar registers across the switch and multiplied at half width,
    // spilling the parent's rows (about 40 instructions more per joint).
    Mat4 built;
    const Mat4 *local = &built;
    switch (job.localFrom) {
    case LocalFrom::Bind:
      local = &bindLocal_[j];
      break;
    case LocalFrom::AnimatedLocal:
      local = &renderModel[j];
      break;
    case LocalFrom::DrivenTranslate: {
      // composeLocal writes the translate channels into 12..14 and
      // toEngineUnits divides them; the unwritten ones are the bind
      // translation, already divided in bindLocal_. Three values, not an
      // array filled by a loop: stored element by element and read back as
      // a row, the array stalled the multiply.
      const Mat4 &bind = bindLocal_[j];
      auto translation = [&](int k) {
        return job.writeMask >> k & 1 ? channels[joint.channelPlug[k]] / units : bind[12 + k];
      };
      const std::array<float, 3> t = {translation(0), translation(1), translation(2)};
      if (joint.parent != kNoIndex) {
        multiplyTranslated(bind, t, renderModel[joint.parent], renderModel[j]);
        if (!skinning.empty())
          skinning[j] = multiply(inverseBindModel_[j], renderModel[j]);
        continue;
      }
      built = bind;
      built[12] = t[0];
      built[13] = t[1];
      built[14] = t[2];
      break;
    }
    case LocalFrom::DrivenCompose: {
      float *mine = jointChannels + size_t(j) * 9;
      for (unsigned mask = job.writeMask; mask; mask &= mask - 1) {
        const int k = std::countr_zero(mask);
        mine[k] = channels[joint.channelPlug[k]];
      }
      JointChannels ch;
      for (int k = 0; k < 3; ++k) {
        ch.translate[k] = mine[k];
        ch.rotate[k] = mine[3 + k];
        ch.scale[k] = mine[6 + k];
      }
      built = toEngineUnits(composeLocal(ch, orient_[j], joint.rotateOrder, parentScaleOf(j)), units);
      break;
    }
    }
    renderModel[j] = joint.parent == kNoIndex ? *local : multiply(*local, renderModel[joint.parent]);
    if (!skinning.empty())
      skinning[j] = multiply(inverseBindModel_[j], renderModel[j]);
  }
}

void evaluateBatch(ThreadPool &pool, std::span<PoseJob> jobs) {
  pool.parallelFor(jobs.size(), [jobs](size_t i) {
    PoseJob &job = jobs[i];
    job.ok = job.character != nullptr &&
             job.character->evaluate(job.animPose, job.renderModel, job.skinning, job.scratch);
  });
}

} // namespace rigc
