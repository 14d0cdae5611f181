// Helpers every test folder uses: the message of a lightpack::Error a call throws, and the
// test name of a parameter that is a file.
#pragma once

#include "lightpack/error.hpp"

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>

namespace lightpack::test_support {

/// The message of the lightpack::Error `call` throws, or "(no error)".
template <class Call>
std::string errorOf(Call&& call) {
  try {
    call();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

/// A test case that is a file and a message it must produce (bad scenes, hostile glTF files).
struct FileAndMessage {
  const char* file;
  const char* message;
};
inline void PrintTo(const FileAndMessage& c, std::ostream* out) { *out << c.file; }

/// A gtest parameter name for a file: its stem, with every character but letters and digits as '_'.
inline std::string testNameOfFile(const std::filesystem::path& file) {
  std::string name = file.stem().string();
  for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

// RFC 4648 base64, for data URIs in documents a test writes.
inline std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = bytes.size() - i < 3 ? bytes.size() - i : 3;
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = (v << 8) | (k < n ? static_cast<std::uint8_t>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? digits[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

}  // namespace lightpack::test_support
