// lightpack assignment SCENE...: checks scenes against the lecture's assignment and prints a
// report a teacher can paste into feedback, or JSON for batch grading (docs/assignment.md).
#include "assignment/checks.hpp"
#include "cli.hpp"

#include "lightpack/error.hpp"
#include "lightpack/gl/context.hpp"
#include "lightpack/gl/renderer.hpp"
#include "lightpack/image_io.hpp"
#include "lightpack/scene_assets.hpp"
#include "lightpack/scene_io.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <memory>

namespace lightpack::cli {

namespace {

using assignment::Check;
using assignment::Thresholds;

struct AssignmentArgs {
  std::vector<std::string> scenes;
  std::string size = "320x180";
  bool json = false;
};

// One submission: its checks, or why it could not be read.
struct Report {
  std::string file;
  std::string unreadable;  ///< the load error; the checks are empty then
  std::vector<Check> checks;
  bool meets() const {
    return unreadable.empty() && std::all_of(checks.begin(), checks.end(), [](const Check& c) { return c.passed; });
  }
};

// The share of the picture each light alone brightens by at least limits.minLitStep sRGB levels
// over the picture with no light at all (the ambient term and emission only).
std::vector<float> litShares(const Scene& scene, const SceneAssets& assets, glm::ivec2 size, const Thresholds& limits) {
  const std::unique_ptr<gl::Renderer> renderer =
      gl::makeRenderer(gl::rendererKindFor("auto", scene.lights.size()), scene, assets);
  const gl::Sampling sampling{1, gl::DisplayMapping{scene.exposure, scene.toneMap}};
  renderer->setLights({});
  const Image unlit = renderer->render(scene.camera, size, sampling);
  std::vector<float> shares;
  for (const Light& light : scene.lights) {
    renderer->setLights(std::span(&light, 1));
    const Image lit = renderer->render(scene.camera, size, sampling);
    std::size_t brighter = 0;
    for (std::size_t p = 0; p < lit.rgba.size(); p += 4) {
      bool step = false;
      for (std::size_t c = p; c < p + 3; ++c) step |= linearToSrgb8(lit.rgba[c]) - linearToSrgb8(unlit.rgba[c]) >= limits.minLitStep;
      brighter += step;
    }
    shares.push_back(static_cast<float>(brighter) / static_cast<float>(lit.rgba.size() / 4));
  }
  return shares;
}

Report check(const std::string& file, glm::ivec2 size) {
  Report report{file, "", {}};
  LoadedScene loaded;
  try {
    loaded = loadSceneFile(file);
  } catch (const SceneError& e) {
    for (const std::string& problem : e.problems()) report.unreadable += (report.unreadable.empty() ? "" : "; ") + problem;
    return report;
  } catch (const Error& e) {
    report.unreadable = e.what();
    return report;
  }
  const Scene& scene = loaded.scene;
  const Thresholds limits;
  report.checks = {assignment::countCheck(scene, limits), assignment::colourCheck(scene, limits),
                   assignment::falloffCheck(scene, loaded.assets, limits),
                   assignment::visibilityCheck(litShares(scene, loaded.assets, size, limits), limits),
                   assignment::placementCheck(scene, loaded.assets)};
  return report;
}

void printText(const Report& report) {
  if (!report.unreadable.empty()) {
    std::printf("%s: does not meet the assignment: it cannot be read: %s\n", report.file.c_str(), report.unreadable.c_str());
    return;
  }
  std::printf("%s: %s\n", report.file.c_str(), report.meets() ? "meets the assignment" : "does not meet the assignment");
  for (const Check& c : report.checks) std::printf("  [%s] %s: %s\n", c.passed ? "ok" : "no", c.name.c_str(), c.detail.c_str());
}

nlohmann::json jsonOf(const Report& report) {
  nlohmann::json out{{"file", report.file}, {"meets", report.meets()}};
  if (!report.unreadable.empty()) out["unreadable"] = report.unreadable;
  out["checks"] = nlohmann::json::array();
  for (const Check& c : report.checks) out["checks"].push_back({{"check", c.name}, {"passed", c.passed}, {"detail", c.detail}});
  return out;
}

}  // namespace

std::function<int()> addAssignment(CLI::App& app) {
  auto args = std::make_shared<AssignmentArgs>();
  CLI::App* command = app.add_subcommand("assignment", "Check scenes against the lecture's assignment: four lights of "
                                                       "different colours, with attenuation (docs/assignment.md)");
  command->add_option("scenes", args->scenes, "Scene files (.json, .gltf or .glb), one submission each")->required();
  command->add_flag("--json", args->json, "A JSON array, one object per scene, for batch grading");
  command->add_option("--size", args->size, "Size WxH of the pictures each light is rendered alone in")->capture_default_str();
  return [args]() {
    const glm::ivec2 size = parseSize(args->size);
    const auto context = gl::createHeadlessContext();
    nlohmann::json all = nlohmann::json::array();
    bool allMeet = true;
    for (const std::string& file : args->scenes) {
      const Report report = check(file, size);
      allMeet &= report.meets();
      if (args->json) all.push_back(jsonOf(report));
      else printText(report);
    }
    if (args->json) std::printf("%s\n", all.dump(2).c_str());
    return allMeet ? kSuccess : kBadInput;
  };
}

}  // namespace lightpack::cli
