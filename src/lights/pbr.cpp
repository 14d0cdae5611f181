#include "lightpack/pbr.hpp"

#include "lightpack/shading.hpp"

#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace lightpack {

namespace {
float clamp01(float v) { return glm::clamp(v, 0.0f, 1.0f); }
float pow5(float x) { return x * x * x * x * x; }

// |N × H|² as sin² of the clamped angle: where L + V is too short to have a direction (H = 0),
// or H points away from N (N·H clamped to 0), it is 1, as 1 − (N·H)² gives, which keeps D at
// α² / π (the light fuzzer found both: |N × H|² = 0 there, D = α² / 1e-30 and Vis · D = inf).
float sinSquared(glm::vec3 N, glm::vec3 H) {
  const glm::vec3 NxH = glm::cross(N, H);
  return glm::dot(H, H) > 0.5f && glm::dot(N, H) > 0.0f ? glm::dot(NxH, NxH) : 1.0f;
}
}  // namespace

PbrSurface untexturedSurface(const Material& m) {
  return {m.baseColor,        m.metallic, m.roughness, 1.0f, m.emissive, glm::min(dielectricF0(m), glm::vec3(1)),
          m.specularWeight, m.clearcoat, m.clearcoatRoughness};
}

float ggxDistribution(float NdotH, float sinSquaredNH, float alpha) {
  const float a2 = alpha * alpha;
  // (N·H)² (α² − 1) + 1 = |N × H|² + (N·H)² α² (Filament's form): near the peak of a smooth
  // surface 1 − (N·H)² cancels to nothing in float, |N × H|² keeps its digits.
  const float f = sinSquaredNH + NdotH * NdotH * a2;
  return a2 / std::max(kPi * f * f, 1e-30f);
}

float smithVisibility(float NdotL, float NdotV, float alpha) {
  const float a2 = alpha * alpha;
  const float ggxV = NdotL * std::sqrt(NdotV * NdotV * (1.0f - a2) + a2);
  const float ggxL = NdotV * std::sqrt(NdotL * NdotL * (1.0f - a2) + a2);
  const float denominator = ggxV + ggxL;
  return denominator > 1e-30f ? 0.5f / denominator : 0.0f;  // 0.5 / a denormal is infinite
}

// Mirrors lp_pbrBrdf in shaders/lightpack/pbr.glsl.
glm::vec3 pbrBrdf(glm::vec3 N, glm::vec3 V, glm::vec3 L, const PbrSurface& s) {
  const glm::vec3 H = safeNormalize(L + V);
  const float NdotL = clamp01(glm::dot(N, L));
  const float NdotV = clamp01(glm::dot(N, V));
  const float NdotH = clamp01(glm::dot(N, H));
  const float VdotH = clamp01(glm::dot(V, H));
  const float alpha = std::max(s.roughness * s.roughness, kMinAlpha);  // pbr.glsl's LP_MIN_ALPHA
  const float schlick = pow5(1.0f - VdotH);
  // Schlick with F0 = f0 w and F90 = w (KHR_materials_specular; 0.04 + 0.96 schlick by default).
  const glm::vec3 f0 = s.f0Dielectric * s.specularWeight;
  const glm::vec3 fDielectric = f0 + (glm::vec3(s.specularWeight) - f0) * schlick;
  const glm::vec3 fMetal = s.baseColor + (glm::vec3(1.0f) - s.baseColor) * schlick;
  const float specular = smithVisibility(NdotL, NdotV, alpha) * ggxDistribution(NdotH, sinSquared(N, H), alpha);
  const glm::vec3 dielectric = glm::mix(s.baseColor / kPi, glm::vec3(specular), fDielectric);
  return glm::mix(dielectric, fMetal * specular, s.metallic);
}

glm::vec3 clearcoatNormalOf(const PbrSurface& s, glm::vec3 N) {
  return glm::dot(s.clearcoatNormal, s.clearcoatNormal) > 0.5f ? s.clearcoatNormal : N;
}

