// Bytes read from a file, made safe to put in a message: a corrupt file's bytes must not reach
// the terminal as control characters.
#pragma once

#include <fmt/format.h>

#include <string>
#include <string_view>

namespace lightpack {

/// `bytes` with every byte outside printable ASCII (0x20..0x7e) written as \xNN, and the
/// backslash as \\ so the escaping cannot be confused with the file's own text.
inline std::string printable(std::string_view bytes) {
  std::string out;
  for (const char c : bytes) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte == '\\') out += "\\\\";
    else if (byte >= 0x20 && byte <= 0x7e) out += c;
    else out += fmt::format("\\x{:02x}", byte);
  }
  return out;
}

}  // namespace lightpack
