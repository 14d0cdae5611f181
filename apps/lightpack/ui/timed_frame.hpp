// A renderer made and a first frame drawn with each phase timed: what `render --timings` and
// `bench --load` report (docs/loading.md).
#pragma once

#include "ui/show_options.hpp"

#include "lightpack/gl/renderer.hpp"
#include "lightpack/image_io.hpp"
#include "lightpack/scene_assets.hpp"
#include "lightpack/timings.hpp"

#include <functional>
#include <memory>

namespace lightpack::ui {

/// The renderer for `scene` (phase "renderer (upload, mipmaps)"; a current context is needed;
/// `timings` may be null).
std::unique_ptr<gl::Renderer> makeTimedRenderer(gl::RendererKind kind, const Scene& scene, const SceneAssets& assets,
                                                PhaseTimes* timings, const gl::RendererOptions& options = {});
/// Lights `renderer` with the scene's environment (phase "environment": prefiltered, or read
/// from the cache); `options` as ui::lightWithEnvironment takes them.
void lightWithEnvironmentTimed(gl::Renderer& renderer, const Scene& scene, PhaseTimes* timings, const ShowOptions& options = {});

/// The picture `draw` makes with `renderer`: phases "compile and link programs" (the programs
/// it made on the way, FrameStats::programBuildMs) and "first frame (draw, read back)" (the rest).
Image timedFirstFrame(gl::Renderer& renderer, const std::function<Image()>& draw, PhaseTimes* timings);

}  // namespace lightpack::ui
