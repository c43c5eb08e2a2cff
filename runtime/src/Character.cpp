//===- Character.cpp - the .rigc loader and the pose job --------------------===//
//
// The loader reads the layout of docs/rig-format.md with explicit bounds
// checks before every read, sizes nothing from a count before checking the
// count fits in the bytes left, hands the embedded .rigb to Program::load,
// and then checks the skeleton against the program: each channel's plug must
// be the plug named "<joint>.<channel>" (long or short Maya name), and every
// plug the rig reads without writing it must be some joint's channel, so no
// channel is ever left undefined. Everything the job needs per frame that
// does not depend on the pose (bind locals, bind models and their inverses,
// which animated joints need channels) is computed here, once.
//
//===----------------------------------------------------------------------===//
#include "rigc/Character.h"

#include "rigc/ThreadPool.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace rigc {

namespace {

constexpr const char *kShortChannelNames[9] = {"tx", "ty", "tz", "rx", "ry", "rz", "sx", "sy", "sz"};

uint32_t readU32(std::span<const uint8_t> b, size_t at) {
  return uint32_t(b[at]) | uint32_t(b[at + 1]) << 8 | uint32_t(b[at + 2]) << 16 |
         uint32_t(b[at + 3]) << 24;
}
float readF32(std::span<const uint8_t> b, size_t at) { return std::bit_cast<float>(readU32(b, at)); }

CharacterLoadStatus fail(std::string message) { return CharacterLoadStatus{false, std::move(message)}; }

/// Translation row from engine units to Maya units.
Mat4 toMayaUnits(Mat4 m, float mayaUnitsPerEngineUnit) {
  m[12] *= mayaUnitsPerEngineUnit;
  m[13] *= mayaUnitsPerEngineUnit;
  m[14] *= mayaUnitsPerEngineUnit;
  return m;
}
/// Translation row from Maya units to engine units (a division, not a
/// multiplication by the rounded reciprocal: 10 cm is exactly 0.1f m).
Mat4 toEngineUnits(Mat4 m, float mayaUnitsPerEngineUnit) {
  m[12] /= mayaUnitsPerEngineUnit;
  m[13] /= mayaUnitsPerEngineUnit;
  m[14] /= mayaUnitsPerEngineUnit;
  return m;
}

} // namespace

std::string_view Character::jointName(uint32_t j) const {
  return std::string_view(names_).substr(nameBegin_[j], nameLength_[j]);
}

uint32_t Character::findJoint(std::string_view name) const {
  for (uint32_t j = 0; j < jointCount(); ++j)
    if (jointName(j) == name)
      return j;
  return character_format::kNoIndex;
}

size_t Character::scratchFloats() const {
  return size_t(program_.plugCount()) + size_t(jointCount()) * (9 + 16);
}

