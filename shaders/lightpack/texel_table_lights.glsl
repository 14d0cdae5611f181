// The texel-table layout (docs/light-layouts.md#texel-tables, docs/clustered.md): lights in an
// RGBA32F texel table (texel_table.glsl), four texels a light, the same fields and encoding as the
// uniform arrays: texel 4i+0 position, 4i+1 color, 4i+2 spotDirection, 4i+3 attenuation.
// Light i is slot i of the LightTable gl::TexelTableLights uploaded, whatever the view.
#include "lightpack/lighting.glsl"
#include "lightpack/pbr.glsl"
#include "lightpack/shadowed_lights.glsl"
#include "lightpack/texel_table.glsl"

uniform LP_FLOAT_TABLE lp_lightTexels;

// Light i's four texels (position, color, spotDirection, attenuation), from one computed position.
#define LP_LIGHT_TEXELS(t, at) LP_LIGHT_TEXEL(t, at, 0), LP_LIGHT_TEXEL(t, at, 1), LP_LIGHT_TEXEL(t, at, 2), LP_LIGHT_TEXEL(t, at, 3)

// Light i of `texels` (any table of this layout: the lights, or clustered_lights.glsl's copy of
// the global ones) added to the sums.
void lp_addTexelLight(inout vec3 diffuse, inout vec3 specular, vec3 P, vec3 N, vec3 V, float shininess,
                      LP_FLOAT_TABLE texels, int i) {
  LP_TEXEL_POSITION at = lp_texelAt(4 * i);
  lp_addLight(diffuse, specular, P, N, V, shininess, LP_LIGHT_TEXELS(texels, at));
}

void lp_addTexelLightPbr(inout vec3 color, vec3 P, vec3 N, vec3 V, LpPbrSurface s, LP_FLOAT_TABLE texels, int i) {
  LP_TEXEL_POSITION at = lp_texelAt(4 * i);
  lp_addLightPbr(color, P, N, V, s, LP_LIGHT_TEXELS(texels, at));
}

// For the light-count debug view: 1 when light i of `texels` adds anything at P.
float lp_texelLightAffects(vec3 P, vec3 N, LP_FLOAT_TABLE texels, int i) {
  LP_TEXEL_POSITION at = lp_texelAt(4 * i);
  return lp_lightAffects(P, N, LP_LIGHT_TEXELS(texels, at));
}

// The same for light i of lp_lightTexels.
void lp_addTexelTableLight(inout vec3 diffuse, inout vec3 specular, vec3 P, vec3 N, vec3 V, float shininess, int i) {
  lp_addTexelLight(diffuse, specular, P, N, V, shininess, lp_lightTexels, i);
}

void lp_addTexelTableLightPbr(inout vec3 color, vec3 P, vec3 N, vec3 V, LpPbrSurface s, int i) {
  lp_addTexelLightPbr(color, P, N, V, s, lp_lightTexels, i);
}

// The names before the layouts were named (one release, then removed: CHANGELOG.md).
#define lp_addBufferLight lp_addTexelTableLight
#define lp_addBufferLightPbr lp_addTexelTableLightPbr
