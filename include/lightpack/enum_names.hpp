// Enum ↔ name, each enum's names written once: a table beside the enum (`namesOf(Enum)`, found
// by argument-dependent lookup), read by the scene reader and writer, the glTF code, the command
// line and every message that lists the choices.
//
//   inline constexpr EnumName<AlphaMode> kAlphaModeNames[] = {{AlphaMode::Opaque, "opaque"}, …};
//   constexpr std::span<const EnumName<AlphaMode>> namesOf(AlphaMode) { return kAlphaModeNames; }
//   nameOf(AlphaMode::Blend) == "blend";  enumNamed<AlphaMode>("mask") == AlphaMode::Mask
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lightpack {

/// One row of an enum's table. An alias is read, never written (an older spelling).
template <class Enum>
struct EnumName {
  Enum value;
  const char* name;
  bool alias = false;
};

/// The name `value` is written with ("?" for a value with no row, which a test rules out).
template <class Enum>
constexpr const char* nameOf(Enum value) {
  for (const EnumName<Enum>& row : namesOf(value)) {
    if (row.value == value && !row.alias) return row.name;
  }
  return "?";
}

/// The value named `name` (an alias too), or nullopt.
template <class Enum>
constexpr std::optional<Enum> enumNamed(std::string_view name) {
  for (const EnumName<Enum>& row : namesOf(Enum{})) {
    if (name == row.name) return row.value;
  }
  return std::nullopt;
}

/// Every name read (`withAliases`) or written, in the table's order: the command line's choices.
template <class Enum>
std::vector<std::string> enumNames(bool withAliases = false) {
  std::vector<std::string> names;
  for (const EnumName<Enum>& row : namesOf(Enum{})) {
    if (withAliases || !row.alias) names.emplace_back(row.name);
  }
  return names;
}

/// The written names for a message: "\"opaque\", \"mask\" or \"blend\"".
template <class Enum>
std::string quotedEnumNames() {
  const std::vector<std::string> names = enumNames<Enum>();
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    out += i == 0 ? "" : i + 1 == names.size() ? " or " : ", ";
    out += '"' + names[i] + '"';
  }
  return out;
}

}  // namespace lightpack
