// The small layer the `lightpack` subcommands share: exit codes, argument parsing, messages.
#pragma once

#include "ui/exit_codes.hpp"

#include "lightpack/error.hpp"

#include <CLI/CLI.hpp>
#include <glm/vec2.hpp>

#include <functional>
#include <string>
#include <vector>

namespace lightpack::cli {

// Exit codes and UsageError live in the tool layer, which throws them (docs/command-line.md).
using ui::ExitCode;
using ui::UsageError;
using ui::kSuccess, ui::kBadInput, ui::kUsage, ui::kNoOpenGL;

/// The largest side --size takes (render draws beyond the GL's limit in tiles).
inline constexpr int kMaxImageSide = 32768;

/// "1280x720" -> (1280, 720); 1..kMaxImageSide on a side, else UsageError.
glm::ivec2 parseSize(const std::string& text);

/// --renderer NAME: the library's renderer names and "auto" (the default).
void addRendererOption(CLI::App& command, std::string& renderer);

/// Prints "lightpack <command>: <message>" on standard error.
void printError(const std::string& command, const std::string& message);

/// Prints a bad-input error as runGuarded does: a scene file's problems one a line, else
/// "lightpack <command>: <message>".
void printBadInput(const std::string& command, const Error& e);

/// Runs a command body, turning lightpack's exceptions into exit codes (docs/command-line.md).
int runGuarded(const std::string& command, const std::function<int()>& body);

// Each subcommand registers itself and returns the function that runs it once parsed.
std::function<int()> addRender(CLI::App& app);
std::function<int()> addValidate(CLI::App& app);
std::function<int()> addInfo(CLI::App& app);
std::function<int()> addBench(CLI::App& app);
std::function<int()> addExplore(CLI::App& app);
std::function<int()> addView(CLI::App& app);
std::function<int()> addConvert(CLI::App& app);
std::function<int()> addAssignment(CLI::App& app);

}  // namespace lightpack::cli
