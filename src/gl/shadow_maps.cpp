// Shadow maps on the GPU (docs/shadows.md): one depth array for the frame, a depth pass per layer.
#include "shadow_maps.hpp"

#include "lightpack/error.hpp"
#include "lightpack/log.hpp"
#include "lightpack/packing.hpp"

#include "lightpack/gl/gl_api.hpp"
#include <fmt/format.h>

#include <algorithm>
#include <array>

namespace lightpack::gl {

std::vector<std::pair<std::string, std::string>> shadowDefines() {
  return {{"LP_SHADOWS", "1"},
          {"LP_SHADOW_SLOTS", std::to_string(kShadowSlots)},
          {"LP_SHADOW_CASCADES", std::to_string(kShadowCascades)},
          {"LP_CUBE_BORDER", std::to_string(kCubeBorderTexels)}};
}

int shadowUniformVectors() {
  const int matrices = 4 * (kShadowSlots + kShadowCascades);
  // + per slot its light (4), mapping and offsets; the cascades' two, the view row, the count.
  return matrices + 6 * kShadowSlots + 4;
}

void checkShadowMemory(const ShadowPlan& plan, std::span<const Light> lights) {
  if (plan.maps.empty()) return;
  GLint maxSide = 0, maxLayers = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSide);
  glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &maxLayers);
  const auto bytes = [&](int side) { return std::uint64_t(plan.layers) * std::uint64_t(side) * std::uint64_t(side) * 4; };
  if (bytes(plan.layerSize) <= kMaxShadowMapBytes && plan.layerSize <= maxSide && plan.layers <= maxLayers) return;
  // The light that sets the side; the largest power of two that fits both limits.
  const ShadowMap& largest = *std::max_element(plan.maps.begin(), plan.maps.end(),
                                               [](const ShadowMap& a, const ShadowMap& b) { return a.resolution < b.resolution; });
  int fits = kMinShadowResolution;
  while (fits * 2 <= maxSide && bytes(fits * 2) <= kMaxShadowMapBytes) fits *= 2;
  const Light& light = lights[static_cast<std::size_t>(largest.light)];
  throw Error(fmt::format("shadow maps: {} layers of {}² depth texels need {:.2f} GiB; lightpack allocates at most {} "
                          "GiB for them (this GL: {}² and {} layers at most). Light {} ({}, shadow.resolution {}) sets "
                          "the side: lower it to {} or less, or shadow fewer lights",
                          plan.layers, plan.layerSize, static_cast<double>(bytes(plan.layerSize)) / double(1u << 30),
                          kMaxShadowMapBytes >> 30, maxSide, maxLayers, largest.light, toString(light.type),
                          largest.resolution, fits));
}

ShadowMaps::ShadowMaps()
    : depthProgram_(ProgramSources{"forward.vert", "depth.frag", {}, nullptr, false}),
      depthWorld_(depthProgram_.slot("worldMatrix")),
      depthViewProj_(depthProgram_.slot("viewProjMatrix")) {}

void ShadowMaps::logRefused(std::span<const Light> lights) {
  for (int index : plan_.refused) {
    if (!logged_.insert(index).second) continue;
    logWarning(fmt::format("shadows: light {} ({}) gets no shadow map: a frame has at most {} shadowed spot and "
                           "point lights and 1 directional light, the most important at the camera "
                           "(docs/shadows.md#the-budget)",
                           index, toString(lights[static_cast<std::size_t>(index)].type), kMaxShadowedLights));
  }
}

