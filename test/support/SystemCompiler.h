// Whether the system C++ compiler the generated-C++ tests build with ($RIGC_CXX,
// else c++) can be run; those tests skip where it cannot.
#pragma once

#include <cstdlib>
#include <string>

namespace rigc::testing {

inline bool haveSystemCompiler() {
  const char *cxx = std::getenv("RIGC_CXX");
  std::string command = std::string(cxx && *cxx ? cxx : "c++") + " --version >/dev/null 2>&1";
  return std::system(command.c_str()) == 0;
}

} // namespace rigc::testing
