//===- main.cpp - a minimal engine loop around the rigc runtime -------------===//
//
// What an engine does with a compiled rig, using nothing but the installed
// rigc package (find_package(rigc), rigc::runtime, <rigc/FastProgram.h>):
//
//   1. at load: Program::load verifies the .rigb (a bad or newer file is
//      refused with a message, never evaluated) and copies what it needs, so
//      the file's bytes can go; FastProgram translates the verified program
//      once into the register code the frame loop runs (the same results as
//      Program's two VMs bit for bit, about 13 times faster than
//      Program::evaluateIterative on a 134-expression character,
//      docs/performance.md);
//   2. each frame, after animation blending: write the animation pose into
//      the channel array (the first plugCount() floats of the FastProgram's
//      frame, one per plug of the rig), run the rig, and read the render pose
//      (every plug an expression writes) back out. Nothing allocates.
//
//   rig-engine RIG.rigb POSE.txt
//
// POSE.txt holds the animation pose, one `Plug.attribute value` per line
// (`#` starts a comment); plugs the rig does not read are reported and
// skipped. The render pose is printed as `Plug.attribute = value`, sorted by
// plug name, with the shortest decimal that reads back as the same float.
//
//===----------------------------------------------------------------------===//
#include <rigc/FastProgram.h>
#include <rigc/Program.h>

#include <charconv>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <span>
#include <sstream>
#include <string>
#include <vector>

namespace {

bool readFile(const char *path, std::vector<uint8_t> &bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return false;
  bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

std::string shortest(float value) {
  char buffer[32];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

/// Writes the pose in `path` into `channels` (indexed by plug); false (after a
/// message) when the file cannot be read or a line is not `plug number`.
bool applyPose(const char *path, const rigc::Program &rig, std::span<float> channels) {
  std::ifstream in(path);
  if (!in) {
    std::cerr << path << ": error: cannot read the pose\n";
    return false;
  }
  std::string line;
  for (unsigned lineNumber = 1; std::getline(in, line); ++lineNumber) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string plug;
    float value = 0;
    if (!(words >> plug))
      continue; // blank or comment
    if (!(words >> value)) {
      std::cerr << path << ":" << lineNumber << ": error: expected 'Plug.attribute value'\n";
      return false;
    }
    uint32_t index = rig.findPlug(plug);
    if (index == rigc::Program::kNoPlug)
      std::cerr << path << ":" << lineNumber << ": note: the rig does not read '" << plug << "'\n";
    else if (rig.isOutput(index))
      std::cerr << path << ":" << lineNumber << ": note: '" << plug
                << "' is written by the rig; the value is ignored\n";
    else
      channels[index] = value;
  }
  return true;
}

/// Reads and verifies the .rigb at `path` into `rig`; false after a message.
bool loadRig(const char *path, rigc::Program &rig) {
  std::vector<uint8_t> bytes;
  if (!readFile(path, bytes)) {
    std::cerr << path << ": error: cannot read the rig\n";
    return false;
  }
  rigc::LoadStatus status = rigc::Program::load(bytes, rig);
  if (!status.ok()) {
    std::cerr << path << ": error: " << rigc::loadErrorName(status.error) << ": "
              << status.message << "\n";
    return false;
  }
  return true; // the Program copied what it keeps: `bytes` may go
}

} // namespace

int main(int argc, char **argv) {
  if (argc != 3) {
    std::cerr << "usage: rig-engine RIG.rigb POSE.txt\n";
    return 2;
  }
  // Once, at level load.
  rigc::Program rig;
  if (!loadRig(argv[1], rig))
    return 1;
  const rigc::FastProgram fast(rig); // shared by every character using this rig
  std::cout << "rig " << argv[1] << ": " << rig.expressionCount() << " expressions, "
            << rig.plugCount() << " plugs\n";

  // Once per character instance: its frame (channels, then the rig's
  // constants and temporaries), which the engine owns.
  std::vector<float> frame(fast.frameSize());
  fast.initializeFrame(frame);
  std::span<float> channels(frame.data(), rig.plugCount());

  // Per frame: animation pose in, rig, render pose out.
  if (!applyPose(argv[2], rig, channels))
    return 1;
  fast.evaluate(frame);
  for (uint32_t plug = 0; plug < rig.plugCount(); ++plug)
    if (rig.isOutput(plug))
      std::cout << rig.plugName(plug) << " = " << shortest(channels[plug]) << "\n";
  return 0;
}
