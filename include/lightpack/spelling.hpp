// "Did you mean …?": the closest of the names a place takes, for every message about a name
// that is not there (scene keys, meshes, materials, the tools' --set controls).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace lightpack {

/// Levenshtein distance: insertions, deletions and substitutions that turn `a` into `b`.
std::size_t editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `name` (ignoring case) when it is within 2 edits, or an exact match
/// but for case; "" when none is that close (then a message lists the choices instead).
std::string closestName(std::string_view name, std::span<const std::string> candidates);

}  // namespace lightpack
