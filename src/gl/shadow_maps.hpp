// The shadow maps of a frame on the GPU (docs/shadows.md), private to lightpack::gl: plans them
// (lightpack::planShadows), draws their depth passes from a scene's opaque objects, and hands
// shaders/lightpack/shadows.glsl its uniforms.
#pragma once

#include <cstdint>

#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/program.hpp"
#include "lightpack/shadows.hpp"
#include "scene_geometry.hpp"

#include <optional>
#include <set>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace lightpack::gl {

/// The `#define`s of a program that reads shadows: LP_SHADOWS and the slot counts.
std::vector<std::pair<std::string, std::string>> shadowDefines();

/// Vec4 uniforms shadows.glsl and shadowed_lights.glsl take in a fragment stage (the forward
/// budget counts them).
int shadowUniformVectors();

/// The most memory the shadow maps' depth array may take: every layer at the largest resolution
/// asked for, 4 bytes a texel (a point light's six faces at 8192² would be 1.5 GiB).
inline constexpr std::uint64_t kMaxShadowMapBytes = std::uint64_t{1} << 30;

/// Throws lightpack::Error, before anything is allocated, when `plan`'s array is over
/// kMaxShadowMapBytes or this GL's limits, naming the light whose resolution sets the layers'
/// side and the largest resolution that fits.
void checkShadowMemory(const ShadowPlan& plan, std::span<const Light> lights);

class ShadowMaps {
 public:
  ShadowMaps();

  /// Plans this frame's maps for `lights` seen through `view`, and draws each layer's depth pass
  /// of `geometry`'s opaque objects. Keeps the bound framebuffer and the viewport as they were.
  /// Logs a light that asked for a shadow over the budget, once for each light index in this
  /// object's life (a viewer or benchmark replaces its lights every frame).
  void render(std::span<const Light> lights, LightFalloff falloff, const FrameView& view, SceneGeometry& geometry);
  /// Binds the maps to texture unit `unit` and sets the uniforms of shadows.glsl and
  /// shadowed_lights.glsl on `program` (deferred): the last render()'s maps, with their lights
  /// (the same `lights`, packed under `falloff`).
  void bind(Program& program, int unit, std::span<const Light> lights, LightFalloff falloff) const;
  const ShadowPlan& plan() const { return plan_; }
  /// Every layer's depths (side² floats, bottom row first), for debug views.
  std::vector<float> readLayer(int layer) const { return maps_->readLayer(layer); }
  int layerSide() const { return maps_ ? maps_->side() : 0; }

 private:
  void logRefused(std::span<const Light> lights);

  ShadowPlan plan_;
  glm::vec4 viewDepthRow_{0};
  std::optional<DepthArray> maps_;
  Program depthProgram_;
  UniformSlot depthWorld_, depthViewProj_;
  std::optional<GeometryProgram> maskProgram_;  // alpha-masked casters (shadow_mask.frag), made when first needed
  std::set<int> logged_;
};

}  // namespace lightpack::gl
