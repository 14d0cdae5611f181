#include "ui/script_options.hpp"

#include "ui/exit_codes.hpp"
#include "lightpack/file_io.hpp"

#include <fmt/format.h>

#include <cstdio>

namespace lightpack::ui {

void addScriptOptions(CLI::App& command, ScriptOptions& options, bool plots) {
  command.add_option("--frames", options.frames, "Draw this many frames, then exit (for scripts and tests)")
      ->check(CLI::Range(1, 1000000));
  command.add_option("--screenshot", options.screenshot, "Write a PNG of the window after the last frame");
  command.add_option("--set", options.sets, "NAME=VALUE: set a control before the first frame (repeatable)");
  if (plots) command.add_option("--plot-csv", options.plotCsv, "Write the plotted curves as CSV");
  command.add_flag("--print-view", options.printView, "Print the 3D view's rectangle and camera as JSON");
}

// A screenshot is PNG data; a name that promises another format is a usage error, caught before
// the window opens.
const ScriptOptions& checkedScriptOptions(const ScriptOptions& script) {
  if (!script.screenshot.empty() && lowercaseExtension(script.screenshot) != ".png") {
    throw UsageError(fmt::format("--screenshot {}: screenshots are PNG files; name it .png", script.screenshot));
  }
  return script;
}

void printView(glm::ivec4 rect, glm::ivec2 window, const Camera& camera) {
  const auto v3 = [](glm::vec3 v) { return fmt::format("[{}, {}, {}]", v.x, v.y, v.z); };
  std::printf("{\"view\": [%d, %d, %d, %d], \"window\": [%d, %d], \"camera\": {\"type\": \"%s\", \"position\": %s, "
              "\"target\": %s, \"up\": %s, \"fovY\": %g, \"height\": %g, \"near\": %g, \"far\": %g}}\n",
              rect.x, rect.y, rect.z, rect.w, window.x, window.y,
              toString(camera.type), v3(camera.position).c_str(),
              v3(camera.target).c_str(), v3(camera.up).c_str(), static_cast<double>(camera.fovY),
              static_cast<double>(camera.height), static_cast<double>(camera.near), static_cast<double>(camera.far));
  std::fflush(stdout);
}

}  // namespace lightpack::ui
