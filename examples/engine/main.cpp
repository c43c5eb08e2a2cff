//===- main.cpp - a minimal engine loop around the rigc runtime -------------===//
//
// What an engine does with a compiled rig, using nothing but the installed
// rigc package (find_package(rigc), rigc::runtime, <rigc/Program.h>):
//
//   1. load the .rigb once (Program::load verifies it; a bad or newer file is
//      refused with a message, never evaluated);
//   2. each frame, after animation blending: write the animation pose into
//      the channel array (one float per plug of the rig), run the rig, and
//      read the render pose (every plug an expression writes) back out.
//
//   rig-engine RIG.rigb POSE.txt
//
// POSE.txt holds the animation pose, one `Plug.attribute value` per line
// (`#` starts a comment); plugs the rig does not read are reported and
// skipped. The render pose is printed as `Plug.attribute = value`, sorted by
// plug name, with the shortest decimal that reads back as the same float.
//
//===----------------------------------------------------------------------===//
#include <rigc/Program.h>

#include <charconv>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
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

/// Writes the pose in `path` into `channels`; false (after a message) when
/// the file cannot be read or a line is not `plug number`.
bool applyPose(const char *path, const rigc::Program &rig, std::vector<float> &channels) {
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

} // namespace

int main(int argc, char **argv) {
  if (argc != 3) {
    std::cerr << "usage: rig-engine RIG.rigb POSE.txt\n";
    return 2;
  }
  std::vector<uint8_t> bytes;
  if (!readFile(argv[1], bytes)) {
    std::cerr << argv[1] << ": error: cannot read the rig\n";
    return 1;
  }
  // Load once, at level load.
  rigc::Program rig;
  rigc::LoadStatus status = rigc::Program::load(bytes, rig);
  if (!status.ok()) {
    std::cerr << argv[1] << ": error: " << rigc::loadErrorName(status.error) << ": "
              << status.message << "\n";
    return 1;
  }
  std::cout << "rig " << argv[1] << ": " << rig.expressionCount() << " expressions, "
            << rig.plugCount() << " plugs\n";

  // Per frame: animation pose in, rig, render pose out. The channel array is
  // the engine's to own; the VM never allocates.
  std::vector<float> channels(rig.plugCount(), 0.0f);
  rig.initializeChannels(channels);
  if (!applyPose(argv[2], rig, channels))
    return 1;
  rig.evaluateIterative(channels);
  for (uint32_t plug = 0; plug < rig.plugCount(); ++plug)
    if (rig.isOutput(plug))
      std::cout << rig.plugName(plug) << " = " << shortest(channels[plug]) << "\n";
  return 0;
}
