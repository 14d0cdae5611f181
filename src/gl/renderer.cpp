#include "lightpack/error.hpp"
#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/light_uniforms.hpp"
#include "lightpack/gl/presenter.hpp"
#include "renderer_base.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>

namespace lightpack::gl {

RendererKind rendererKindFor(const std::string& name, std::size_t lightCount) {
  for (std::size_t i = 0; i < kRendererNames.size(); ++i) {
    if (name == kRendererNames[i]) return static_cast<RendererKind>(i);
  }
  if (name == "auto") {
    return lightCount <= static_cast<std::size_t>(kDefaultMaxLights) ? RendererKind::Forward : RendererKind::Clustered;
  }
  throw Error(fmt::format("unknown renderer \"{}\" ({}, {}, {} or auto)", name, kRendererNames[0], kRendererNames[1],
                          kRendererNames[2]));
}

const char* toString(RendererKind kind) { return kRendererNames.at(static_cast<std::size_t>(kind)); }

std::unique_ptr<Renderer> makeRenderer(RendererKind kind, const Scene& scene, const SceneAssets& assets,
                                       const RendererOptions& options) {
  if (kind == RendererKind::Forward) return makeForwardRenderer(scene, assets, options.maxLights);
  return makeClusteredRenderer(scene, assets, kind == RendererKind::BruteForce, options.clusters);
}

GeometryProgram& RendererBase::program(Pass pass) {
  std::optional<GeometryProgram>& p = programs_[static_cast<std::size_t>(programSet_)][static_cast<std::size_t>(pass)];
  if (!p) p.emplace(sources(pass), pass == Pass::Pbr ? ShadingModel::Pbr : ShadingModel::BlinnPhong, pass == Pass::Counts);
  return *p;
}

std::vector<std::pair<std::string, std::string>> RendererBase::passDefines(Pass pass) const {
  auto defines = falloffDefines(falloff_);
  if (pass == Pass::Pbr) defines.emplace_back("LP_SHADING_PBR", "1");
  if (pass == Pass::Counts) defines.emplace_back("LP_COUNT_LIGHTS", "1");
  return defines;
}

void RendererBase::drawScene(const Camera& camera, glm::ivec2 viewport, bool counts) {
  glViewport(0, 0, viewport.x, viewport.y);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  std::array<bool, kPassCount> prepared{};
  geometry_.draw([&](ShadingModel model) -> GeometryProgram& {
    const Pass pass = counts ? Pass::Counts : model == ShadingModel::Pbr ? Pass::Pbr : Pass::BlinnPhong;
    GeometryProgram& p = program(pass);
    if (!prepared[static_cast<std::size_t>(pass)]) {
      prepared[static_cast<std::size_t>(pass)] = true;
      p.setFrame(camera, viewport, ambient_);
      prepare(p, pass);
    }
    return p;
  });
}

namespace {

// Draws into a fresh RGBA32F target of `size` and reads it back.
Image offscreen(glm::ivec2 size, const std::function<void(const Framebuffer&)>& draw) {
  Framebuffer target(size);
  target.bind();
  draw(target);
  Image image = target.readImage();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return image;
}

float largestRed(const Image& image) {
  float largest = 0;
  for (std::size_t p = 0; p < image.rgba.size(); p += 4) largest = std::max(largest, image.rgba[p]);
  return largest;
}

}  // namespace

Image Renderer::render(const Camera& camera, glm::ivec2 size) {
  return offscreen(size, [&](const Framebuffer&) { draw(camera, size); });
}

Image Renderer::renderLightCounts(const Camera& camera, glm::ivec2 size) {
  return offscreen(size, [&](const Framebuffer&) { drawLightCounts(camera, size); });
}

Image Renderer::renderHeatMap(const Camera& camera, glm::ivec2 size, float maxCount, float* largest) {
  Framebuffer counts(size);
  counts.bind();
  drawLightCounts(camera, size);
  if (maxCount <= 0 || largest) {
    const float most = largestRed(counts.readImage());
    if (largest) *largest = most;
    if (maxCount <= 0) maxCount = most;
  }
  ImagePresenter presenter;
  return offscreen(size, [&](const Framebuffer&) {
    presenter.drawHeatMap(counts.colorTexture(), {0, 0, size.x, size.y}, maxCount, /*linear=*/true);
  });
}

}  // namespace lightpack::gl
