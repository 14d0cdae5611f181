// The packed GPU light (docs/light-layouts.md): four vec4 per light, in both layouts. This header is the one source
// of truth for it on the C++ side; shaders/lightpack/uniform_array_lights.glsl declares the same arrays, and
// tests/gl checks the two agree through the linked program's reflection.
//
// The packer is the one place where angles become cosines, directions become directions *to*
// the light and ranges become fr, so that the per-fragment loop needs no branch at all.
#pragma once

#include "lightpack/light.hpp"

#include <glm/vec4.hpp>

#include <span>
#include <vector>

namespace lightpack {

/// The uniform array names, exactly as the shader declares them.
namespace uniform_names {
inline constexpr const char* kPositions = "lightPositions";
inline constexpr const char* kColors = "lightColors";
inline constexpr const char* kSpotDirections = "spotlightDirections";
inline constexpr const char* kAttenuations = "lightAttenuations";
inline constexpr const char* kCount = "lightCount";
}  // namespace uniform_names

/// The lecture's MAX_LIGHTS: the default capacity of the forward (uniform-array) path.
inline constexpr int kDefaultMaxLights = 8;

/// The smallest cos(inner) - cos(outer) the packer emits, so a hard edge never divides by 0.
inline constexpr float kMinSpotCosineBand = 1e-4f;

/// Cosines packed for a light that is not a spotlight: spotF = clamp(spotDot + 2, 0, 1) = 1 for
/// every spotDot in [-1, 1] (the lecture: "set cos_spot_angle to anything <= -1").
inline constexpr float kOmniCosOuter = -2.0f;
inline constexpr float kOmniCosInner = -1.0f;

/// One light in the uniform-array layout. Element i of each uniform array holds light i's field.
struct PackedLight {
  /// lightPositions[i]: xyz = world position, w = 1 (positional); or
  ///                    xyz = unit direction *to* the light, w = 0 (directional).
  glm::vec4 position{0, 0, 0, 1};
  /// lightColors[i]: rgb = color * intensity (linear, may exceed 1), w = cos(innerAngle)
  ///                 (-1 for lights that are not spotlights).
  glm::vec4 color{0, 0, 0, kOmniCosInner};
  /// spotlightDirections[i]: xyz = unit spot axis (the way the light travels), w = cos(outerAngle)
  ///                         (-2 for lights that are not spotlights; axis then (0, 0, -1)).
  glm::vec4 spotDirection{0, 0, -1, kOmniCosOuter};
  /// lightAttenuations[i], the lecture's falloff: xyz = A0, A1, A2; w = fr = f(range), 0 for no
  ///                       range. Directional lights: (1, 0, 0, 0), so f = 1.
  ///                       The glTF falloff: x = the smallest d² (1e-4; directional lights 1, so
  ///                       f = 1 at d = 0), y = fr, the automatic range's cut (0: none), z = 0,
  ///                       w = 1 / range⁴ (0: no range), so f = max(0, window / max(d², x) - y).
  glm::vec4 attenuation{1, 0, 0, 0};

  friend bool operator==(const PackedLight&, const PackedLight&) = default;
};
static_assert(sizeof(PackedLight) == 4 * sizeof(glm::vec4), "four vec4 per light, no padding");

/// The vec4 fields of a packed light: one uniform array each in the uniform-array layout, one
/// texel each (in this order) in the texel-table layout.
enum class LightArray { Positions, Colors, SpotDirections, Attenuations };
inline constexpr int kLightArrayCount = 4;

/// Each field: its uniform array's name and its member of PackedLight. The one table that ties
/// them; a new field is a new member, a new row and its GLSL reads (docs/architecture.md#adding-a-light-field).
struct LightArrayField {
  LightArray which;
  const char* uniformName;
  glm::vec4 PackedLight::*member;
};
inline constexpr LightArrayField kLightArrayFields[kLightArrayCount] = {
    {LightArray::Positions, uniform_names::kPositions, &PackedLight::position},
    {LightArray::Colors, uniform_names::kColors, &PackedLight::color},
    {LightArray::SpotDirections, uniform_names::kSpotDirections, &PackedLight::spotDirection},
    {LightArray::Attenuations, uniform_names::kAttenuations, &PackedLight::attenuation},
};
static_assert(kLightArrayCount * sizeof(glm::vec4) == sizeof(PackedLight), "a row per PackedLight member");

/// Field `which` of `light`.
inline const glm::vec4& field(const PackedLight& light, LightArray which) {
  return light.*kLightArrayFields[static_cast<int>(which)].member;
}
inline glm::vec4& field(PackedLight& light, LightArray which) {
  return light.*kLightArrayFields[static_cast<int>(which)].member;
}

/// A slot that contributes exactly nothing (black, unattenuated, not a spot).
inline constexpr PackedLight kDarkLight{};

/// The glTF falloff's floor on d², KHR_lights_punctual's reference code (no 1/0 at the light).
inline constexpr float kGltfMinDistanceSquared = 1e-4f;

/// Packs one light for `falloff`. Throws lightpack::Error (naming `lightIndex`) if the light is
/// invalid under it.
PackedLight pack(const Light& light, int lightIndex = 0, LightFalloff falloff = LightFalloff::ConstantLinearQuadratic);

/// Packs every light in order.
std::vector<PackedLight> pack(std::span<const Light> lights, LightFalloff falloff = LightFalloff::ConstantLinearQuadratic);

}  // namespace lightpack
