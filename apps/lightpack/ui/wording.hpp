// Small wording helpers for messages the tools print.
#pragma once

#include <fmt/format.h>

#include <string>

namespace lightpack::ui {

/// "1 light", "3 lights": a count with its noun, singular or plural.
inline std::string count(std::size_t n, const char* noun) { return fmt::format("{} {}{}", n, noun, n == 1 ? "" : "s"); }

}  // namespace lightpack::ui
