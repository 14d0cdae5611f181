// What the executable and the windowed tools agree on: exit codes and the usage-error type
// (docs/command-line.md). The tools throw UsageError; the executable turns it into exit code 2.
#pragma once

#include "lightpack/error.hpp"

namespace lightpack::ui {

/// 0 success, 1 bad input (with a message), 2 usage error, 3 no usable OpenGL.
enum ExitCode : int { kSuccess = 0, kBadInput = 1, kUsage = 2, kNoOpenGL = 3 };

/// A usage error found after the command line was parsed (exit 2): a bad --set, a bad size.
struct UsageError : Error {
  using Error::Error;
};

}  // namespace lightpack::ui
