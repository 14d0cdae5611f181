// Reading typed fields out of parsed JSON while collecting every problem at its JSON path: the
// scene reader's vocabulary (numbers that must be finite floats, vectors of exactly N numbers,
// strings, keys that must be known).
#pragma once

#include "problem_list.hpp"
#include "lightpack/spelling.hpp"

#include <fmt/format.h>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lightpack {

using Json = nlohmann::ordered_json;

/// A key that is valid for another kind of the same object, with why it does not apply here
/// ("point lights have no direction or cone; use a spot light").
struct KeyHint {
  const char* key;
  const char* hint;
};

/// "a number", "a string", … for messages.
const char* jsonTypeName(const Json& j);


class JsonFields {
 public:
  explicit JsonFields(std::string fileName) : problems_(std::move(fileName)) {}

  void problem(const std::string& where, const std::string& message) { problems_.add(where, message); }
  void warning(const std::string& where, const std::string& message) {
    warnings_.push_back(fmt::format("{}: {} {}", problems_.file(), where, message));
  }
  const ProblemList& problems() const { return problems_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// Reports every key of `object` outside `allowed`: with its hint when it belongs to another
  /// kind of object, else with the closest allowed key ("did you mean outerAngle?"), else with the
  /// list of what `what` ("a point light") takes.
  void onlyKeys(const Json& object, const std::string& where, const char* what,
                std::initializer_list<const char*> allowed, std::initializer_list<KeyHint> elsewhere = {}) {
    onlyKeys(object, where, what, std::span<const char* const>(allowed.begin(), allowed.size()),
             std::span<const KeyHint>(elsewhere.begin(), elsewhere.size()));
  }
  void onlyKeys(const Json& object, const std::string& where, const char* what, std::span<const char* const> allowed,
                std::span<const KeyHint> elsewhere);

  static std::string join(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
  }

  bool isObject(const Json& j, const std::string& where);
  std::optional<float> readNumber(const Json& j, const std::string& where);
  std::optional<glm::vec3> readVec3(const Json& j, const std::string& where);
  std::optional<std::string> readString(const Json& j, const std::string& where);

  /// Reads object[key] into `out` with `read` (one of the readers above) when the key is present.
  template <class T, class Read>
  void optional(const Json& object, const std::string& where, const char* key, T& out, Read read) {
    const auto it = object.find(key);
    if (it == object.end()) return;
    if (auto value = (this->*read)(*it, join(where, key))) out = *value;
  }
  void vec3(const Json& o, const std::string& w, const char* key, glm::vec3& out) { optional(o, w, key, out, &JsonFields::readVec3); }
  void scalar(const Json& o, const std::string& w, const char* key, float& out) { optional(o, w, key, out, &JsonFields::readNumber); }
  void text(const Json& o, const std::string& w, const char* key, std::string& out) { optional(o, w, key, out, &JsonFields::readString); }

 private:
  ProblemList problems_;
  std::vector<std::string> warnings_;
};

}  // namespace lightpack
