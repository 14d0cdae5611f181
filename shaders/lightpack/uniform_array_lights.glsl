// The uniform-array layout (docs/light-layouts.md#uniform-arrays): the lecture's vec4 arrays plus per-light attenuation.
// MAX_LIGHTS is injected by the C++ side (gl::UniformArrayLights::defines(), gl::lightDefines()), never typed here.
#ifndef MAX_LIGHTS
#error "MAX_LIGHTS must be defined by the program (lightpack injects it: gl::UniformArrayLights::defines())"
#endif

uniform vec4 lightPositions[MAX_LIGHTS];      // xyz = position (w=1) or direction to the light (w=0)
uniform vec4 lightColors[MAX_LIGHTS];         // rgb = colour * intensity, w = cos(innerAngle)
uniform vec4 spotlightDirections[MAX_LIGHTS]; // xyz = unit spot axis, w = cos(outerAngle)
uniform vec4 lightAttenuations[MAX_LIGHTS];   // xyz = A0, A1, A2, w = fr (0 = no range)
uniform int lightCount;                       // lights in use, <= MAX_LIGHTS

#include "lightpack/lighting.glsl"
#include "lightpack/pbr.glsl"
#include "lightpack/shadowed_lights.glsl"

// The lecture's loop over every light, one formula for all types.
void lp_accumulateLights(vec3 P, vec3 N, vec3 V, float shininess, out vec3 diffuse, out vec3 specular) {
  diffuse = vec3(0.0);
  specular = vec3(0.0);
  for (int i = 0; i < lightCount; ++i) {
    lp_addLight(diffuse, specular, P, N, V, shininess,
                lightPositions[i], lightColors[i], spotlightDirections[i], lightAttenuations[i]);
  }
  lp_addShadowedLights(diffuse, specular, P, N, V, shininess);  // nothing without LP_SHADOWS
}

// The output for one fragment (docs/lighting-model.md): base = baseColor * texel, then lp_combine.
vec3 lp_shade(vec3 P, vec3 normal, vec3 eye, vec3 base, vec3 specularColor, float shininess, vec3 ambient) {
  vec3 N = lp_safeNormalize(normal);
  vec3 V = lp_safeNormalize(eye - P);
  vec3 diffuse, specular;
  lp_accumulateLights(P, N, V, shininess, diffuse, specular);
  return lp_combine(ambient, base, diffuse, specular, specularColor);
}

// The same loop for the PBR model: sum of radiance (N.L) f over every light.
vec3 lp_accumulateLightsPbr(vec3 P, vec3 N, vec3 V, LpPbrSurface s) {
  vec3 color = vec3(0.0);
  for (int i = 0; i < lightCount; ++i) {
    lp_addLightPbr(color, P, N, V, s, lightPositions[i], lightColors[i], spotlightDirections[i], lightAttenuations[i]);
  }
  return color + lp_shadowedLightsPbr(P, N, V, s);
}

// One PBR fragment: emissive + the constant environment + every light (lp_pbrFinalColor).
vec3 lp_shadePbr(vec3 P, vec3 normal, vec3 eye, LpPbrSurface s, vec3 ambient) {
  vec3 N = lp_safeNormalize(normal);
  vec3 V = lp_safeNormalize(eye - P);
  return lp_pbrFinalColor(s, N, V, ambient, lp_accumulateLightsPbr(P, N, V, s));
}
