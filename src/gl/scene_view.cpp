#include "lightpack/gl/scene_view.hpp"

#include "lightpack/gl/gl_api.hpp"

#include <algorithm>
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

void SceneView::setSamples(int samples) {
  checkSampleCount(samples);
  samples_ = samples;
  if (samples_ == 1) samplesTarget_.reset();
}

void SceneView::draw(Renderer& renderer, const Camera& camera, glm::ivec4 rect, float exposureEV, ToneMapper mapper) {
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
