// The benchmark's grid scene (chosen to match the Filament peer's setup; keep it exact):
// 1280×720, camera at (0, 14, 22) looking at the origin, fovY 45°, near 0.1, far 200; a ground
// plane over [-30, 30]² (base 0.8, specular 0.2, shininess 32); N point lights on a grid 0.5
// above it, side = ceil(√N), spacing = 60 / side, light k at
// (-30 + spacing (k mod side + 0.5), 0.5, -30 + spacing (⌊k / side⌋ + 0.5)), range 1.5 spacing,
// attenuation (1, 0, 25 / range²), colours uniform in [0.3, 1]³ from a fixed seed.
#pragma once

#include "lightpack/scene.hpp"

#include <cstdint>

namespace lightpack {

/// The material model and light falloff the grid is drawn with (`lightpack bench --shading`,
/// `--falloff`). PBR: the same base colour as a dielectric of roughness 0.5. The glTF falloff:
/// no attenuation terms, intensity range² / 25 (the lecture's far field, 1 / (A2 d²)), the same range.
struct GridOptions {
  ShadingModel shading = ShadingModel::BlinnPhong;
  LightFalloff falloff = LightFalloff::ConstantLinearQuadratic;
};

Scene makeGridScene(int lightCount, const GridOptions& options = {}, std::uint32_t seed = 20261212);

/// The lights of makeGridScene moved a little for `frame` (so assignment runs every frame):
/// each light circles its grid point with radius 0.05 spacing.
void animateGridLights(Scene& scene, const Scene& original, int frame);

}  // namespace lightpack
