#include "lightpack/error.hpp"
#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/light_uniforms.hpp"
#include "lightpack/gl/multisample.hpp"
#include "lightpack/gl/presenter.hpp"
#include "lightpack/gl/testing.hpp"
#include "renderer_base.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <cstring>
#include <functional>
#include <glm/matrix.hpp>
#include <optional>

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
  if (kind == RendererKind::Forward) return makeForwardRenderer(scene, assets, options);
  return makeClusteredRenderer(scene, assets, kind == RendererKind::BruteForce, options);
}

struct ProgramCache::Entries {
  std::map<std::string, std::shared_ptr<GeometryProgram>> byKey;
};
ProgramCache::ProgramCache() : entries_(std::make_unique<Entries>()) {}
ProgramCache::~ProgramCache() = default;
std::size_t ProgramCache::size() const { return entries_->byKey.size(); }

namespace {
// What makes two passes' programs the same: their stages, defines and model.
std::string cacheKey(const ProgramSources& sources, ShadingModel model, bool counts) {
  std::string key = fmt::format("{}|{}|{}|{}|{}", sources.vertex, sources.fragment, toString(model), counts, sources.warnUnused);
  for (const auto& [name, value] : sources.defines) key += "|" + name + "=" + value;
  return key;
}
}  // namespace

GeometryProgram& RendererBase::program(Pass pass) {
  std::shared_ptr<GeometryProgram>& p = programs_[static_cast<std::size_t>(pass)];
  if (!p) {
    const ShadingModel model = pass == Pass::Pbr ? ShadingModel::Pbr : pass == Pass::Unlit ? ShadingModel::Unlit : ShadingModel::BlinnPhong;
    ProgramSources passSources = sources(pass);
    passSources.warnUnused = isLit(pass);  // the unlit pass reads none of the lights it is given
    const bool shareable = programCache_ && !passSources.library;  // the built-in shaders only
    const std::string key = shareable ? cacheKey(passSources, model, pass == Pass::Counts) : "";
    if (shareable) {
      if (const auto it = programCache_->entries().byKey.find(key); it != programCache_->entries().byKey.end()) p = it->second;
    }
    if (!p) {
      const auto start = std::chrono::steady_clock::now();
      p = std::make_shared<GeometryProgram>(passSources, model, pass == Pass::Counts);
      stats_.programBuildMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      if (shareable) programCache_->entries().byKey[key] = p;
    }
  }
  return *p;
}

namespace {
Pass passOf(ShadingModel model) {
  switch (model) {
    case ShadingModel::Pbr: return Pass::Pbr;
    case ShadingModel::Unlit: return Pass::Unlit;
    case ShadingModel::BlinnPhong: break;
  }
  return Pass::BlinnPhong;
}
}  // namespace

std::vector<std::pair<std::string, std::string>> RendererBase::passDefines(Pass pass) const {
  auto defines = falloffDefines(falloff_);
  if (pass == Pass::Pbr) defines.emplace_back("LP_SHADING_PBR", "1");
  if (pass == Pass::Unlit) defines.emplace_back("LP_SHADING_UNLIT", "1");
  if (pass == Pass::Counts) defines.emplace_back("LP_COUNT_LIGHTS", "1");
  if (loop_ == LightLoop::EarlyOut) defines.emplace_back("LP_EARLY_OUT", "1");
  if (shadows_ && isLit(pass)) {
    for (auto& define : shadowDefines()) defines.push_back(std::move(define));
  }
  if (environment_ && isLit(pass)) defines.emplace_back("LP_ENVIRONMENT", "1");
  if (pass == Pass::Pbr && pbrFeatures_.clearcoat) defines.emplace_back("LP_CLEARCOAT", "1");
  if (pass == Pass::Pbr && pbrFeatures_.specularTextures) defines.emplace_back("LP_SPECULAR_TEXTURES", "1");
  return defines;
}

void RendererBase::setMaterials(const std::map<std::string, SceneMaterial>& materials) {
  geometry_.setMaterials(materials);
  if (geometry_.pbrFeatures() != pbrFeatures_) {  // the PBR program gains or loses a feature
    pbrFeatures_ = geometry_.pbrFeatures();
    programs_[static_cast<std::size_t>(Pass::Pbr)].reset();
  }
}

void RendererBase::setEnvironment(std::shared_ptr<const EnvironmentMaps> maps, float intensity, float rotationDegrees,
                                  Background background) {
  background_ = background;
  // Programs are compiled anew when the environment comes or goes: without LP_ENVIRONMENT a
  // program is exactly what it was before environments existed.
  if (static_cast<bool>(maps) != static_cast<bool>(environment_)) {
    for (auto& p : programs_) p.reset();
  }
  environment_ = std::move(maps);
  environmentIntensity_ = intensity;
  environmentRotation_ = rotationDegrees;
}

