// A tool's settings as NAME=VALUE text (--set on the command line, the query of a web page's URL)
// and the sampled curves its plots draw: no window, no UI library, so that the desktop tools and
// the web pages (apps/web) share them.
#pragma once

#include <glm/vec3.hpp>

#include <string>
#include <utility>
#include <vector>

namespace lightpack::ui {

/// NAME=VALUE pairs; a malformed one is a usage error.
std::vector<std::pair<std::string, std::string>> parseSets(const std::vector<std::string>& sets);

/// A float, or "r,g,b" (or "[r, g, b]", as JSON writes it) as three floats; throws a usage error
/// naming `name` otherwise.
float parseFloat(const std::string& name, const std::string& value);
glm::vec3 parseVec3(const std::string& name, const std::string& value);
/// "a,b[,c]": `fewest` to `most` floats (a usage error naming `name` and showing `example` else).
std::vector<float> parseFloatList(const std::string& name, const std::string& value, std::size_t fewest,
                                  std::size_t most, const char* example);
/// true/false (or 1/0); a usage error naming `name` otherwise.
bool parseBool(const std::string& name, const std::string& value);
/// The usage error for a control a tool does not have: "--set NAME: unknown control; did you mean
/// X?" when one is close, else the list of `controls`.
[[noreturn]] void throwUnknownControl(const std::string& name, const std::vector<std::string>& controls);
/// The text parseFloat / parseVec3 read back to the same value ("%.9g": float round trips).
std::string formatFloat(float value);
std::string formatVec3(glm::vec3 value);

/// Samples x uniformly over [x0, x1] (count points, both ends included).
std::vector<float> samples(float x0, float x1, int count);

/// A plotted curve's data: one value per sample of x, from the CPU reference.
struct Series {
  std::string name;  ///< legend and CSV header
  std::vector<float> values;
  bool dashed = false;
};

/// A vertical line on a plot, at `x`, with its label.
struct Marker {
  float x;
  std::string label;
};

}  // namespace lightpack::ui
