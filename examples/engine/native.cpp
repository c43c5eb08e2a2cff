//===- native.cpp - the same rig as generated C++, checked against the VM ---===//
//
// For engines that prefer native code: rigc_add_rig(... CPP arm_rig.h) writes
// the rig as one self-contained header (namespace rig: kNumPlugs,
// kPlugNames, evaluateRig(float *plugs)), compiled into the engine like any
// other source. Its plug table is the .rigb's, so one channel array serves
// both. This program evaluates the pose with the generated code and with the
// VM and prints the render pose once, with whether every plug agreed bit for
// bit.
//
//   rig-native RIG.rigb POSE.txt    (RIG.rigb compiled from the same sources)
//
//===----------------------------------------------------------------------===//
#include "arm_rig.h"

#include <rigc/Program.h>

#include <charconv>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

int main(int argc, char **argv) {
  if (argc != 3) {
    std::cerr << "usage: rig-native RIG.rigb POSE.txt\n";
    return 2;
  }
  std::ifstream rigFile(argv[1], std::ios::binary);
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(rigFile)),
                             std::istreambuf_iterator<char>());
  rigc::Program vm;
  rigc::LoadStatus status = rigc::Program::load(bytes, vm);
  if (!status.ok()) {
    std::cerr << argv[1] << ": error: " << status.message << "\n";
    return 1;
  }
  if (vm.plugCount() != static_cast<uint32_t>(rig::kNumPlugs)) {
    std::cerr << "error: " << argv[1] << " is not the rig arm_rig.h was generated from\n";
    return 1;
  }
  for (int plug = 0; plug < rig::kNumPlugs; ++plug)
    if (vm.plugName(plug) != rig::kPlugNames[plug]) {
      std::cerr << "error: plug " << plug << " differs: " << vm.plugName(plug) << " vs "
                << rig::kPlugNames[plug] << "\n";
      return 1;
    }

  std::vector<float> pose(rig::kNumPlugs, 0.0f);
  vm.initializeChannels(pose);
  std::ifstream in(argv[2]);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line.substr(0, line.find('#')));
    std::string plug;
    float value;
    if (words >> plug >> value)
      if (uint32_t index = vm.findPlug(plug); index != rigc::Program::kNoPlug && !vm.isOutput(index))
        pose[index] = value;
  }

  std::vector<float> native = pose, interpreted = pose;
  rig::evaluateRig(native.data());
  vm.evaluateRecursive(interpreted);
  bool agree = std::memcmp(native.data(), interpreted.data(), native.size() * sizeof(float)) == 0;
  for (int plug = 0; plug < rig::kNumPlugs; ++plug)
    if (vm.isOutput(plug)) {
      char text[32];
      auto end = std::to_chars(text, text + sizeof text, native[plug]).ptr;
      std::cout << rig::kPlugNames[plug] << " = " << std::string(text, end) << "\n";
    }
  std::cout << "generated C++ and VM agree bit for bit: " << (agree ? "yes" : "NO") << "\n";
  return agree ? 0 : 1;
}
