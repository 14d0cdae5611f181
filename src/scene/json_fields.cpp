#include "json_fields.hpp"

#include <algorithm>
#include <cmath>

namespace lightpack {

const char* jsonTypeName(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::string: return "a string";
    case Json::value_t::array: return "an array";
    case Json::value_t::object: return "an object";
    case Json::value_t::discarded: return "nothing";
    default: return "a number";
  }
}


void JsonFields::onlyKeys(const Json& object, const std::string& where, const char* what, std::span<const char* const> allowed,
                          std::span<const KeyHint> elsewhere) {
  for (const auto& item : object.items()) {
    const std::string& key = item.key();
    if (std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) continue;
    const auto hint = std::find_if(elsewhere.begin(), elsewhere.end(), [&](const KeyHint& h) { return key == h.key; });
    if (hint != elsewhere.end()) {
      problem(join(where, key), fmt::format("is an unknown key ({})", hint->hint));
      continue;
    }
    std::string suggestion;
    std::size_t best = 3;
    for (const char* a : allowed) {
      const std::size_t d = editDistance(key, a);
      if (d < best) best = d, suggestion = a;
    }
    if (!suggestion.empty()) {
      problem(join(where, key), fmt::format("is an unknown key; did you mean {}?", suggestion));
    } else {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      problem(join(where, key), fmt::format("is an unknown key; {} takes {}", what, list));
    }
  }
}

bool JsonFields::isObject(const Json& j, const std::string& where) {
  if (j.is_object()) return true;
  problem(where, fmt::format("must be an object, not {}", jsonTypeName(j)));
  return false;
}

std::optional<float> JsonFields::readNumber(const Json& j, const std::string& where) {
  if (!j.is_number()) {
    problem(where, fmt::format("must be a number, not {}", jsonTypeName(j)));
    return std::nullopt;
  }
  const double value = j.get<double>();
  const auto f = static_cast<float>(value);
  if (!std::isfinite(value) || !std::isfinite(f)) {
    problem(where, fmt::format("{} is not a finite 32-bit float", j.dump()));
    return std::nullopt;
  }
  return f;
}

std::optional<glm::vec3> JsonFields::readVec3(const Json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 3) {
    problem(where, fmt::format("must be an array of 3 numbers, not {}",
                               j.is_array() ? fmt::format("{} values", j.size()) : jsonTypeName(j)));
    return std::nullopt;
  }
  glm::vec3 v;
  bool ok = true;
  for (int i = 0; i < 3; ++i) {
    const auto c = readNumber(j[static_cast<std::size_t>(i)], fmt::format("{}[{}]", where, i));
    if (c) v[i] = *c; else ok = false;
  }
  return ok ? std::optional(v) : std::nullopt;
}

std::optional<std::string> JsonFields::readString(const Json& j, const std::string& where) {
  if (j.is_string()) return j.get<std::string>();
  problem(where, fmt::format("must be a string, not {}", jsonTypeName(j)));
  return std::nullopt;
}

}  // namespace lightpack
