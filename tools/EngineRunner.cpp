//===- EngineRunner.cpp - run a .rigb on the VM for `rigc eval` ----------------===//
#include "tools/EngineRunner.h"

#include "rigc/Program.h"

#include <cstdio>
#include <fstream>
#include <iterator>

namespace rigc::tools {

namespace {

/// A plug's name, or "#<hash>" when the file was compiled with
/// --plug-names=strip (as rigc disasm spells it).
std::string displayName(const Program &program, uint32_t plug) {
  if (program.hasPlugNames())
    return std::string(program.plugName(plug));
  char text[16];
  std::snprintf(text, sizeof text, "#%08x", program.plugHash(plug));
  return text;
}

} // namespace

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
  // Without names the file has only hashes: the inputs are matched by theirs.
  std::map<uint32_t, float> byHash;
  for (const auto &[name, value] : inputs)
    byHash[format::fnv1a32(name)] = value;
  for (uint32_t plug = 0; plug < program.plugCount(); ++plug) {
    if (program.isOutput(plug))
      continue;
    const float *value = nullptr;
    if (program.hasPlugNames()) {
      if (auto it = inputs.find(std::string(program.plugName(plug))); it != inputs.end())
        value = &it->second;
    } else if (auto it = byHash.find(program.plugHash(plug)); it != byHash.end()) {
      value = &it->second;
    }
    if (!value) {
      diag.error(SourceLoc{}, "no value for input plug '" + displayName(program, plug) + "'");
      ok = false;
      continue;
    }
    channels[plug] = *value;
  }
  if (!ok)
    return false;
  if (recursive)
    program.evaluateRecursive(channels);
  else
    program.evaluateIterative(channels);
  for (uint32_t e = 0; e < program.expressionCount(); ++e) {
    const uint32_t plug = program.expression(e).outputPlug;
    outputs[displayName(program, plug)] = channels[plug];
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
