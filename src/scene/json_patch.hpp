// Editing JSON text in place: where a value lies in the author's text, and edits that touch only
// those bytes, so that a file saved after an edit differs from the original only where the edit
// is (every other line stays byte for byte as the author wrote it).
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace lightpack {

/// A path into a JSON document: object keys and array indices.
using JsonPath = std::vector<std::variant<std::string, std::size_t>>;

/// One change, from JsonDiff: `value` at `path` (replacing what is there, or added to the object
/// or array that holds it), or, with `erase`, the member or element at `path` removed.
struct JsonEdit {
  JsonPath path;
  nlohmann::ordered_json value;
  bool erase = false;
};

/// The edits that turn `before` into `after`: objects member by member, arrays of objects element
/// by element (extra elements appended or erased from the end), anything else as a whole value.
std::vector<JsonEdit> jsonDiff(const nlohmann::ordered_json& before, const nlohmann::ordered_json& after);

/// `text` (valid JSON) with `edits` applied to its bytes. Values are written compactly on one line
/// ([1, 0.5, 0], { "type": "point", ... }); new members and elements take the indentation of their
/// siblings. Throws lightpack::Error when an edit's parent does not exist in the text.
std::string applyJsonEdits(std::string_view text, const std::vector<JsonEdit>& edits);

/// A value as one line, the way lightpack's scene files are written: [1, 0.5, 0] and
/// { "key": value, ... }.
std::string oneLineJson(const nlohmann::ordered_json& value);

}  // namespace lightpack
