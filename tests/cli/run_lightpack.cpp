#include "run_lightpack.hpp"

#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace lightpack::clitest {

namespace {
std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

RunResult lightpack(const std::vector<std::string>& args, const fs::path& cwd, const std::string& prefix) {
  // The environment cache of every run lives in the test work folder (not the user's ~/.cache),
  // unless the prefix names its own.
  const std::string cache = prefix.find("LIGHTPACK_CACHE_DIR=") == std::string::npos
                                ? "LIGHTPACK_CACHE_DIR=" + quote((kWork / "environment-cache").string()) + " "
                                : "";
  std::string command = "cd " + quote(cwd.string()) + " && " + cache + prefix + " " + quote(LIGHTPACK_EXE);
  for (const std::string& a : args) command += " " + quote(a);
  command += " 2>&1";
  const auto start = std::chrono::steady_clock::now();
  RunResult run;
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer;
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe)) run.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

fs::path freshDir(const std::string& name) {
  const fs::path dir = kWork / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace lightpack::clitest
