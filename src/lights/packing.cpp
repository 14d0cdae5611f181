#include "lightpack/packing.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace lightpack {

namespace {

// The attenuation vec4 (see PackedLight::attenuation for both encodings).
glm::vec4 packAttenuation(const Light& light, LightFalloff falloff) {
  if (falloff == LightFalloff::Gltf) {
    if (!light.isPositional()) return {1, 0, 0, 0};  // d = 0: f = 1 / max(0, 1) = 1
    const float inverseRange4 = light.range ? 1.0f / std::pow(*light.range, 4.0f) : 0.0f;
    return {kGltfMinDistanceSquared, 0, 0, inverseRange4};
  }
  if (!light.isPositional()) return {1, 0, 0, 0};  // f = min(1, 1/1) = 1, no range
  const Attenuation& a = light.attenuation;
  return {a.constant, a.linear, a.quadratic, attenuationAtRange(light)};
}

}  // namespace

PackedLight pack(const Light& light, int lightIndex, LightFalloff falloff) {
  requireValid(light, lightIndex, falloff);
  PackedLight out;
  const glm::vec3 radiance = light.color * light.intensity;
  // w = 0: xyz is the unit direction *to* the light, so toLight = xyz - 0 * P (lecture).
  out.position = light.type == LightType::Directional ? glm::vec4(-glm::normalize(light.direction), 0.0f)
                                                      : glm::vec4(light.position, 1.0f);
  out.attenuation = packAttenuation(light, falloff);

  float cosInner = kOmniCosInner;
  if (light.type == LightType::Spot) {
    float cosOuter = std::cos(glm::radians(light.outerAngle));
    cosInner = std::cos(glm::radians(light.effectiveInnerAngle()));
    // A hard edge (inner == outer) would divide by zero. Widen the band outward, so that every
    // spotDot >= cos(outer) stays fully lit, exactly the lecture's `spotDot >= cosineMaxSpotAngle`.
    if (cosInner - cosOuter < kMinSpotCosineBand) cosOuter = cosInner - kMinSpotCosineBand;
    out.spotDirection = glm::vec4(glm::normalize(light.direction), cosOuter);
  }
  out.color = glm::vec4(radiance, cosInner);
  return out;
}

std::vector<PackedLight> pack(std::span<const Light> lights, LightFalloff falloff) {
  std::vector<PackedLight> out;
  out.reserve(lights.size());
  for (std::size_t i = 0; i < lights.size(); ++i) out.push_back(pack(lights[i], static_cast<int>(i), falloff));
  return out;
}

}  // namespace lightpack