void RendererBase::setLights(std::span<const Light> lights) {
  checkLights(lights);
  lights_.assign(lights);
  // A light keeps its exclusion while it still asks for a shadow, so that a caller replacing
  // the lights every frame (the viewer, bench) shades it once, not twice; drawShadows() decides.
  for (int s = 0; s < lights_.slotCount(); ++s) {
    if (lights_.excluded(s) && !lights[static_cast<std::size_t>(s)].shadow) lights_.exclude(s, false);
  }
  updateShadowState();
}

void RendererBase::updateShadowState() {
  const std::span<const Light> lights = lightList();
  const bool casting = std::any_of(lights.begin(), lights.end(), [](const Light& l) { return l.shadow.has_value(); });
  if (casting != shadows_.has_value()) {
    for (auto& p : programs_) p.reset();
    if (casting) shadows_.emplace(); else shadows_.reset();
  }
  if (!casting) lights_.includeAll();
}

void RendererBase::drawShadows(const FrameView& view) {
  stats_.shadowPassMs = 0;
  if (!shadows_) return;
  const auto start = std::chrono::steady_clock::now();
  shadows_->render(lightList(), falloff_, view, geometry_);
  std::vector<bool> mapped(static_cast<std::size_t>(lights_.slotCount()), false);
  for (const ShadowMap& map : shadows_->plan().maps) mapped[static_cast<std::size_t>(map.light)] = true;
  for (int s = 0; s < lights_.slotCount(); ++s) lights_.exclude(s, mapped[static_cast<std::size_t>(s)]);
  if (finishShadowPasses_) glFinish();
  stats_.shadowPassMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::vector<Image> RendererBase::shadowMapLayers() const {
  std::vector<Image> layers;
  if (!shadows_) return layers;
  const int side = shadows_->layerSide();
  for (int layer = 0; layer < shadows_->plan().layers; ++layer) {
    const std::vector<float> depth = shadows_->readLayer(layer);
    Image image{side, side, std::vector<float>(depth.size() * 4)};
    for (int y = 0; y < side; ++y) {
      for (int x = 0; x < side; ++x) {
        const float d = depth[static_cast<std::size_t>(side - 1 - y) * static_cast<std::size_t>(side) + static_cast<std::size_t>(x)];
        float* pixel = image.pixel(x, y);
        pixel[0] = pixel[1] = pixel[2] = d;
        pixel[3] = 1;
      }
    }
    layers.push_back(std::move(image));
  }
  return layers;
}

void RendererBase::drawLightCounts(const FrameView& view, glm::ivec2 viewport) {
  lights_.includeAll();  // the light-count view has no shadow loop: it counts every light on the layout's path
  drawFrame(view, viewport, true);
}

void RendererBase::drawBackground(const FrameView& view) {
  // "none" is transparent with or without an environment (thumbnails): alpha 0 where nothing is drawn.
  const bool none = background_ == Background::None;
  const glm::vec3 flat = environment_ && background_ == Background::Color ? environment_->meanRadiance() * environmentIntensity_ : glm::vec3(0);
  glClearColor(flat.r, flat.g, flat.b, none ? 0.0f : 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (!environment_ || (background_ != Background::Sharp && background_ != Background::Blurred)) return;
  if (!backgroundProgram_) {
    backgroundProgram_.emplace(ProgramSources{"present.vert", "environment_background.frag", {}});
    backgroundTriangle_ = VertexArray();
  }
  Program& p = *backgroundProgram_;
  environment_->bind(p, texture_units::kEnvironment, environmentIntensity_, environmentRotation_);
  p.setUniform("inverseViewProj", glm::inverse(view.projection * view.view));
  p.setUniform("roughness", background_ == Background::Sharp ? 0.0f : 0.5f);
  p.updateUniforms();
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  backgroundTriangle_.bind();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  glUseProgram(0);
}

void RendererBase::drawScene(const FrameView& view, glm::ivec2 viewport, bool counts) {
  glViewport(0, 0, viewport.x, viewport.y);
  if (counts) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  } else {
    drawBackground(view);
  }
  std::array<bool, kPassCount> prepared{};
  geometry_.draw([&](ShadingModel model) -> GeometryProgram& {
    const Pass pass = counts ? Pass::Counts : passOf(model);
    GeometryProgram& p = program(pass);
    if (!prepared[static_cast<std::size_t>(pass)]) {
      prepared[static_cast<std::size_t>(pass)] = true;
      p.setFrame(view, ambient_);
      prepare(p, pass);
      if (shadows_ && isLit(pass)) shadows_->bind(p.program, texture_units::kShadowMaps, lightList(), falloff_);
      if (environment_ && isLit(pass)) {
        environment_->bind(p.program, texture_units::kEnvironment, environmentIntensity_, environmentRotation_);
      }
    }
    return p;
  }, view.eye);
  if (environment_) EnvironmentMaps::unbind(texture_units::kEnvironment);
}

namespace {

int testTileSide = 0;  // testing::setMaxTileSide

// The side of the tiles an image of `size` is drawn in: kMaxTileSide, or less where this GL's
// renderbuffers, textures or viewports are smaller.
int tileSide() {
  if (testTileSide > 0) return testTileSide;
  GLint renderbuffer = 0, texture = 0, viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &texture);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  return std::min({kMaxTileSide, renderbuffer, texture, viewport[0], viewport[1]});
}

// A framebuffer of the size asked for, made anew only when the size changes: the tiles of one
// image share it (allocating a 4096² float target per tile cost more than drawing it).
const Framebuffer& sized(std::optional<Framebuffer>& cached, glm::ivec2 size) {
  if (!cached || cached->size() != size) cached.emplace(size);
  return *cached;
}

// Calls draw(tile view, tile size, target) for every tile of a `size` image and stitches what the
// targets hold into one image (rows top first).
Image tiled(const FrameView& full, glm::ivec2 size,
            const std::function<void(const FrameView&, glm::ivec2, const Framebuffer&)>& draw, int largestSide = kMaxTileSide) {
  const int side = std::min(tileSide(), largestSide);
  Image image{size.x, size.y, std::vector<float>(static_cast<std::size_t>(size.x) * size.y * 4)};
  std::optional<Framebuffer> target;
  std::vector<float> part;  // one tile, bottom row first
  for (int y0 = 0; y0 < size.y; y0 += side) {
    for (int x0 = 0; x0 < size.x; x0 += side) {
      const glm::ivec2 origin{x0, y0}, extent{std::min(side, size.x - x0), std::min(side, size.y - y0)};
      const Framebuffer& fb = sized(target, extent);
      fb.bind();
      draw(full.tile(size, origin, extent), extent, fb);
      fb.readRgba(part);
      // GL's origin is the bottom row: tile row r (from the bottom) is image row size.y − 1 − y0 − r.
      const std::size_t rowFloats = static_cast<std::size_t>(extent.x) * 4;
      for (int row = 0; row < extent.y; ++row) {
        std::memcpy(image.pixel(x0, size.y - 1 - y0 - row), &part[static_cast<std::size_t>(row) * rowFloats],
                    rowFloats * sizeof(float));
      }
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return image;
}

float largestRed(const Image& image) {
  float largest = 0;
  for (std::size_t p = 0; p < image.rgba.size(); p += 4) largest = std::max(largest, image.rgba[p]);
  return largest;
}

}  // namespace

void testing::setMaxTileSide(int side) { testTileSide = side; }

Image Renderer::render(const Camera& camera, glm::ivec2 size, const Sampling& sampling) {
  if (sampling.samples == 1) {
    Image image = tiled(FrameView::of(camera, size), size, [&](const FrameView& view, glm::ivec2 extent, const Framebuffer&) {
      draw(view, extent);
    });
    if (!sampling.display) return image;
    // Clamped as each sample of a multisample target is, so that a supersampled picture averages
    // display values too (the PNG writer's own clamp then changes nothing).
    image = toneMapped(std::move(image), sampling.display->exposureEV, sampling.display->mapper);
    for (std::size_t p = 0; p < image.rgba.size(); p += 4) {
      for (std::size_t c = 0; c < 3; ++c) image.rgba[p + c] = std::clamp(image.rgba[p + c], 0.0f, 1.0f);
    }
    return image;
  }
  checkSampleCount(sampling.samples);
  ImagePresenter resolver;
  std::optional<MultisampleTarget> samples;
  return tiled(FrameView::of(camera, size), size, [&](const FrameView& view, glm::ivec2 extent, const Framebuffer& out) {
    if (!samples || samples->size() != extent) samples.emplace(extent, sampling.samples);
    samples->bind();
    draw(view, extent);
    out.bind();
    const glm::ivec4 rect{0, 0, extent.x, extent.y};
    if (sampling.display) {
      resolver.resolveForDisplay(*samples, rect, sampling.display->exposureEV, sampling.display->mapper, /*linearOutput=*/true);
    } else {
      resolver.resolveLinear(*samples, rect);
    }
  }, kMaxMultisampleTileSide);
}

Image Renderer::renderLightCounts(const Camera& camera, glm::ivec2 size) {
  return tiled(FrameView::of(camera, size), size, [&](const FrameView& view, glm::ivec2 extent, const Framebuffer&) {
    drawLightCounts(view, extent);
  });
}

Image Renderer::renderHeatMap(const Camera& camera, glm::ivec2 size, float maxCount, float* largest) {
  if (maxCount <= 0 || largest) {
    const float most = largestRed(renderLightCounts(camera, size));
    if (largest) *largest = most;
    if (maxCount <= 0) maxCount = most;
  }
  ImagePresenter presenter;
  std::optional<Framebuffer> countsTarget;
  return tiled(FrameView::of(camera, size), size, [&](const FrameView& view, glm::ivec2 extent, const Framebuffer& out) {
    const Framebuffer& counts = sized(countsTarget, extent);
    counts.bind();
    drawLightCounts(view, extent);
    out.bind();
    presenter.drawHeatMap(counts.colorTexture(), {0, 0, extent.x, extent.y}, maxCount, /*linear=*/true);
  });
}

}  // namespace lightpack::gl
