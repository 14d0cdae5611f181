#include "lightpack/ibl.hpp"

#include "lightpack/panorama.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace lightpack {

namespace {
constexpr float kPiF = 3.14159265358979f;
float pow5(float x) { return x * x * x * x * x; }

// An orthonormal frame about unit `n`: tangent and bitangent.
void frameOf(glm::vec3 n, glm::vec3& t, glm::vec3& b) {
  const glm::vec3 up = std::abs(n.z) < 0.999f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
  t = glm::normalize(glm::cross(up, n));
  b = glm::cross(n, t);
}

// GGX's half vector for the point `xi`: cos²θ = (1 − ξ₁) / (1 + (α² − 1) ξ₁), φ = 2π ξ₂
// (Karis, "Real Shading in Unreal Engine 4", 2013), in the frame of N.
glm::vec3 sampleGgx(glm::vec2 xi, float alpha, glm::vec3 N, glm::vec3 t, glm::vec3 b) {
  const float a2 = alpha * alpha;
  const float cos2 = (1 - xi.x) / (1 + (a2 - 1) * xi.x);
  const float cosTheta = std::sqrt(cos2), sinTheta = std::sqrt(std::max(0.0f, 1 - cos2));
  const float phi = 2 * kPiF * xi.y;
  return glm::normalize(sinTheta * std::cos(phi) * t + sinTheta * std::sin(phi) * b + cosTheta * N);
}

// A cosine-weighted direction about N for the point `xi` (pdf cos θ / π).
glm::vec3 sampleCosine(glm::vec2 xi, glm::vec3 N, glm::vec3 t, glm::vec3 b) {
  const float r = std::sqrt(xi.x), phi = 2 * kPiF * xi.y;
  return glm::normalize(r * std::cos(phi) * t + r * std::sin(phi) * b + std::sqrt(std::max(0.0f, 1 - xi.x)) * N);
}
}  // namespace

glm::vec2 hammersley(unsigned i, unsigned n) {
  unsigned bits = i;
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return {static_cast<float>(i) / static_cast<float>(n), static_cast<float>(bits) * 2.3283064365386963e-10f};
}

glm::vec2 ggxSplitSum(float NdotV, float roughness, int samples) {
  const glm::vec3 N{0, 0, 1}, t{1, 0, 0}, b{0, 1, 0};
  const glm::vec3 V{std::sqrt(std::max(0.0f, 1 - NdotV * NdotV)), 0, NdotV};
  const float alpha = std::max(roughness * roughness, kMinAlpha);
  double a = 0, bias = 0;
  for (int i = 0; i < samples; ++i) {
    const glm::vec3 H = sampleGgx(hammersley(static_cast<unsigned>(i), static_cast<unsigned>(samples)), alpha, N, t, b);
    const float VdotH = glm::dot(V, H);
    const glm::vec3 L = 2 * VdotH * H - V;
    const float NdotL = L.z, NdotH = H.z;
    if (NdotL <= 0 || VdotH <= 0) continue;
    const double g = smithVisibility(NdotL, NdotV, alpha) * 4.0 * VdotH * NdotL / NdotH;
    const double fc = pow5(1 - VdotH);
    a += (1 - fc) * g;
    bias += fc * g;
  }
  return {static_cast<float>(a / samples), static_cast<float>(bias / samples)};
}

std::vector<glm::vec2> ggxLut(int size, int samples) {
  std::vector<glm::vec2> table(static_cast<std::size_t>(size) * static_cast<std::size_t>(size));
  for (int r = 0; r < size; ++r) {
    for (int c = 0; c < size; ++c) {
      const float NdotV = (static_cast<float>(c) + 0.5f) / static_cast<float>(size);
      const float roughness = (static_cast<float>(r) + 0.5f) / static_cast<float>(size);
      table[static_cast<std::size_t>(r) * static_cast<std::size_t>(size) + static_cast<std::size_t>(c)] =
          ggxSplitSum(NdotV, roughness, samples);
    }
  }
  return table;
}

namespace {
// Schlick's dielectric Fresnel at (1 − V·H)⁵ = fc, F0 = f0 w, F90 = w (KHR_materials_specular).
glm::vec3 dielectricFresnel(const PbrSurface& s, float fc) {
  const glm::vec3 f0 = s.f0Dielectric * s.specularWeight;
  return f0 + (glm::vec3(s.specularWeight) - f0) * fc;
}

// Fdez-Agüera's FssEss: the single-scattering part.
glm::vec3 singleScattering(glm::vec2 ab, float NdotV, float roughness, glm::vec3 f0) {
  const glm::vec3 fr = glm::max(glm::vec3(1 - roughness), f0) - f0;
  const glm::vec3 kS = f0 + fr * pow5(1 - NdotV);
  return kS * ab.x + ab.y;
}
}  // namespace