CharacterLoadStatus Character::load(std::span<const uint8_t> bytes, Character &out) {
  using namespace character_format;
  out = Character();
  if (bytes.size() < kHeaderSize)
    return fail("the file has " + std::to_string(bytes.size()) + " bytes, fewer than the " +
                std::to_string(kHeaderSize) + "-byte header");
  if (std::memcmp(bytes.data(), kMagic, 4) != 0)
    return fail("not a .rigc character file (the magic is not 'RIGC')");
  const uint16_t version = static_cast<uint16_t>(bytes[4] | bytes[5] << 8);
  if (version != kVersion)
    return fail("version " + std::to_string(version) +
                " is not supported (this runtime reads version " + std::to_string(kVersion) + ")");
  if (bytes[6] != 1)
    return fail("endianness flag " + std::to_string(bytes[6]) + " is not 1 (little-endian)");
  if (bytes[7] != 0)
    return fail("the reserved header byte is not zero");
  const uint32_t fileSize = readU32(bytes, 8), jointCount = readU32(bytes, 12),
                 animatedCount = readU32(bytes, 16), namesOffset = readU32(bytes, 24),
                 namesSize = readU32(bytes, 28), rigbOffset = readU32(bytes, 32),
                 rigbSize = readU32(bytes, 36);
  const float units = readF32(bytes, 20);
  if (fileSize != bytes.size())
    return fail("the header declares " + std::to_string(fileSize) + " bytes but the file has " +
                std::to_string(bytes.size()));
  if (!(std::isfinite(units) && units > 0))
    return fail("mayaUnitsPerEngineUnit is not a positive finite number");
  if (jointCount > kMaxJoints || animatedCount > jointCount)
    return fail(std::to_string(jointCount) + " joints and " + std::to_string(animatedCount) +
                " animated joints exceed the limits (" + std::to_string(kMaxJoints) +
                " joints, no more animated joints than joints)");
  const uint64_t tableEnd =
      kHeaderSize + uint64_t(jointCount) * kJointRecordSize + uint64_t(animatedCount) * 4;
  if (tableEnd > namesOffset || uint64_t(namesOffset) + namesSize > rigbOffset ||
      rigbOffset % 4 != 0 || uint64_t(rigbOffset) + rigbSize != fileSize)
    return fail("the sections are not in order inside the file (joints and remap table end at " +
                std::to_string(tableEnd) + ", names at " + std::to_string(namesOffset) + "+" +
                std::to_string(namesSize) + ", program at " + std::to_string(rigbOffset) + "+" +
                std::to_string(rigbSize) + ", file " + std::to_string(fileSize) + ")");
  for (uint64_t i = tableEnd; i < namesOffset; ++i)
    if (bytes[i] != 0)
      return fail("padding byte " + std::to_string(i) + " is not zero");
  for (uint64_t i = uint64_t(namesOffset) + namesSize; i < rigbOffset; ++i)
    if (bytes[i] != 0)
      return fail("padding byte " + std::to_string(i) + " is not zero");

  Character c;
  {
    LoadStatus s = Program::load(bytes.subspan(rigbOffset, rigbSize), c.program_);
    if (!s.ok())
      return fail("the embedded rig program is refused: " + std::string(loadErrorName(s.error)) +
                  ": " + s.message);
  }
  c.mayaUnitsPerEngineUnit_ = units;
  c.names_.assign(reinterpret_cast<const char *>(bytes.data()) + namesOffset, namesSize);
  c.joints_.resize(jointCount);
  c.nameBegin_.resize(jointCount);
  c.nameLength_.resize(jointCount);
  const uint32_t plugCount = c.program_.plugCount();
  std::vector<uint8_t> plugMapped(plugCount, 0);
  std::unordered_map<std::string_view, uint32_t> byName;
  for (uint32_t j = 0; j < jointCount; ++j) {
    const size_t at = kHeaderSize + size_t(j) * kJointRecordSize;
    const std::string where = "joint " + std::to_string(j) + " (record at byte " +
                              std::to_string(at) + ")";
    CharacterJoint &joint = c.joints_[j];
    const uint32_t nameBegin = readU32(bytes, at), nameLength = readU32(bytes, at + 4);
    if (nameLength == 0 || nameBegin > namesSize || nameLength > namesSize - nameBegin)
      return fail(where + ": the name is empty or outside the name pool");
    c.nameBegin_[j] = nameBegin;
    c.nameLength_[j] = nameLength;
    std::string_view name = c.jointName(j);
    if (name.find('.') != std::string_view::npos)
      return fail(where + ": the name '" + std::string(name) + "' contains '.'");
    if (!byName.emplace(name, j).second)
      return fail(where + ": the name '" + std::string(name) + "' is used by joint " +
                  std::to_string(byName[name]) + " too");
    joint.parent = readU32(bytes, at + 8);
    if (joint.parent != kNoIndex && joint.parent >= j)
      return fail(where + " '" + std::string(name) + "': parent " + std::to_string(joint.parent) +
                  " is not an earlier joint");
    joint.animatedIndex = readU32(bytes, at + 12);
    if (joint.animatedIndex != kNoIndex && joint.animatedIndex >= animatedCount)
      return fail(where + ": animated index " + std::to_string(joint.animatedIndex) +
                  " is not below the " + std::to_string(animatedCount) + " animated joints");
    if (bytes[at + 16] > 5 || bytes[at + 17] || bytes[at + 18] || bytes[at + 19])
      return fail(where + ": rotate order " + std::to_string(bytes[at + 16]) +
                  " is not 0..5 or the reserved bytes are not zero");
    joint.rotateOrder = static_cast<RotateOrder>(bytes[at + 16]);
    float values[12];
    for (int k = 0; k < 12; ++k) {
      values[k] = readF32(bytes, at + 20 + 4 * k);
      if (!std::isfinite(values[k]))
        return fail(where + ": a bind channel is not finite");
    }
    for (int k = 0; k < 3; ++k) {
      joint.bind.translate[k] = values[k];
      joint.bind.rotate[k] = values[3 + k];
      joint.jointOrient[k] = values[6 + k];
      joint.bind.scale[k] = values[9 + k];
    }
    for (int ch = 0; ch < 9; ++ch) {
      const uint32_t plug = readU32(bytes, at + 68 + 4 * ch);
      joint.channelPlug[ch] = plug;
      if (plug == Program::kNoPlug)
        continue;
      if (plug >= plugCount)
        return fail(where + ": the plug of " + kChannelNames[ch] + " is " + std::to_string(plug) +
                    ", not below the program's " + std::to_string(plugCount) + " plugs");
      std::string_view plugName = c.program_.plugName(plug);
      const std::string prefix = std::string(name) + ".";
      if (plugName != prefix + kChannelNames[ch] && plugName != prefix + kShortChannelNames[ch])
        return fail(where + ": the plug of " + kChannelNames[ch] + " is '" +
                    std::string(plugName) + "', not '" + prefix + kChannelNames[ch] + "'");
      if (plugMapped[plug])
        return fail(where + ": plug '" + std::string(plugName) + "' is mapped twice");
      plugMapped[plug] = 1;
    }
  }
  c.animated_.resize(animatedCount);
  for (uint32_t k = 0; k < animatedCount; ++k) {
    const uint32_t j = readU32(bytes, kHeaderSize + size_t(jointCount) * kJointRecordSize + 4 * k);
    if (j >= jointCount || c.joints_[j].animatedIndex != k)
      return fail("remap table entry " + std::to_string(k) + " names joint " + std::to_string(j) +
                  ", which is not a joint whose animated index is " + std::to_string(k));
    c.animated_[k] = j;
  }
  for (uint32_t j = 0; j < jointCount; ++j)
    if (c.joints_[j].animatedIndex != kNoIndex &&
        c.animated_[c.joints_[j].animatedIndex] != j)
      return fail("joint " + std::to_string(j) + " is not where the remap table puts its matrix");
  for (uint32_t p = 0; p < plugCount; ++p)
    if (!c.program_.isOutput(p) && !plugMapped[p])
      return fail("the rig reads plug '" + std::string(c.program_.plugName(p)) +
                  "', which no expression writes and which is no joint's channel");

  // Per-character constants of the job.
  c.bindLocal_.resize(jointCount);
  c.bindModel_.resize(jointCount);
  c.inverseBindModel_.resize(jointCount);
  c.needsChannels_.assign(jointCount, 0);
  c.driven_.assign(jointCount, 0);
  for (uint32_t j = 0; j < jointCount; ++j) {
    const CharacterJoint &joint = c.joints_[j];
    c.bindLocal_[j] =
        toEngineUnits(composeLocal(joint.bind, joint.jointOrient, joint.rotateOrder), units);
    c.bindModel_[j] = joint.parent == kNoIndex ? c.bindLocal_[j]
                                                : multiply(c.bindLocal_[j], c.bindModel_[joint.parent]);
    c.inverseBindModel_[j] = inverseAffine(c.bindModel_[j]);
    bool reads = false, driven = false;
    for (uint32_t plug : joint.channelPlug) {
      if (plug == Program::kNoPlug)
        continue;
      (c.program_.isOutput(plug) ? driven : reads) = true;
    }
    c.driven_[j] = driven;
    c.needsChannels_[j] = joint.animatedIndex != kNoIndex && (reads || driven);
  }
  out = std::move(c);
  return CharacterLoadStatus{true, {}};
}

