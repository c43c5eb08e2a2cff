//===- Convention.cpp - what a file's channels hold, in words -----------------===//
//
// The names of the channel-convention values of rigc/Format.h, for the
// loaders' messages. A value this runtime has no name for is printed as a
// number, so a file from a later compiler is refused with what can be said.
//
//===----------------------------------------------------------------------===//
#include "rigc/Format.h"

#include <iterator>

namespace rigc::format {

namespace {

std::string angleText(uint8_t v) {
  switch (AngleUnit(v)) {
  case AngleUnit::Degrees: return "angles in degrees";
  case AngleUnit::Radians: return "angles in radians";
  }
  return "angles in unit " + std::to_string(v) + " (unknown to this runtime)";
}

std::string distanceText(uint8_t v) {
  static const char *const kNames[] = {"centimetres", "millimetres", "metres", "kilometres",
                                       "inches",      "feet",        "yards",  "miles"};
  if (v >= 1 && v <= std::size(kNames))
    return std::string("distances in ") + kNames[v - 1];
  return "distances in unit " + std::to_string(v) + " (unknown to this runtime)";
}

std::string timeText(uint8_t v) {
  if (TimeUnit(v) == TimeUnit::Seconds)
    return "time in seconds (frame in frames)";
  return "time in unit " + std::to_string(v) + " (unknown to this runtime)";
}

std::string namingText(uint8_t v) {
  if (PlugNaming(v) == PlugNaming::CanonicalLong)
    return "plug names in their canonical long spelling";
  return "plug names in spelling " + std::to_string(v) + " (unknown to this runtime)";
}

/// The four quantities in order, as (file value, expected value, describer).
struct Field {
  uint8_t ChannelConvention::*member;
  std::string (*text)(uint8_t);
};
constexpr Field kFields[] = {{&ChannelConvention::angle, angleText},
                             {&ChannelConvention::distance, distanceText},
                             {&ChannelConvention::time, timeText},
                             {&ChannelConvention::plugNames, namingText}};

std::string joinList(const std::vector<std::string> &parts) {
  std::string out;
  for (size_t k = 0; k < parts.size(); ++k)
    out += (k == 0 ? "" : k + 1 == parts.size() ? " and " : ", ") + parts[k];
  return out;
}

} // namespace

std::string describeConvention(const ChannelConvention &c) {
  std::vector<std::string> parts;
  for (const Field &f : kFields)
    parts.push_back(f.text(c.*f.member));
  return joinList(parts);
}

bool checkConvention(const ChannelConvention &file, std::string &message) {
  if (file == kConvention)
    return true;
  std::vector<std::string> held, expected;
  for (const Field &f : kFields)
    if (file.*f.member != kConvention.*f.member) {
      held.push_back(f.text(file.*f.member));
      expected.push_back(f.text(kConvention.*f.member));
    }
  message = "the file's channels hold " + joinList(held) + "; this runtime expects " +
            joinList(expected) + " (rigc's convention: " + describeConvention(kConvention) + ")";
  return false;
}

} // namespace rigc::format
