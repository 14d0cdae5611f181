// The CPU reference of the physically based model (docs/lighting-model.md#the-pbr-model): glTF
// 2.0's metallic-roughness BRDF (the specification's Appendix B, in its fresnel_mix form) over
// the lecture's lights, plus emission and a constant ambient environment. It mirrors
// shaders/lightpack/pbr.glsl operation by operation, in float; tests/gl checks the two agree.
#pragma once

#include "lightpack/material.hpp"
#include "lightpack/packing.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <span>

namespace lightpack {

inline constexpr float kPi = 3.14159265358979f;

/// A PBR material at one fragment, its textures applied: factor × texel for each.
struct PbrSurface {
  glm::vec3 baseColor{1, 1, 1};  ///< linear
  float metallic = 0;            ///< [0, 1]
  float roughness = 0.5f;        ///< perceptual, [0, 1]; α = roughness²
  float occlusion = 1;           ///< 1 + strength × (texel − 1); scales the ambient term only
  glm::vec3 emissive{0, 0, 0};   ///< linear, added as it is (seen through a clear coat)
  glm::vec3 f0Dielectric{0.04f}; ///< the dielectric's F0, ≤ 1: min(dielectricF0(material), 1)
  float specularWeight = 1;      ///< scales the dielectric's Fresnel (its F0 and F90)
  float clearcoat = 0;           ///< KHR_materials_clearcoat: the clear layer's factor, [0, 1]
  float clearcoatRoughness = 0;  ///< the layer's perceptual roughness, [0, 1]
  glm::vec3 clearcoatNormal{0};  ///< the layer's unit normal; 0: the shading normal N (the renderers give the geometric one)
};

/// The clear coat's F0: KHR_materials_clearcoat gives the layer an index of refraction of 1.5,
/// whatever the base's (KHR_materials_ior sets the base's alone).
inline constexpr float kClearcoatF0 = 0.04f;

/// The surface of `material` with no textures (every texel white, occlusion 1).
PbrSurface untexturedSurface(const Material& material);

/// GGX: D = α² / (π ((N·H)² (α² − 1) + 1)²), the inner polynomial evaluated as
/// |N × H|² + (N·H)² α², with `sinSquaredNH` = |N × H|² (Filament's form: 1 − (N·H)² cancels in
/// float at the peak of a smooth surface; the cross product does not); the denominator is kept
/// ≥ 1e-30, so α = 0 (roughness 0, a perfect mirror that a point light never hits) gives 0
/// instead of 0 / 0.
float ggxDistribution(float NdotH, float sinSquaredNH, float alpha);

/// The smallest α = roughness² the BRDF uses: below it Vis · D overflows a float (a roughness
/// of 9e-41 gave inf · 0 = NaN, found by fuzz/run.sh). Roughness under 0.01 looks the same.
inline constexpr float kMinAlpha = 1e-4f;

/// The height-correlated Smith visibility term:
/// Vis = 0.5 / (N·L √((N·V)² (1 − α²) + α²) + N·V √((N·L)² (1 − α²) + α²)), 0 where that
/// denominator is 0.
float smithVisibility(float NdotL, float NdotV, float alpha);

/// glTF's f(L, V) for unit N, V, L, every dot product clamped to [0, 1], H = normalize(L + V):
///   F_dielectric = 0.04 + 0.96 (1 − V·H)⁵,  F_metal = base + (1 − base) (1 − V·H)⁵
///   f = mix(mix(base / π, Vis·D, F_dielectric), F_metal · Vis·D, metallic)
glm::vec3 pbrBrdf(glm::vec3 N, glm::vec3 V, glm::vec3 L, const PbrSurface& surface);

/// The clear coat's normal at a fragment whose shading normal is N: surface.clearcoatNormal, or N.
glm::vec3 clearcoatNormalOf(const PbrSurface& surface, glm::vec3 N);

/// The clear coat's share of the light leaving the surface (KHR_materials_clearcoat's
/// fresnel_coat, as the Khronos sample renderer weighs it): clearcoat × F, F = 0.04 + 0.96 (1 − Nc·V)⁵,
/// Nc·V clamped to [0, 1]. What is under the coat is seen by 1 − this.
float clearcoatWeight(const PbrSurface& surface, float NcdotV);

/// The radiance towards V of a light of unit radiance from L: the base's (N·L) f (pbrBrdf) under
/// the clear coat, mix((N·L) f, (Nc·L) Vis_c D_c, clearcoatWeight(Nc·V)), with Vis_c and D_c
/// GGX's at α = clearcoatRoughness² about Nc = clearcoatNormalOf(N) and the same H.
glm::vec3 pbrReflected(glm::vec3 N, glm::vec3 V, glm::vec3 L, const PbrSurface& surface);

/// Karis' analytic environment BRDF ("Physically Based Shading on Mobile", 2014): (A, B) such
/// that the split-sum specular of a constant environment is f0 · A + B.
glm::vec2 environmentBrdf(float roughness, float NdotV);

/// The constant environment `ambient`:
///   ambient × occlusion × (base (1 − metallic) + f0 · A + B),  f0 = mix(0.04, base, metallic).
glm::vec3 pbrAmbient(glm::vec3 ambient, const PbrSurface& surface, float NdotV);

/// Σ over `lights` of radiance · pbrReflected, radiance = colour × intensity × falloff × spot
/// factor, at world `position` with `normal`, seen from `eye`.
glm::vec3 accumulatePbr(glm::vec3 position, glm::vec3 normal, glm::vec3 eye, const PbrSurface& surface,
                        std::span<const PackedLight> lights, LightFalloff falloff = LightFalloff::ConstantLinearQuadratic);

/// The linear colour of one PBR fragment: emissive (1 − w) + mix(pbrAmbient, ambient × occlusion, w)
/// + accumulatePbr, w = clearcoatWeight (the coat reflects a constant environment as it is).
glm::vec3 shadePbr(glm::vec3 position, glm::vec3 normal, glm::vec3 eye, const PbrSurface& surface, glm::vec3 ambient,
                   std::span<const PackedLight> lights, LightFalloff falloff = LightFalloff::ConstantLinearQuadratic);

}  // namespace lightpack
