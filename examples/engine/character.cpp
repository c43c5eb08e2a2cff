//===- character.cpp - the pose job: a whole character, matrices in and out ===//
//
// The runtime step of the seed talk for one character, with the installed
// package only (<rigc/Character.h>): a .rigc holds the render skeleton, the
// animation-to-render remap table, the units and the rig program
// (`rigc pose RIG.json --write-character CHAR.rigc`, a build step in
// CMakeLists.txt). Each frame, after animation blending and before skinning,
// Character::evaluate takes the animation pose as model-space matrices, turns
// what the expressions read into Maya-space channels, runs the rig (on the
// FastProgram it made at load) and writes the render pose's model matrices.
// It allocates nothing and takes no lock: the engine owns every buffer, and
// one loaded Character serves any number of concurrent jobs.
//
//   rig-character CHAR.rigc POSE.txt
//
// POSE.txt holds one line per animated joint: its name and its model matrix,
// 16 numbers, row-major, engine units (`#` starts a comment). Printed: every
// channel the rig wrote (Maya units, degrees), then each render joint's
// model-space position, in skeleton order.
//
//===----------------------------------------------------------------------===//
#include <rigc/Character.h>

#include <charconv>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::string shortest(float value) {
  char buffer[32];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

/// Reads and verifies the .rigc at `path`; false after a message.
bool loadCharacter(const char *path, rigc::Character &character) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << path << ": error: cannot read the character\n";
    return false;
  }
  std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  rigc::CharacterLoadStatus status = rigc::Character::load(bytes, character);
  if (!status.ok) {
    std::cerr << path << ": error: " << status.message << "\n";
    return false;
  }
  return true; // the Character copied what it keeps: `bytes` may go
}

/// Fills `pose` (one matrix per animated joint, in the character's order)
/// from the file at `path`; false after a message when a line is malformed,
/// names no animated joint, or an animated joint has no line.
bool readPose(const char *path, const rigc::Character &character, std::vector<rigc::Mat4> &pose) {
  std::ifstream in(path);
  if (!in) {
    std::cerr << path << ": error: cannot read the pose\n";
    return false;
  }
  // Animated joint k is render joint animatedJoint(k); map back once.
  std::vector<uint32_t> poseIndex(character.jointCount(), rigc::character_format::kNoIndex);
  for (uint32_t k = 0; k < character.animatedCount(); ++k)
    poseIndex[character.animatedJoint(k)] = k;
  std::vector<bool> given(character.animatedCount(), false);
  pose.assign(character.animatedCount(), rigc::Mat4{});
  std::string line;
  for (unsigned lineNumber = 1; std::getline(in, line); ++lineNumber) {
    std::istringstream words(line.substr(0, line.find('#')));
    std::string joint;
    if (!(words >> joint))
      continue; // blank or comment
    uint32_t j = character.findJoint(joint);
    if (j == rigc::character_format::kNoIndex || poseIndex[j] == rigc::character_format::kNoIndex) {
      std::cerr << path << ":" << lineNumber << ": error: '" << joint
                << "' is not an animated joint of the character\n";
      return false;
    }
    rigc::Mat4 &matrix = pose[poseIndex[j]];
    for (float &element : matrix)
      if (!(words >> element)) {
        std::cerr << path << ":" << lineNumber << ": error: expected the joint's name and 16 numbers\n";
        return false;
      }
    given[poseIndex[j]] = true;
  }
  for (uint32_t k = 0; k < character.animatedCount(); ++k)
    if (!given[k]) {
      std::cerr << path << ": error: no matrix for the animated joint '"
                << character.jointName(character.animatedJoint(k)) << "'\n";
      return false;
    }
  return true;
}

} // namespace

int main(int argc, char **argv) {
  if (argc != 3) {
    std::cerr << "usage: rig-character CHAR.rigc POSE.txt\n";
    return 2;
  }
  // Once, at level load.
  rigc::Character character;
  if (!loadCharacter(argv[1], character))
    return 1;
  const rigc::Program &rig = character.program();
  std::cout << "character " << argv[1] << ": " << character.jointCount() << " joints ("
            << character.animatedCount() << " animated), " << rig.expressionCount()
            << " expressions\n";

  // Once per character instance: the buffers the job writes.
  std::vector<rigc::Mat4> renderModel(character.jointCount());
  std::vector<float> scratch(character.scratchFloats());

  // Per frame: the animation pose in, the render pose out.
  std::vector<rigc::Mat4> pose;
  if (!readPose(argv[2], character, pose))
    return 1;
  if (!character.evaluate(pose, renderModel, {}, scratch)) {
    std::cerr << "error: a buffer is too small for the job\n"; // not with the sizes above
    return 1;
  }
  // The job's scratch begins with the channel array the rig ran on.
  for (uint32_t plug = 0; plug < rig.plugCount(); ++plug)
    if (rig.isOutput(plug))
      std::cout << rig.plugName(plug) << " = " << shortest(scratch[plug]) << "\n";
  for (uint32_t j = 0; j < character.jointCount(); ++j) {
    const rigc::Mat4 &m = renderModel[j];
    std::cout << character.jointName(j) << " at " << shortest(m[12]) << " " << shortest(m[13])
              << " " << shortest(m[14]) << "\n";
  }
  return 0;
}
