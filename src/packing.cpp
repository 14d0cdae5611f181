#include "lightpack/packing.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace lightpack {

PackedLight pack(const Light& light, int lightIndex) {
  requireValid(light, lightIndex);
  PackedLight out;
  const glm::vec3 radiance = light.color * light.intensity;

  if (light.type == LightType::Directional) {
    // w = 0: xyz is the unit direction *to* the light, so toLight = xyz - 0 * P (lecture).
    out.position = glm::vec4(-glm::normalize(light.direction), 0.0f);
    out.attenuation = glm::vec4(1, 0, 0, 0);  // f = min(1, 1/1) = 1, no range
  } else {
    out.position = glm::vec4(light.position, 1.0f);
    const Attenuation& a = light.attenuation;
    out.attenuation = glm::vec4(a.constant, a.linear, a.quadratic, attenuationAtRange(light));
  }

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

std::vector<PackedLight> pack(std::span<const Light> lights) {
  std::vector<PackedLight> out;
  out.reserve(lights.size());
  for (std::size_t i = 0; i < lights.size(); ++i) out.push_back(pack(lights[i], static_cast<int>(i)));
  return out;
}

}  // namespace lightpack
