// Image-based lighting's math on the CPU (docs/environment.md): the split-sum GGX table, the
// Fresnel of Fdez-Agüera's multiple scattering, the environment term of a PBR fragment as the
// GLSL computes it from prefiltered maps (shaders/lightpack/environment.glsl), and a Monte Carlo
// integration of the BRDF against a panorama that checks it.
#pragma once

#include "lightpack/image_io.hpp"
#include "lightpack/pbr.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <span>
#include <vector>

namespace lightpack {

/// The i-th of n points of the Hammersley set: (i / n, the bits of i reversed as a fraction).
glm::vec2 hammersley(unsigned i, unsigned n);

/// The split sum's scale and bias (A, B) for a view at `NdotV` on a surface of perceptual
/// `roughness` (α = roughness², at least kMinAlpha): with H importance-sampled from GGX and
/// L = reflect(−V, H), A = mean of (1 − Fc) G, B = mean of Fc G, where Fc = (1 − V·H)⁵ and
/// G = Vis(N·L, N·V, α) · 4 (V·H) (N·L) / (N·H) is f · cos / pdf without the Fresnel term.
glm::vec2 ggxSplitSum(float NdotV, float roughness, int samples);

/// The table the renderers use: kGgxLutSize² entries of kGgxLutSamples samples each (at 4,096
/// samples grazing entries were 2e-3 off; at 16,384 under 1e-4). Computing it takes about a
/// second, so it ships computed (src/lights/ggx_lut_table.cpp, written by tests/tools/make_ggx_lut;
/// the unit tests recompute it and compare).
inline constexpr int kGgxLutSize = 32;
inline constexpr int kGgxLutSamples = 16384;

/// The shipped table: ggxLut(kGgxLutSize, kGgxLutSamples), row by row.
std::span<const glm::vec2> shippedGgxLut();

/// A size × size table of ggxSplitSum at texel centres: row r is roughness (r + 0.5) / size,
/// column c is N·V = (c + 0.5) / size (the GPU samples it at (N·V, roughness)).
std::vector<glm::vec2> ggxLut(int size, int samples);

/// Fdez-Agüera's roughness-dependent Fresnel with multiple scattering (the Khronos sample
/// renderer's getIBLGGXFresnel): from the table's (A, B) at (N·V, roughness), with w the
/// specular weight (KHR_materials_specular; 1 for metals),
///   k_S = f0 + (max(1 − roughness, f0) − f0)(1 − N·V)⁵,  FssEss = w (k_S A + B),
///   Ems = 1 − (A + B),  F_avg = w (f0 + (1 − f0) / 21),  FmsEms = Ems FssEss F_avg / (1 − F_avg Ems),
/// returned as FssEss + FmsEms.
glm::vec3 iblGgxFresnel(glm::vec2 ab, float NdotV, float roughness, glm::vec3 f0, float specularWeight = 1);
/// Its multiple-scattering part alone, FmsEms.
glm::vec3 iblMultipleScattering(glm::vec2 ab, float NdotV, float roughness, glm::vec3 f0, float specularWeight = 1);

/// A PBR fragment's environment light from prefiltered values, as the Khronos sample renderer
/// composes it: `irradiance` the cosine-weighted mean radiance about N, `specular` the
/// prefiltered radiance about R at this roughness, `ab` the table's entry;
///   metal = iblGgxFresnel(base) · specular,
///   dielectric = mix(irradiance · base, specular, iblGgxFresnel(f0Dielectric, specularWeight)),
///   out = occlusion × mix(mix(dielectric, metal, metallic), clearcoatSpecular, w),
/// with `clearcoatSpecular` the prefiltered radiance about reflect(−V, Nc) at the coat's roughness
/// and w = clearcoatWeight(surface, Nc·V) (KHR_materials_clearcoat; 0 without a coat).
glm::vec3 pbrEnvironment(const PbrSurface& surface, glm::vec3 irradiance, glm::vec3 specular, glm::vec2 ab, float NdotV,
                         glm::vec3 clearcoatSpecular = glm::vec3(0), float clearcoatWeight = 0);

/// The radiance pbrBrdf (the base, with no clear coat) reflects towards V from `panorama` (samplePanorama, turned by
/// `rotationDegrees` about +Y) on a surface with normal N: its diffuse part by cosine-weighted
/// samples, its specular part by GGX samples, `samples` of each (Hammersley); plus the energy
/// the single-scattering BRDF loses (70 % for a rough metal: its albedo at roughness 1 seen head
/// on is 1 − ln 2), put back as Fdez-Agüera does, iblMultipleScattering of the exact albedo
/// (ggxSplitSum) times the cosine-weighted mean radiance. Slow; for tests.
glm::vec3 environmentReference(const Image& panorama, float rotationDegrees, glm::vec3 N, glm::vec3 V,
                               const PbrSurface& surface, int samples);

/// `d` (a world direction) turned into the panorama's frame, for an environment turned by
/// `rotationDegrees` about +Y (positive: counter-clockwise seen from above).
glm::vec3 environmentLookup(glm::vec3 d, float rotationDegrees);

}  // namespace lightpack
