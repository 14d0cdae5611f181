// A 3D view in a window or canvas: a renderer's linear image, exposed, tone-mapped and
// sRGB-encoded as a PNG from `lightpack render` would be. The desktop tools and the web pages
// draw through it.
#pragma once

#include "lightpack/gl/multisample.hpp"
#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/presenter.hpp"
#include "lightpack/gl/renderer.hpp"
#include "lightpack/image_io.hpp"
#include "lightpack/scene.hpp"

#include <glm/vec4.hpp>

#include <memory>

namespace lightpack::gl {

/// How a SceneView gets several samples per pixel: a multisample buffer resolved per sample
/// (desktop OpenGL), or one pass per sample position, averaged (what WebGL 2 can do).
enum class SampleMethod { Multisample, Passes };
#if defined(__EMSCRIPTEN__)
inline constexpr SampleMethod kDefaultSampleMethod = SampleMethod::Passes;
#else
inline constexpr SampleMethod kDefaultSampleMethod = SampleMethod::Multisample;
#endif

/// Shows a renderer's image in a rectangle of the window (x, y, width, height in framebuffer
/// pixels, origin bottom-left), clamped and sRGB-encoded like a PNG from `lightpack render`.
class SceneView {
 public:
  /// Samples per pixel of the scene picture from now on (MSAA; 1: none): each sample is exposed
  /// and tone-mapped before a pixel's samples are averaged. Throws lightpack::Error for a count
  /// this GL does not offer. The light-count view stays at one sample. With SampleMethod::Passes
  /// (WebGL 2's, which cannot read one sample of a multisample buffer) 4 samples are 4 passes,
  /// one per sample position (docs/anti-aliasing.md#web); it offers 1 and 4.
  void setSamples(int samples, SampleMethod method = kDefaultSampleMethod);
  /// The renderer's picture, exposed by 2^exposureEV and tone-mapped as a PNG would be.
  void draw(Renderer& renderer, const Camera& camera, glm::ivec4 rect, float exposureEV = 0,
            ToneMapper mapper = ToneMapper::None);
  /// The light-count debug view as a heat map: black 0, red `maxCount` lights or more.
  void drawLightCounts(Renderer& renderer, const Camera& camera, glm::ivec4 rect, float maxCount);
  /// A picture made on the CPU (linear RGB), fitted into `rect` with its aspect kept.
  void drawPicture(const Image& picture, glm::ivec4 rect);

 private:
  Framebuffer& target(glm::ivec4 rect);
  MultisampleTarget& samplesTarget(glm::ivec4 rect);
  void drawSamplePasses(Renderer& renderer, const Camera& camera, glm::ivec4 rect, float exposureEV, ToneMapper mapper);
  std::unique_ptr<Framebuffer> target_;
  std::unique_ptr<Framebuffer> passAverage_;  // WebGL 2: the mapped passes' running average
  std::unique_ptr<MultisampleTarget> samplesTarget_;
  int samples_ = 1;
  SampleMethod method_ = kDefaultSampleMethod;
  ImagePresenter presenter_;
};

}  // namespace lightpack::gl
