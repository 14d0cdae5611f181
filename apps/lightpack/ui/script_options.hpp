// How scripts and tests drive the windowed tools with no person: --frames, --screenshot, --set,
// --plot-csv, --print-view.
#pragma once

#include "lightpack/scene.hpp"

#include <CLI/CLI.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <string>
#include <vector>

namespace lightpack::ui {

/// --frames, --screenshot, --set, --plot-csv, --print-view.
struct ScriptOptions {
  int frames = 0;                 ///< stop after this many frames (0: until the window closes)
  std::string screenshot;         ///< PNG of the window after the last frame
  std::vector<std::string> sets;  ///< NAME=VALUE, applied before the first frame
  std::string plotCsv;            ///< the plotted curve as CSV (explorers)
  bool printView = false;         ///< print the 3D view's rectangle and camera as JSON (tests)
};
void addScriptOptions(CLI::App& command, ScriptOptions& options, bool plots);
/// Throws UsageError for options that cannot work (a screenshot not named .png), before a window opens.
const ScriptOptions& checkedScriptOptions(const ScriptOptions& script);

/// {"view": [x, y, w, h], "window": [w, h], "camera": {...}}: for tests that probe pixels.
void printView(glm::ivec4 rect, glm::ivec2 window, const Camera& camera);

}  // namespace lightpack::ui
