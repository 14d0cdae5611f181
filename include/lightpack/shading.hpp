// The CPU reference of lightpack's lighting model (docs/lighting-model.md): the lights' factors
// and Blinn-Phong ambient + diffuse + specular over packed lights (pbr.hpp: the PBR model). It is the oracle the GLSL is tested against, so it follows the
// shader (shaders/lightpack/lighting.glsl) operation by operation, in float.
#pragma once

#include "lightpack/light.hpp"
#include "lightpack/material.hpp"
#include "lightpack/packing.hpp"

#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace lightpack {

/// What one fragment knows: where it is, which way it faces, its texel.
struct SurfacePoint {
  glm::vec3 position{0, 0, 0};  ///< world position P
  glm::vec3 normal{0, 1, 0};    ///< world normal N (normalized here; zero length gives no light)
  glm::vec3 texel{1, 1, 1};     ///< texture(tex, vec3(uv, layer)).rgb, linear; white if untextured
};

/// normalize(v), except that a vector shorter than 1e-20 gives 0 instead of NaN (a fragment at
/// a light's position, a degenerate normal). Branchless: v * step(1e-20, |v|) / max(|v|, 1e-20).
glm::vec3 safeNormalize(glm::vec3 v);

/// The distance factor of one packed light at distance d (docs/lighting-model.md).
/// The lecture's: the clamped attenuation f = min(1, 1 / (d (d A2 + A1) + A0)), then the range
/// rebase max(0, (f - fr) / (1 - fr)), which leaves f unchanged when fr = 0 (no range).
/// glTF's: max(0, clamp(1 - d⁴ / range⁴, 0, 1) / max(d², 1e-4) - fr).
float distanceFactor(const PackedLight& light, float d, LightFalloff falloff = LightFalloff::ConstantLinearQuadratic);

/// The spot factor for the unit vector L from the surface to the light (docs/lighting-model.md):
/// t = clamp((dot(-L, axis) - cosOuter) / (cosInner - cosOuter), 0, 1); spotF = t (the
/// lecture's), or t² (glTF's); 1 for non-spots.
float spotFactor(const PackedLight& light, glm::vec3 L, LightFalloff falloff = LightFalloff::ConstantLinearQuadratic);

/// The weight k = distanceFactor × spotFactor of one light at `P`, and L, the unit vector from P
/// to the light (0 at the light itself).
float lightFactor(const PackedLight& light, glm::vec3 P, LightFalloff falloff, glm::vec3& L);

/// The diffuse and specular light arriving at one fragment, before materials.
struct LightSum {
  glm::vec3 diffuse{0, 0, 0};
  glm::vec3 specular{0, 0, 0};
};

/// Sums the loop of docs/lighting-model.md over `lights` for a fragment seen from `eye`.
LightSum accumulateLights(const SurfacePoint& point, glm::vec3 eye, float shininess,
                          std::span<const PackedLight> lights, LightFalloff falloff = LightFalloff::ConstantLinearQuadratic);

/// The linear Blinn-Phong colour of one fragment (material.model is not consulted):
///   base = baseColor * texel
///   out  = ambient * base + diffuse * base + specular * specularColor
glm::vec3 shade(const SurfacePoint& point, glm::vec3 eye, const Material& material,
                glm::vec3 ambient, std::span<const PackedLight> lights, LightFalloff falloff = LightFalloff::ConstantLinearQuadratic);

/// The linear colour of an unlit fragment (KHR_materials_unlit: "color = <baseColorTerm>"): the
/// base colour factor × texel × vertex colour, whatever lights there are.
glm::vec3 shadeUnlit(const Material& material, glm::vec3 texel, glm::vec3 vertexColor = glm::vec3(1));

}  // namespace lightpack
