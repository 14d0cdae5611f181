// The scalable light layout (docs/light-layouts.md, docs/clustered.md): lights in an RGBA32F
// buffer texture, four texels a light, the same fields and encoding as the classic arrays:
//   texel 4i+0 position, 4i+1 color, 4i+2 spotDirection, 4i+3 attenuation.
// Lights [0, lp_globalLightCount) reach every pixel (directional, or never falling to 1/1024).
#include "lightpack/lighting.glsl"
#include "lightpack/pbr.glsl"

uniform samplerBuffer lp_lightTexels;
uniform int lp_globalLightCount;

void lp_addBufferLight(inout vec3 diffuse, inout vec3 specular, vec3 P, vec3 N, vec3 V, float shininess, int i) {
  lp_addLight(diffuse, specular, P, N, V, shininess, texelFetch(lp_lightTexels, 4 * i),
              texelFetch(lp_lightTexels, 4 * i + 1), texelFetch(lp_lightTexels, 4 * i + 2),
              texelFetch(lp_lightTexels, 4 * i + 3));
}

void lp_addBufferLightPbr(inout vec3 color, vec3 P, vec3 N, vec3 V, LpPbrSurface s, int i) {
  lp_addLightPbr(color, P, N, V, s, texelFetch(lp_lightTexels, 4 * i), texelFetch(lp_lightTexels, 4 * i + 1),
                 texelFetch(lp_lightTexels, 4 * i + 2), texelFetch(lp_lightTexels, 4 * i + 3));
}

// For the light-count debug view: 1 when light i adds anything at P.
float lp_bufferLightAffects(vec3 P, vec3 N, int i) {
  return lp_lightAffects(P, N, texelFetch(lp_lightTexels, 4 * i), texelFetch(lp_lightTexels, 4 * i + 1),
                         texelFetch(lp_lightTexels, 4 * i + 2), texelFetch(lp_lightTexels, 4 * i + 3));
}
