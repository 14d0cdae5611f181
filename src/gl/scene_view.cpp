#include "lightpack/gl/scene_view.hpp"

#include "lightpack/error.hpp"
#include "lightpack/frame_view.hpp"
#include "lightpack/gl/gl_api.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <vector>

namespace lightpack::gl {

Framebuffer& SceneView::target(glm::ivec4 rect) {
  const glm::ivec2 size{std::max(rect.z, 1), std::max(rect.w, 1)};
  if (!target_ || target_->size() != size) target_ = std::make_unique<Framebuffer>(size);
  target_->bind();
  return *target_;
}

MultisampleTarget& SceneView::samplesTarget(glm::ivec4 rect) {
  const glm::ivec2 size{std::max(rect.z, 1), std::max(rect.w, 1)};
  if (!samplesTarget_ || samplesTarget_->size() != size || samplesTarget_->samples() != samples_) {
    samplesTarget_ = std::make_unique<MultisampleTarget>(size, samples_);
  }
  samplesTarget_->bind();
  return *samplesTarget_;
}

namespace {
// The standard 4× positions (1/16 pixel from the centre; Mesa's llvmpipe and most GPUs use them).
constexpr glm::vec2 kSamplePattern4[] = {{-2 / 16.0f, -6 / 16.0f}, {6 / 16.0f, -2 / 16.0f},
                                         {-6 / 16.0f, 2 / 16.0f}, {2 / 16.0f, 6 / 16.0f}};
}  // namespace

void SceneView::setSamples(int samples, SampleMethod method) {
  if (method == SampleMethod::Multisample) {
    checkSampleCount(samples);
  } else if (samples != 1 && samples != static_cast<int>(std::size(kSamplePattern4))) {
    throw Error(fmt::format("samples drawn as passes are 1 or 4 per pixel, not {}", samples));
  }
  samples_ = samples;
  method_ = method;
  samplesTarget_.reset();
  passAverage_.reset();
}

// WebGL 2 has no sampler2DMS (GLSL ES 3.00), so a multisample buffer's samples cannot be mapped
// one by one before the resolve. The samples are passes instead: the scene drawn once per pattern
// position, each pass exposed, tone-mapped and clamped, then added with weight 1/N to a float
// average that is sRGB-encoded last: the desktop resolve's per-sample mapping, at N× the shading.
void SceneView::drawSamplePasses(Renderer& renderer, const Camera& camera, glm::ivec4 rect, float exposureEV,
                                 ToneMapper mapper) {
  const glm::ivec2 size = target(rect).size();
  if (!passAverage_ || passAverage_->size() != size) passAverage_ = std::make_unique<Framebuffer>(size);
  passAverage_->bind();
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  const FrameView view = FrameView::of(camera, size);
  for (const glm::vec2 offset : kSamplePattern4) {
    target_->bind();
    renderer.draw(view.shifted(offset, size), size);
    passAverage_->bind();
    glEnable(GL_BLEND);
    glBlendColor(0, 0, 0, 1.0f / static_cast<float>(std::size(kSamplePattern4)));
    glBlendFunc(GL_CONSTANT_ALPHA, GL_ONE);
    presenter_.drawMapped(target_->colorTexture(), {0, 0, size.x, size.y}, exposureEV, mapper);
    glDisable(GL_BLEND);
  }
  glBlendFunc(GL_ONE, GL_ZERO);  // GL's defaults again
  glBlendColor(0, 0, 0, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  presenter_.drawImage(passAverage_->colorTexture(), rect);  // already mapped: the sRGB encoding alone
}

void SceneView::draw(Renderer& renderer, const Camera& camera, glm::ivec4 rect, float exposureEV, ToneMapper mapper) {
  if (samples_ > 1 && method_ == SampleMethod::Passes) return drawSamplePasses(renderer, camera, rect, exposureEV, mapper);
  if (samples_ > 1) {
    renderer.draw(camera, samplesTarget(rect).size());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    presenter_.resolveForDisplay(*samplesTarget_, rect, exposureEV, mapper);
    return;
  }
  renderer.draw(camera, target(rect).size());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  presenter_.drawImage(target_->colorTexture(), rect, exposureEV, mapper);
}

void SceneView::drawLightCounts(Renderer& renderer, const Camera& camera, glm::ivec4 rect, float maxCount) {
  renderer.drawLightCounts(camera, target(rect).size());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  presenter_.drawHeatMap(target_->colorTexture(), rect, maxCount);
}

void SceneView::drawPicture(const Image& picture, glm::ivec4 rect) {
  if (picture.width == 0 || picture.height == 0) return;
  // GL rows go bottom first; the picture's top row first.
  std::vector<float> rows(picture.rgba.size());
  const std::size_t rowFloats = static_cast<std::size_t>(picture.width) * 4;
  for (int y = 0; y < picture.height; ++y) {
    std::copy_n(picture.pixel(0, picture.height - 1 - y), rowFloats, rows.begin() + static_cast<std::ptrdiff_t>(y * rowFloats));
  }
  const FloatTexture2D texture({picture.width, picture.height}, rows);
  const float scale = std::min(static_cast<float>(rect.z) / static_cast<float>(picture.width),
                               static_cast<float>(rect.w) / static_cast<float>(picture.height));
  const glm::ivec2 fitted{static_cast<int>(static_cast<float>(picture.width) * scale), static_cast<int>(static_cast<float>(picture.height) * scale)};
  presenter_.drawImage(texture.id(), {rect.x, rect.y + rect.w - fitted.y, fitted.x, fitted.y});
}

}  // namespace lightpack::gl