float clearcoatWeight(const PbrSurface& s, float NcdotV) {
  return s.clearcoat * (kClearcoatF0 + (1.0f - kClearcoatF0) * pow5(1.0f - clamp01(NcdotV)));
}

// Mirrors lp_pbrReflected in shaders/lightpack/pbr.glsl.
glm::vec3 pbrReflected(glm::vec3 N, glm::vec3 V, glm::vec3 L, const PbrSurface& s) {
  const glm::vec3 base = clamp01(glm::dot(N, L)) * pbrBrdf(N, V, L, s);
  if (s.clearcoat <= 0) return base;
  const glm::vec3 Nc = clearcoatNormalOf(s, N);
  const glm::vec3 H = safeNormalize(L + V);
  const float NcdotL = clamp01(glm::dot(Nc, L)), NcdotV = clamp01(glm::dot(Nc, V));
  const float alpha = std::max(s.clearcoatRoughness * s.clearcoatRoughness, kMinAlpha);
  const float coat = NcdotL * smithVisibility(NcdotL, NcdotV, alpha) *
                     ggxDistribution(clamp01(glm::dot(Nc, H)), sinSquared(Nc, H), alpha);
  return glm::mix(base, glm::vec3(coat), clearcoatWeight(s, NcdotV));
}

glm::vec2 environmentBrdf(float roughness, float NdotV) {
  const glm::vec4 c0{-1.0f, -0.0275f, -0.572f, 0.022f};
  const glm::vec4 c1{1.0f, 0.0425f, 1.04f, -0.04f};
  const glm::vec4 r = roughness * c0 + c1;
  const float a004 = std::min(r.x * r.x, std::exp2(-9.28f * NdotV)) * r.x + r.y;
  return glm::vec2(-1.04f, 1.04f) * a004 + glm::vec2(r.z, r.w);
}

glm::vec3 pbrAmbient(glm::vec3 ambient, const PbrSurface& s, float NdotV) {
  // The split sum of Schlick's F0 + (F90 − F0)(1 − V·H)⁵ is F0 A + F90 B.
  const glm::vec3 f0 = glm::mix(s.f0Dielectric * s.specularWeight, s.baseColor, s.metallic);
  const float f90 = glm::mix(s.specularWeight, 1.0f, s.metallic);
  const glm::vec2 ab = environmentBrdf(s.roughness, NdotV);
  return ambient * s.occlusion * (s.baseColor * (1.0f - s.metallic) + f0 * ab.x + f90 * ab.y);
}

// Mirrors lp_accumulateLightsPbr (uniform arrays) and the clustered loop.
glm::vec3 accumulatePbr(glm::vec3 position, glm::vec3 normal, glm::vec3 eye, const PbrSurface& surface,
                        std::span<const PackedLight> lights, LightFalloff falloff) {
  const glm::vec3 N = safeNormalize(normal);
  const glm::vec3 V = safeNormalize(eye - position);
  glm::vec3 sum(0);
  for (const PackedLight& light : lights) {
    glm::vec3 L;
    const float k = lightFactor(light, position, falloff, L);
    sum += glm::vec3(light.color) * k * pbrReflected(N, V, L, surface);
  }
  return sum;
}

glm::vec3 shadePbr(glm::vec3 position, glm::vec3 normal, glm::vec3 eye, const PbrSurface& surface, glm::vec3 ambient,
                   std::span<const PackedLight> lights, LightFalloff falloff) {
  const glm::vec3 N = safeNormalize(normal), V = safeNormalize(eye - position);
  const float coat = clearcoatWeight(surface, glm::dot(clearcoatNormalOf(surface, N), V));
  const glm::vec3 environment = glm::mix(pbrAmbient(ambient, surface, clamp01(glm::dot(N, V))), ambient * surface.occlusion, coat);
  return surface.emissive * (1.0f - coat) + environment + accumulatePbr(position, normal, eye, surface, lights, falloff);
}

}  // namespace lightpack
