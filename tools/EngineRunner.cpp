//===- EngineRunner.cpp - run a .rigb on the VM for `rigc eval` ----------------===//
#include "tools/EngineRunner.h"

#include "rigc/Program.h"

#include <fstream>
#include <iterator>

namespace rigc::tools {

bool evaluateRigWithVm(const std::vector<uint8_t> &rigb, bool recursive,
                       const std::map<std::string, float> &inputs,
                       std::map<std::string, float> &outputs, DiagnosticEngine &diag) {
  outputs.clear();
  Program program;
  const LoadStatus status = Program::load(rigb, program);
  if (!status.ok()) {
    diag.error(SourceLoc{}, std::string("invalid .rigb (") + loadErrorName(status.error) +
                                "): " + status.message);
    return false;
  }
  std::vector<float> channels(program.plugCount(), 0.0f);
  program.initializeChannels(channels);
  bool ok = true;
  for (uint32_t plug = 0; plug < program.plugCount(); ++plug) {
    if (program.isOutput(plug))
      continue;
    const std::string name(program.plugName(plug));
    auto it = inputs.find(name);
    if (it == inputs.end()) {
      diag.error(SourceLoc{}, "no value for input plug '" + name + "'");
      ok = false;
      continue;
    }
    channels[plug] = it->second;
  }
  if (!ok)
    return false;
  if (recursive)
    program.evaluateRecursive(channels);
  else
    program.evaluateIterative(channels);
  for (uint32_t e = 0; e < program.expressionCount(); ++e) {
    const uint32_t plug = program.expression(e).outputPlug;
    outputs[std::string(program.plugName(plug))] = channels[plug];
  }
  return true;
}

bool readBinaryFile(const std::string &path, std::vector<uint8_t> &bytes, DiagnosticEngine &diag) {
  bytes.clear();
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diag.errorInFile(path, "cannot open file");
    return false;
  }
  bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) {
    diag.errorInFile(path, "cannot read file");
    return false;
  }
  return true;
}

bool looksLikeRigFile(const std::vector<uint8_t> &bytes) {
  return bytes.size() >= 4 && bytes[0] == format::kMagic[0] && bytes[1] == format::kMagic[1] &&
         bytes[2] == format::kMagic[2] && bytes[3] == format::kMagic[3];
}

} // namespace rigc::tools
