#include "lightpack/shading.hpp"

#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace lightpack {

glm::vec3 safeNormalize(glm::vec3 v) {
  const float len = glm::length(v);
  return v * (glm::step(1e-20f, len) / std::max(len, 1e-20f));
}

float distanceFactor(const PackedLight& light, float d, LightFalloff falloff) {
  const glm::vec4 a = light.attenuation;
  if (falloff == LightFalloff::Gltf) {
    const float d2 = d * d;
    const float window = glm::clamp(1.0f - d2 * d2 * a.w, 0.0f, 1.0f);  // clamp(1 - (d / range)⁴, 0, 1)
    return std::max(0.0f, window / std::max(d2, a.x) - a.y);
  }
  const float f = attenuationAt(Attenuation{a.x, a.y, a.z}, d);
  const float fr = a.w;
  return std::max(0.0f, (f - fr) / (1.0f - fr));
}

float spotFactor(const PackedLight& light, glm::vec3 L, LightFalloff falloff) {
  const float cosInner = light.color.w;
  const float cosOuter = light.spotDirection.w;
  const float spotDot = glm::dot(-L, glm::vec3(light.spotDirection));
  const float t = glm::clamp((spotDot - cosOuter) / (cosInner - cosOuter), 0.0f, 1.0f);
  return falloff == LightFalloff::Gltf ? t * t : t;
}

// Mirrors lp_lightFactor in shaders/lightpack/lighting.glsl.
float lightFactor(const PackedLight& light, glm::vec3 P, LightFalloff falloff, glm::vec3& L) {
  const float w = light.position.w;
  const glm::vec3 toLight = glm::vec3(light.position) - w * P;
  const float d = w * glm::length(toLight);
  L = safeNormalize(toLight);
  return distanceFactor(light, d, falloff) * spotFactor(light, L, falloff);
}

// Mirrors lp_accumulateLights in shaders/lightpack/lighting.glsl line by line (docs/lighting-model.md).
LightSum accumulateLights(const SurfacePoint& point, glm::vec3 eye, float shininess,
                          std::span<const PackedLight> lights, LightFalloff falloff) {
  const glm::vec3 P = point.position;
  const glm::vec3 N = safeNormalize(point.normal);
  const glm::vec3 V = safeNormalize(eye - P);
  LightSum sum;
  for (const PackedLight& light : lights) {
    glm::vec3 L;
    const float k = lightFactor(light, P, falloff, L);
    const glm::vec3 color = glm::vec3(light.color);
    const float NdotL = glm::dot(N, L);
    sum.diffuse += k * std::max(0.0f, NdotL) * color;

    const glm::vec3 H = safeNormalize(L + V);
    const float facing = NdotL > 0.0f ? 1.0f : 0.0f;  // no highlight on a surface facing away
    sum.specular += k * facing * std::pow(std::max(0.0f, glm::dot(N, H)), shininess) * color;
  }
  return sum;
}

glm::vec3 shade(const SurfacePoint& point, glm::vec3 eye, const Material& material, glm::vec3 ambient,
                std::span<const PackedLight> lights, LightFalloff falloff) {
  const LightSum sum = accumulateLights(point, eye, material.shininess, lights, falloff);
  const glm::vec3 base = material.baseColor * point.texel;
  return ambient * base + sum.diffuse * base + sum.specular * material.specularColor;
}

glm::vec3 shadeUnlit(const Material& material, glm::vec3 texel, glm::vec3 vertexColor) {
  return material.baseColor * texel * vertexColor;
}

}  // namespace lightpack
