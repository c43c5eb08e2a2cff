//===- InspectLauncher.h - rigc inspect runs rigc-inspect ----------------------===//
#pragma once

#include <string>
#include <vector>

namespace rigc::tools {

/// Replaces this process with rigc-inspect from the running executable's
/// directory, given args[2...] (args is `rigc inspect ARGS...`); returns only
/// when that fails, after `rigc: error: cannot run PATH ...`, with 1.
int execInspectServer(const std::vector<std::string> &args);

} // namespace rigc::tools
