// Which texture unit holds what while lightpack's renderers draw: the one table of them (GL 3.3
// guarantees 16 units to a fragment shader).
#pragma once

#include "lightpack/gl/texel_table_lights.hpp"

namespace lightpack::gl::texture_units {

/// The scene's colour texture array (base colour, emissive: sRGB layers).
inline constexpr int kColorTextures = 0;
/// The scene's data texture array (metallic-roughness, normal, occlusion: linear layers).
inline constexpr int kDataTextures = 1;
/// The texel tables of the clustered renderer: kFirstLight … kFirstLight + 3.
inline constexpr int kFirstLight = 2;
/// The shadow maps (one sampler2DArrayShadow).
inline constexpr int kShadowMaps = kFirstLight + TexelTableLights::kTextureUnits + 1;

/// The environment light: specular cube, irradiance cube, split-sum table (gl::EnvironmentMaps::bind).
inline constexpr int kEnvironment = kShadowMaps + 1;

static_assert(kEnvironment + 2 < 16, "GL 3.3 guarantees 16 fragment texture units");

}  // namespace lightpack::gl::texture_units
