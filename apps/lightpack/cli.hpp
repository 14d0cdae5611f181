// The small layer the `lightpack` subcommands share: exit codes, argument parsing, messages.
#pragma once

#include <CLI/CLI.hpp>
#include <glm/vec2.hpp>

#include <functional>
#include <string>

namespace lightpack::cli {

/// DESIGN §5: 0 success, 1 bad input (with a message), 2 usage error, 3 no usable OpenGL.
enum ExitCode : int { kSuccess = 0, kBadInput = 1, kUsage = 2, kNoOpenGL = 3 };

/// A usage error found after CLI11 parsed the line (exit 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// "1280x720" -> (1280, 720); 1..16384 on a side, else UsageError.
glm::ivec2 parseSize(const std::string& text);

/// Prints "lightpack <command>: <message>" on standard error.
void printError(const std::string& command, const std::string& message);

/// Runs a command body, turning lightpack's exceptions into DESIGN §5's exit codes.
int runGuarded(const std::string& command, const std::function<int()>& body);

// Each subcommand registers itself and returns the function that runs it once parsed.
std::function<int()> addRender(CLI::App& app);
std::function<int()> addValidate(CLI::App& app);
std::function<int()> addInfo(CLI::App& app);
std::function<int()> addBench(CLI::App& app);
std::function<int()> addExplore(CLI::App& app);
std::function<int()> addView(CLI::App& app);
std::function<int()> addConvert(CLI::App& app);

}  // namespace lightpack::cli
