#include "ui/timed_frame.hpp"

#include "ui/show_options.hpp"

#include <chrono>

namespace lightpack::ui {

std::unique_ptr<gl::Renderer> makeTimedRenderer(gl::RendererKind kind, const Scene& scene, const SceneAssets& assets,
                                                PhaseTimes* timings, const gl::RendererOptions& options) {
  const PhaseTimer timer(timings, "renderer (upload, mipmaps)");
  return gl::makeRenderer(kind, scene, assets, options);
}

void lightWithEnvironmentTimed(gl::Renderer& renderer, const Scene& scene, PhaseTimes* timings, const ShowOptions& options) {
  const PhaseTimer timer(timings, "environment");
  lightWithEnvironment(renderer, scene, options);
}

Image timedFirstFrame(gl::Renderer& renderer, const std::function<Image()>& draw, PhaseTimes* timings) {
  const double compiledBefore = renderer.stats().programBuildMs;
  const auto start = std::chrono::steady_clock::now();
  Image image = draw();
  if (timings) {
    const double frameMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const double compileMs = renderer.stats().programBuildMs - compiledBefore;
    timings->add("compile and link programs", compileMs);
    timings->add("first frame (draw, read back)", frameMs - compileMs);
  }
  return image;
}

}  // namespace lightpack::ui