glm::vec3 iblMultipleScattering(glm::vec2 ab, float NdotV, float roughness, glm::vec3 f0, float specularWeight) {
  const float ems = 1 - (ab.x + ab.y);
  const glm::vec3 fAvg = specularWeight * (f0 + (1.0f - f0) / 21.0f);
  return ems * specularWeight * singleScattering(ab, NdotV, roughness, f0) * fAvg / (1.0f - fAvg * ems);
}

glm::vec3 iblGgxFresnel(glm::vec2 ab, float NdotV, float roughness, glm::vec3 f0, float specularWeight) {
  return specularWeight * singleScattering(ab, NdotV, roughness, f0) +
         iblMultipleScattering(ab, NdotV, roughness, f0, specularWeight);
}

glm::vec3 pbrEnvironment(const PbrSurface& s, glm::vec3 irradiance, glm::vec3 specular, glm::vec2 ab, float NdotV,
                         glm::vec3 clearcoatSpecular, float clearcoatWeight) {
  const glm::vec3 metal = iblGgxFresnel(ab, NdotV, s.roughness, s.baseColor) * specular;
  const glm::vec3 dielectric = glm::mix(irradiance * s.baseColor, specular,
                                        iblGgxFresnel(ab, NdotV, s.roughness, s.f0Dielectric, s.specularWeight));
  return s.occlusion * glm::mix(glm::mix(dielectric, metal, s.metallic), clearcoatSpecular, clearcoatWeight);
}

glm::vec3 environmentLookup(glm::vec3 d, float rotationDegrees) {
  // The environment turned by +r about +Y is the panorama seen from the direction turned by −r.
  const float r = glm::radians(rotationDegrees), c = std::cos(r), s = std::sin(r);
  return {c * d.x - s * d.z, d.y, s * d.x + c * d.z};
}

glm::vec3 environmentReference(const Image& panorama, float rotationDegrees, glm::vec3 N, glm::vec3 V,
                               const PbrSurface& s, int samples) {
  glm::vec3 t, b;
  frameOf(N, t, b);
  const float alpha = std::max(s.roughness * s.roughness, kMinAlpha);
  const float NdotV = std::max(glm::dot(N, V), 0.0f);
  const auto radiance = [&](glm::vec3 L) { return samplePanorama(panorama, environmentLookup(L, rotationDegrees)); };
  glm::dvec3 diffuse(0), specular(0), meanRadiance(0);
  for (int i = 0; i < samples; ++i) {
    const glm::vec2 xi = hammersley(static_cast<unsigned>(i), static_cast<unsigned>(samples));
    // Diffuse part (1 − m)(1 − F_dielectric) base / π, cosine-weighted: the π and the cos cancel.
    const glm::vec3 Ld = sampleCosine(xi, N, t, b);
    const float VdotHd = std::max(glm::dot(V, glm::normalize(Ld + V)), 0.0f);
    meanRadiance += glm::dvec3(radiance(Ld));
    diffuse += glm::dvec3((1 - s.metallic) * (1.0f - dielectricFresnel(s, pow5(1 - VdotHd))) * s.baseColor * radiance(Ld));
    // Specular part ((1 − m) F_dielectric + m F_metal) Vis D, GGX-sampled: f cos / pdf = F Vis 4 (V·H)(N·L) / (N·H).
    const glm::vec3 H = sampleGgx(xi, alpha, N, t, b);
    const float VdotH = glm::dot(V, H);
    const glm::vec3 L = 2 * VdotH * H - V;
    const float NdotL = glm::dot(N, L), NdotH = glm::dot(N, H);
    if (NdotL <= 0 || VdotH <= 0) continue;
    const float fc = pow5(1 - VdotH);
    const glm::vec3 F = (1 - s.metallic) * dielectricFresnel(s, fc) + s.metallic * (s.baseColor + (1.0f - s.baseColor) * fc);
    const float g = smithVisibility(NdotL, NdotV, alpha) * 4 * VdotH * NdotL / NdotH;
    specular += glm::dvec3(F * g * radiance(L));
  }
  const glm::vec2 albedo = ggxSplitSum(NdotV, s.roughness, samples);
  const glm::vec3 lost = (1 - s.metallic) * iblMultipleScattering(albedo, NdotV, s.roughness, s.f0Dielectric, s.specularWeight) +
                         s.metallic * iblMultipleScattering(albedo, NdotV, s.roughness, s.baseColor);
  const glm::dvec3 multiple = glm::dvec3(lost) * meanRadiance;
  return s.occlusion * glm::vec3((diffuse + specular + multiple) / static_cast<double>(samples));
}

}  // namespace lightpack