void ShadowMaps::render(std::span<const Light> lights, LightFalloff falloff, const FrameView& view,
                        SceneGeometry& geometry) {
  plan_ = planShadows(lights, falloff, view, geometry.bounds());
  logRefused(lights);
  viewDepthRow_ = -glm::vec4(view.view[0][2], view.view[1][2], view.view[2][2], view.view[3][2]);
  if (plan_.maps.empty()) return;
  checkShadowMemory(plan_, lights);
  GLint framebuffer = 0;  // before the array is made: making one binds its framebuffer
  std::array<GLint, 4> viewport{};
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
  glGetIntegerv(GL_VIEWPORT, viewport.data());
  if (!maps_ || maps_->side() < plan_.layerSize || maps_->layers() < plan_.layers) {
    // Grows only: a frame that needs fewer layers, or smaller ones, reuses the array.
    const int side = maps_ ? std::max(maps_->side(), plan_.layerSize) : plan_.layerSize;
    const int layers = maps_ ? std::max(maps_->layers(), plan_.layers) : plan_.layers;
    maps_.emplace(side, layers);
  }
  for (const ShadowMap& map : plan_.maps) {
    glViewport(0, 0, map.resolution, map.resolution);
    for (std::size_t layer = 0; layer < map.viewProjections.size(); ++layer) {
      maps_->drawInto(map.firstLayer + static_cast<int>(layer));
      depthProgram_.setUniform(depthViewProj_, map.viewProjections[layer]);
      const bool leftOut = geometry.drawOpaqueDepth(depthProgram_, depthWorld_);
      if (leftOut) {  // masked casters, through their mask (blended ones cast no shadow)
        if (!maskProgram_) maskProgram_.emplace(ProgramSources{"forward.vert", "shadow_mask.frag", {}, nullptr, false}, ShadingModel::Unlit, false);
        maskProgram_->program.setUniform(maskProgram_->viewProj, map.viewProjections[layer]);
        geometry.drawMaskedDepth(*maskProgram_);
      }
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(framebuffer));
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
}

void ShadowMaps::bind(Program& program, int unit, std::span<const Light> lights, LightFalloff falloff) const {
  std::array<glm::mat4, kShadowSlots + kShadowCascades> matrices{};
  std::array<glm::vec4, kShadowSlots> mapping{}, offsets{};
  std::array<glm::vec4, kLightArrayCount * kShadowSlots> packedLights{};
  glm::vec4 cascadeEnds{0}, cascadeTexels{0};
  const float side = static_cast<float>(maps_ ? maps_->side() : 1);
  for (const ShadowMap& map : plan_.maps) {
    const auto slot = static_cast<std::size_t>(map.slot);
    const PackedLight light = pack(lights[static_cast<std::size_t>(map.light)], map.slot, falloff);
    for (int f = 0; f < kLightArrayCount; ++f) packedLights[kLightArrayCount * slot + static_cast<std::size_t>(f)] = light.*kLightArrayFields[f].member;
    mapping[slot] = {static_cast<float>(map.kind), static_cast<float>(map.firstLayer),
                     static_cast<float>(map.resolution) / side, map.texelPerDepth};
    offsets[slot] = {map.settings.normalOffset, map.settings.bias, map.near, map.far};
    if (map.kind == ShadowKind::Cascades) {
      std::copy(map.viewProjections.begin(), map.viewProjections.end(), matrices.begin() + kShadowSlots);
      cascadeEnds = map.cascadeEnds;
      cascadeTexels = map.cascadeTexels;
    } else if (map.kind == ShadowKind::Perspective) {
      matrices[slot] = map.viewProjections.front();
    }
  }
  program.setUniform("lp_shadowCount", static_cast<int>(plan_.maps.size()));
  program.setUniform("lp_shadowLights", std::span<const glm::vec4>(packedLights));
  program.setUniform("lp_shadowMatrices", std::span<const glm::mat4>(matrices));
  program.setUniform("lp_shadowMapping", std::span<const glm::vec4>(mapping));
  program.setUniform("lp_shadowOffsets", std::span<const glm::vec4>(offsets));
  program.setUniform("lp_cascadeEnds", cascadeEnds);
  program.setUniform("lp_cascadeTexels", cascadeTexels);
  program.setUniform("lp_viewDepthRow", viewDepthRow_);
  program.setUniform("lp_shadowMaps", unit);
  if (maps_) maps_->bind(unit);
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace lightpack::gl
