#include "lightpack/shading.hpp"

#include <fmt/format.h>
#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace lightpack {

std::vector<Problem> validate(const Material& m) {
  std::vector<Problem> problems;
  auto check = [&](const char* field, glm::vec3 c) {
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) {
      problems.push_back({field, fmt::format("({:g}, {:g}, {:g}) is not finite", c.x, c.y, c.z)});
    } else if (c.x < 0 || c.y < 0 || c.z < 0) {
      problems.push_back({field, fmt::format("({:g}, {:g}, {:g}) has a negative component", c.x, c.y, c.z)});
    }
  };
  check("baseColor", m.baseColor);
  check("specular", m.specularColor);
  if (!std::isfinite(m.shininess)) {
    problems.push_back({"shininess", fmt::format("{:g} is not finite", m.shininess)});
  } else if (m.shininess <= 0) {
    problems.push_back({"shininess", fmt::format("{:g} must be greater than 0 (pow(0, 0) is undefined)",
                                                 m.shininess)});
  }
  return problems;
}

glm::vec3 safeNormalize(glm::vec3 v) {
  const float len = glm::length(v);
  return v * (glm::step(1e-20f, len) / std::max(len, 1e-20f));
}

float distanceFactor(const PackedLight& light, float d) {
  const Attenuation terms{light.attenuation.x, light.attenuation.y, light.attenuation.z};
  const float f = attenuationAt(terms, d);
  const float fr = light.attenuation.w;
  return std::max(0.0f, (f - fr) / (1.0f - fr));
}

float spotFactor(const PackedLight& light, glm::vec3 L) {
  const float cosInner = light.color.w;
  const float cosOuter = light.spotDirection.w;
  const float spotDot = glm::dot(-L, glm::vec3(light.spotDirection));
  return glm::clamp((spotDot - cosOuter) / (cosInner - cosOuter), 0.0f, 1.0f);
}

// Mirrors lp_accumulateLights in shaders/lightpack/lighting.glsl line by line (docs/lighting-model.md).
LightSum accumulateLights(const SurfacePoint& point, glm::vec3 eye, float shininess,
                          std::span<const PackedLight> lights) {
  const glm::vec3 P = point.position;
  const glm::vec3 N = safeNormalize(point.normal);
  const glm::vec3 V = safeNormalize(eye - P);
  LightSum sum;
  for (const PackedLight& light : lights) {
    const float w = light.position.w;
    const glm::vec3 toLight = glm::vec3(light.position) - w * P;
    const float d = w * glm::length(toLight);
    const glm::vec3 L = safeNormalize(toLight);
    const float k = distanceFactor(light, d) * spotFactor(light, L);
    const glm::vec3 color = glm::vec3(light.color);
    const float NdotL = glm::dot(N, L);
    sum.diffuse += k * std::max(0.0f, NdotL) * color;

    const glm::vec3 H = safeNormalize(L + V);
    const float facing = NdotL > 0.0f ? 1.0f : 0.0f;  // no highlight on a surface facing away
    sum.specular += k * facing * std::pow(std::max(0.0f, glm::dot(N, H)), shininess) * color;
  }
  return sum;
}

glm::vec3 shade(const SurfacePoint& point, glm::vec3 eye, const Material& material,
                glm::vec3 ambient, std::span<const PackedLight> lights) {
  const LightSum sum = accumulateLights(point, eye, material.shininess, lights);
  const glm::vec3 base = material.baseColor * point.texel;
  return ambient * base + sum.diffuse * base + sum.specular * material.specularColor;
}

}  // namespace lightpack
