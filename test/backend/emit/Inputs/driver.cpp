// Drives a header written by `rigc compile --emit=cpp`: RIG_HEADER names it.
// Arguments `plug=value` set driver plugs; every plug is printed afterwards,
// one `plug = value` line each with %.9g (enough digits for any float32).
#include RIG_HEADER

#include <cstdio>
#include <cstdlib>
#include <cstring>

int main(int argc, char **argv) {
  float plugs[rig::kNumPlugs] = {};
  for (int a = 1; a < argc; ++a) {
    const char *eq = std::strchr(argv[a], '=');
    int found = 0;
    for (int i = 0; eq && i < rig::kNumPlugs; ++i)
      if (std::strncmp(argv[a], rig::kPlugNames[i], eq - argv[a]) == 0 &&
          rig::kPlugNames[i][eq - argv[a]] == '\0') {
        plugs[i] = std::strtof(eq + 1, nullptr);
        found = 1;
      }
    if (!found) {
      std::fprintf(stderr, "no plug %s\n", argv[a]);
      return 1;
    }
  }
  rig::evaluateRig(plugs);
  for (int i = 0; i < rig::kNumPlugs; ++i)
    std::printf("%s = %.9g\n", rig::kPlugNames[i], plugs[i]);
  return 0;
}
