// lightpack bench --load FILE: the loading pipeline's phases, repeated (docs/loading.md).
#pragma once

#include <glm/vec2.hpp>

#include <string>

namespace lightpack::cli {

/// Loads `file`, makes its renderer and draws a first frame of `size`, `repeats` times in one
/// context; prints each phase's median and minimum (or one JSON object).
int timeLoads(const std::string& file, int repeats, glm::ivec2 size, bool json);

}  // namespace lightpack::cli
