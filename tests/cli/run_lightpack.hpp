// Runs the `lightpack` executable as a user would, for the command-line and window tool tests.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace lightpack::clitest {

namespace fs = std::filesystem;

inline const fs::path kSource = LIGHTPACK_SOURCE_DIR;
inline const fs::path kWork = fs::path(LIGHTPACK_TEST_WORK_DIR);

struct RunResult {
  int exitCode = -1;
  std::string output;  ///< stdout and stderr together
  double seconds = 0;
};

/// Runs lightpack ARGS in `cwd`; `prefix` goes before the executable (environment variables,
/// or a wrapper such as tests/tools/with_xvfb.sh).
RunResult lightpack(const std::vector<std::string>& args, const fs::path& cwd = kSource, const std::string& prefix = "");

/// An empty folder under the test work folder.
fs::path freshDir(const std::string& name);

std::string readBytes(const fs::path& path);

}  // namespace lightpack::clitest
