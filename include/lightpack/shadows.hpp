// Shadow maps, planned on the CPU (docs/shadows.md): which lights get one this frame, and the
// matrices each map is drawn with and read through. No OpenGL here: gl::Renderer draws the
// plan's depth passes, and shaders/lightpack/shadows.glsl reads the maps the way the functions
// below describe (tests/unit/shadows_test.cpp checks the two descriptions agree).
//
//  - Spot lights: one perspective map along the axis, its field of view the cone's plus a margin.
//    A spot wider than kMaxPerspectiveSpotAngle is mapped as a point light.
//  - Point lights: six faces of a cube, each a 90° perspective map in its own layer; the shader
//    picks the face by the major axis of P − light, as a cube map does.
//  - Directional lights: kShadowCascades orthographic maps, each fitted to a slice of the view
//    frustum by a bounding sphere (so its size never changes while the camera turns) whose
//    centre is snapped to whole texels (so that the map does not shimmer when the camera moves).
#pragma once

#include "lightpack/frame_view.hpp"
#include "lightpack/light.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <span>
#include <vector>

namespace lightpack {

/// The budget of one frame: at most this many shadowed spot and point lights …
inline constexpr int kMaxShadowedLights = 16;
/// … plus one directional light's cascades.
inline constexpr int kShadowCascades = 4;
inline constexpr int kCubeFaces = 6;
/// Shader slots: a frame's maps take slots 0, 1, … in the plan's order (most important first).
inline constexpr int kShadowSlots = kMaxShadowedLights + 1;
/// Spots wider than this (half-angle, degrees) are mapped as point lights: six faces.
inline constexpr float kMaxPerspectiveSpotAngle = 60;
/// Texels each cube face draws beyond its 90° on every side, so that the filter's taps at a
/// face's edge read the scene, not a clamped texel (which shadowed surfaces across the seam).
inline constexpr int kCubeBorderTexels = 2;

/// tan of half a cube face's field of view at `resolution`: its 90° square is the middle
/// resolution − 2 kCubeBorderTexels texels.
float cubeFaceTangent(int resolution);

/// An axis-aligned box in world space; empty when min > max.
struct Bounds {
  glm::vec3 min{1e30f};
  glm::vec3 max{-1e30f};
  bool empty() const { return min.x > max.x; }
  void add(glm::vec3 p) { min = glm::min(min, p), max = glm::max(max, p); }
  /// The eight corners, for fitting a projection around them.
  std::array<glm::vec3, 8> corners() const;
};

enum class ShadowKind {
  Perspective = 0,  ///< a spot light: one layer
  Cube = 1,         ///< a point light (or a wide spot): six layers, +X −X +Y −Y +Z −Z
  Cascades = 2,     ///< a directional light: kShadowCascades layers, nearest first
};

/// One light's maps for one frame.
struct ShadowMap {
  int light = -1;           ///< index of the light in the list planned for
  ShadowKind kind = ShadowKind::Perspective;
  int slot = 0;             ///< the shader's slot: its place in the plan
  int firstLayer = 0;       ///< in the frame's depth array
  int resolution = 1024;    ///< texels on a side of each layer's square (from the layer's corner)
  ShadowSettings settings;
  /// World → clip of each layer (1, 6 or kShadowCascades): what its depth pass draws with.
  std::vector<glm::mat4> viewProjections;
  /// Perspective and cube: the world size of one texel per unit of depth along the map's axis
  /// (2 tan(fov / 2) / resolution).
  float texelPerDepth = 0;
  /// Cube: the faces' near and far planes (the shader rebuilds each face's depth from them).
  float near = 0, far = 0;
  /// Cascades: the camera's view depth where each ends, and the world size of one of its texels.
  glm::vec4 cascadeEnds{0};
  glm::vec4 cascadeTexels{0};
};

/// What one frame draws: the maps (most important first), the depth array's size, and who asked
/// and got nothing.
struct ShadowPlan {
  std::vector<ShadowMap> maps;
  int layers = 0;           ///< layers the depth array needs
  int layerSize = 0;        ///< the largest resolution asked for: every layer's side
  std::vector<int> refused; ///< lights that asked for a shadow and are over the budget
};

/// How much a light matters to the viewer, for the budget: its brightest colour × intensity
/// channel times its falloff at the eye (directional lights: no falloff), so that the lights
/// that light what the camera is near are shadowed first.
float shadowImportance(const Light& light, LightFalloff falloff, glm::vec3 eye);

/// The shadows of `lights` for `view`, within the budget: the most important spot and point
/// lights (ties: the lower index) and the most important directional light. `scene` bounds what
/// can cast or receive (the maps' depth ranges, the cascades' reach); empty: no maps.
ShadowPlan planShadows(std::span<const Light> lights, LightFalloff falloff, const FrameView& view, const Bounds& scene);

/// The face of a cube map that direction `v` (from the light) falls in, and where.
struct CubeFaceHit {
  int face = 0;      ///< 0 … 5: +X −X +Y −Y +Z −Z
  glm::vec2 uv{0};   ///< in [0, 1]², v from the layer's bottom row
  float depth = 0;   ///< |major axis component|: the distance along the face's axis
};
CubeFaceHit cubeFaceOf(glm::vec3 v);

/// World → clip of `face` of a cube map at `position`: a square perspective of half-angle
/// atan(`tangent`) whose image puts every direction where cubeFaceOf() says, scaled about the
/// middle by 1 / tangent (the border).
glm::mat4 cubeFaceViewProjection(glm::vec3 position, int face, float near, float far, float tangent = 1);

/// The window depth ([0, 1]) a cube face with planes `near`, `far` stores at axis distance `depth`.
float cubeWindowDepth(float depth, float near, float far);

}  // namespace lightpack
