// The scalable light layout (docs/light-layouts.md, docs/clustered.md): lights in an RGBA32F
// buffer texture, four texels a light, the same fields and encoding as the classic arrays:
//   texel 4i+0 position, 4i+1 color, 4i+2 spotDirection, 4i+3 attenuation.
// Light i is the i-th light the program gave (gl::ClusteredLights' slot i), whatever the view.
#include "lightpack/lighting.glsl"
#include "lightpack/pbr.glsl"
#include "lightpack/shadowed_lights.glsl"

uniform samplerBuffer lp_lightTexels;

// Light i of `texels` (any buffer of this layout: the lights, or clustered_lights.glsl's copy of
// the global ones) added to the sums.
void lp_addTexelLight(inout vec3 diffuse, inout vec3 specular, vec3 P, vec3 N, vec3 V, float shininess,
                      samplerBuffer texels, int i) {
  lp_addLight(diffuse, specular, P, N, V, shininess, texelFetch(texels, 4 * i), texelFetch(texels, 4 * i + 1),
              texelFetch(texels, 4 * i + 2), texelFetch(texels, 4 * i + 3));
}

void lp_addTexelLightPbr(inout vec3 color, vec3 P, vec3 N, vec3 V, LpPbrSurface s, samplerBuffer texels, int i) {
  lp_addLightPbr(color, P, N, V, s, texelFetch(texels, 4 * i), texelFetch(texels, 4 * i + 1),
                 texelFetch(texels, 4 * i + 2), texelFetch(texels, 4 * i + 3));
}

// For the light-count debug view: 1 when light i of `texels` adds anything at P.
float lp_texelLightAffects(vec3 P, vec3 N, samplerBuffer texels, int i) {
  return lp_lightAffects(P, N, texelFetch(texels, 4 * i), texelFetch(texels, 4 * i + 1),
                         texelFetch(texels, 4 * i + 2), texelFetch(texels, 4 * i + 3));
}

// The same for light i of lp_lightTexels.
void lp_addBufferLight(inout vec3 diffuse, inout vec3 specular, vec3 P, vec3 N, vec3 V, float shininess, int i) {
  lp_addTexelLight(diffuse, specular, P, N, V, shininess, lp_lightTexels, i);
}

void lp_addBufferLightPbr(inout vec3 color, vec3 P, vec3 N, vec3 V, LpPbrSurface s, int i) {
  lp_addTexelLightPbr(color, P, N, V, s, lp_lightTexels, i);
}
