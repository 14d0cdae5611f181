#include "ui/settings.hpp"

#include "lightpack/spelling.hpp"

#include "ui/exit_codes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace lightpack::ui {

std::vector<std::pair<std::string, std::string>> parseSets(const std::vector<std::string>& sets) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw ui::UsageError(fmt::format("--set \"{}\" must look like NAME=VALUE", s));
    out.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
  return out;
}

float parseFloat(const std::string& name, const std::string& value) {
  char* end = nullptr;
  const float v = std::strtof(value.c_str(), &end);
  if (value.empty() || *end != '\0' || !std::isfinite(v)) {
    throw ui::UsageError(fmt::format("--set {}={}: \"{}\" is not a number", name, value, value));
  }
  return v;
}

std::vector<float> parseFloatList(const std::string& name, const std::string& written, std::size_t fewest,
                                  std::size_t most, const char* example) {
  // "[1, 3, 0]" reads as "1,3,0".
  std::string value;
  for (const char c : written) {
    if (c != ' ' && c != '[' && c != ']') value += c;
  }
  const std::size_t count = static_cast<std::size_t>(std::count(value.begin(), value.end(), ',')) + 1;
  if (count < fewest || count > most) {
    const std::string expected = fewest == most ? fmt::format("{}", fewest) : fmt::format("{} to {}", fewest, most);
    throw ui::UsageError(fmt::format("--set {}={}: expected {} numbers like {}", name, value, expected, example));
  }
  std::vector<float> numbers;
  for (std::size_t start = 0; start <= value.size();) {
    const std::size_t comma = std::min(value.find(',', start), value.size());
    numbers.push_back(parseFloat(name, value.substr(start, comma - start)));
    start = comma + 1;
  }
  return numbers;
}

glm::vec3 parseVec3(const std::string& name, const std::string& value) {
  const std::vector<float> v = parseFloatList(name, value, 3, 3, "1,0.5,0");
  return {v[0], v[1], v[2]};
}

bool parseBool(const std::string& name, const std::string& value) {
  if (value == "true" || value == "1") return true;
  if (value == "false" || value == "0") return false;
  throw ui::UsageError(fmt::format("--set {}={}: \"{}\" is not true or false", name, value, value));
}

void throwUnknownControl(const std::string& name, const std::vector<std::string>& controls) {
  if (const std::string closest = closestName(name, controls); !closest.empty()) {
    throw ui::UsageError(fmt::format("--set {}: unknown control; did you mean {}?", name, closest));
  }
  std::string list;
  for (const std::string& c : controls) list += (list.empty() ? "" : ", ") + c;
  throw ui::UsageError(fmt::format("--set {}: unknown control ({})", name, list));
}

std::vector<float> samples(float x0, float x1, int count) {
  std::vector<float> xs(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) xs[static_cast<std::size_t>(i)] = x0 + (x1 - x0) * static_cast<float>(i) / static_cast<float>(count - 1);
  return xs;
}

std::string formatFloat(float value) { return fmt::format("{:.9g}", value); }

std::string formatVec3(glm::vec3 value) {
  return fmt::format("{},{},{}", formatFloat(value.x), formatFloat(value.y), formatFloat(value.z));
}

}  // namespace lightpack::ui
