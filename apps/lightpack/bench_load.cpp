#include "bench_load.hpp"

#include "cli.hpp"
#include "ui/timed_frame.hpp"

#include "lightpack/gl/context.hpp"
#include "lightpack/parallel.hpp"
#include "lightpack/scene_assets.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <map>
#include <vector>

namespace lightpack::cli {

namespace {

// One pass of the pipeline: load, renderer, environment, first frame.
PhaseTimes loadOnce(const std::string& file, glm::ivec2 size) {
  PhaseTimes times;
  SceneLoadOptions options;
  options.timings = &times;
  const LoadedScene loaded = loadSceneFile(file, options);
  const auto renderer = ui::makeTimedRenderer(gl::rendererKindFor("auto", loaded.scene.lights.size()), loaded.scene,
                                              loaded.assets, &times);
  ui::lightWithEnvironmentTimed(*renderer, loaded.scene, &times);
  ui::timedFirstFrame(*renderer, [&] { return renderer->render(loaded.scene.camera, size); }, &times);
  return times;
}

double medianOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

}  // namespace

int timeLoads(const std::string& file, int repeats, glm::ivec2 size, bool json) {
  const auto context = gl::createHeadlessContext();
  std::vector<std::string> order;
  std::map<std::string, std::vector<double>> samples;
  std::vector<double> totals;
  for (int r = 0; r < repeats; ++r) {
    const PhaseTimes times = loadOnce(file, size);
    for (const PhaseTime& p : times.phases()) {
      if (!samples.contains(p.phase)) order.push_back(p.phase);
      samples[p.phase].push_back(p.ms);
    }
    totals.push_back(times.total());
  }
  if (json) {
    nlohmann::ordered_json phases = nlohmann::ordered_json::object();
    for (const std::string& name : order) {
      phases[name] = {{"median_ms", medianOf(samples[name])},
                      {"min_ms", *std::min_element(samples[name].begin(), samples[name].end())}};
    }
    const nlohmann::ordered_json out{{"file", file}, {"repeats", repeats}, {"threads", workerCount()},
                                     {"phases", phases}, {"total_median_ms", medianOf(totals)}};
    std::printf("%s\n", out.dump().c_str());
    return kSuccess;
  }
  std::printf("%s: %d loads in one process, textures decoded on %d thread%s (ms)\n", file.c_str(), repeats, workerCount(),
              workerCount() == 1 ? "" : "s");
  std::printf("| phase | median | min |\n|---|---|---|\n");
  for (const std::string& name : order) {
    std::printf("| %s | %.1f | %.1f |\n", name.c_str(), medianOf(samples[name]),
                *std::min_element(samples[name].begin(), samples[name].end()));
  }
  std::printf("| total | %.1f | %.1f |\n", medianOf(totals), *std::min_element(totals.begin(), totals.end()));
  return kSuccess;
}

}  // namespace lightpack::cli