bool Character::evaluate(std::span<const Mat4> animPose, std::span<Mat4> renderModel,
                         std::span<Mat4> skinning, std::span<float> scratch) const {
  using character_format::kNoIndex;
  const uint32_t n = jointCount();
  if (animPose.size() < animatedCount() || renderModel.size() < n ||
      (!skinning.empty() && skinning.size() < n) || scratch.size() < scratchFloats())
    return false;
  std::span<float> channels = scratch.first(program_.plugCount());
  float *jointChannels = scratch.data() + program_.plugCount();
  Mat4 *animModel = reinterpret_cast<Mat4 *>(jointChannels + size_t(n) * 9);
  static_assert(sizeof(Mat4) == 16 * sizeof(float) && alignof(Mat4) == alignof(float));

  auto animatedLocal = [&](uint32_t j) {
    const CharacterJoint &joint = joints_[j];
    const Mat4 &model = animPose[joint.animatedIndex];
    return joint.parent == kNoIndex ? model : multiply(model, inverseAffine(animModel[joint.parent]));
  };

  // 1. Into Maya space: animation models parent-first, then channels, lazily.
  for (uint32_t j = 0; j < n; ++j) {
    const CharacterJoint &joint = joints_[j];
    if (joint.animatedIndex != kNoIndex)
      animModel[j] = animPose[joint.animatedIndex];
    else
      animModel[j] = joint.parent == kNoIndex ? bindLocal_[j] : multiply(bindLocal_[j], animModel[joint.parent]);
    JointChannels ch = joint.bind;
    if (needsChannels_[j])
      ch = decomposeLocal(toMayaUnits(animatedLocal(j), mayaUnitsPerEngineUnit_), joint.jointOrient,
                          joint.rotateOrder);
    float *out = jointChannels + size_t(j) * 9;
    for (int k = 0; k < 3; ++k) {
      out[k] = ch.translate[k];
      out[3 + k] = ch.rotate[k];
      out[6 + k] = ch.scale[k];
    }
    for (int k = 0; k < 9; ++k)
      if (joint.channelPlug[k] != Program::kNoPlug)
        channels[joint.channelPlug[k]] = out[k];
  }

  // 2. The rig: outputs start at their init values, then every expression in order.
  program_.initializeChannels(channels);
  program_.evaluateRecursive(channels);

  // 3. Out of Maya space, parent-first.
  for (uint32_t j = 0; j < n; ++j) {
    const CharacterJoint &joint = joints_[j];
    Mat4 local;
    if (driven_[j]) {
      float *mine = jointChannels + size_t(j) * 9;
      for (int k = 0; k < 9; ++k)
        if (joint.channelPlug[k] != Program::kNoPlug && program_.isOutput(joint.channelPlug[k]))
          mine[k] = channels[joint.channelPlug[k]];
      JointChannels ch;
      for (int k = 0; k < 3; ++k) {
        ch.translate[k] = mine[k];
        ch.rotate[k] = mine[3 + k];
        ch.scale[k] = mine[6 + k];
      }
      local = toEngineUnits(composeLocal(ch, joint.jointOrient, joint.rotateOrder),
                            mayaUnitsPerEngineUnit_);
    } else if (joint.animatedIndex != kNoIndex) {
      local = animatedLocal(j);
    } else {
      local = bindLocal_[j];
    }
    renderModel[j] = joint.parent == kNoIndex ? local : multiply(local, renderModel[joint.parent]);
    if (!skinning.empty())
      skinning[j] = multiply(renderModel[j], inverseBindModel_[j]);
  }
  return true;
}

void evaluateBatch(ThreadPool &pool, std::span<PoseJob> jobs) {
  pool.parallelFor(jobs.size(), [jobs](size_t i) {
    PoseJob &job = jobs[i];
    job.ok = job.character != nullptr &&
             job.character->evaluate(job.animPose, job.renderModel, job.skinning, job.scratch);
  });
}

} // namespace rigc
