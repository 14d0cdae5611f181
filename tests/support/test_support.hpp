// Helpers every test folder uses: the message of a lightpack::Error a call throws, and the
// test name of a parameter that is a file.
#pragma once

#include "lightpack/error.hpp"

#include <cctype>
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

}  // namespace lightpack::test_support
