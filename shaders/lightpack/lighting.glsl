// lightpack's lighting model (docs/lighting-model.md) for one packed light, branchless. Include it from any
// shader: #include "lightpack/lighting.glsl". The CPU reference (src/lights/shading.cpp) mirrors it
// operation by operation; tests/gl checks the two agree on llvmpipe.
//
// A light is four vec4 (the uniform arrays, docs/light-layouts.md):
//   position      xyz = position (w = 1) or unit direction *to* the light (w = 0)
//   color         rgb = colour * intensity, w = cos(innerAngle)   (-1: not a spot)
//   spotDirection xyz = unit spot axis,      w = cos(outerAngle)   (-2: not a spot)
//   attenuation   xyz = A0, A1, A2,          w = fr = f(range)     (0: no range)

#include "lightpack/environment.glsl"
#include "lightpack/shadows.glsl"

// normalize(v), but 0 instead of NaN for a zero vector (a fragment at a light's position, a
// degenerate normal): v * step(1e-20, |v|) / max(|v|, 1e-20).
vec3 lp_safeNormalize(vec3 v) {
  float len = length(v);
  return v * (step(1e-20, len) / max(len, 1e-20));
}

// The lecture's falloff: f = min(1, 1 / (d (d A2 + A1) + A0)) by Horner's rule, at most 1 (the
// lecture's min(1.0, f)); the denominator is kept >= 1e-30 so A0 = 0 at d = 0 gives 1, not 1/0.
// Then the range rebase max(0, (f - fr) / (1 - fr)), which reaches exactly 0 at the range and is
// a no-op for fr = 0.
// LP_FALLOFF_GLTF (a whole program's choice, so no light pays for the other): KHR_lights_punctual's
// f = 1 / max(d², 1e-4) times the window clamp(1 - (d / range)⁴, 0, 1), minus fr, the cut of an
// automatic culling range. Packed: x = the smallest d², y = fr, w = 1 / range⁴ (0: no range).
float lp_distanceFactor(vec4 attenuation, float d) {
#ifdef LP_FALLOFF_GLTF
  float d2 = d * d;
  float window = clamp(1.0 - d2 * d2 * attenuation.w, 0.0, 1.0);
  return max(0.0, window / max(d2, attenuation.x) - attenuation.y);
#else
  float f = min(1.0, 1.0 / max(d * (d * attenuation.z + attenuation.y) + attenuation.x, 1e-30));
  return max(0.0, (f - attenuation.w) / (1.0 - attenuation.w));
#endif
}

// t = clamp((spotDot - cosOuter) / (cosInner - cosOuter), 0, 1): the lecture's fade, spotF = t;
// KHR_lights_punctual's reference code squares it (LP_FALLOFF_GLTF). The packer keeps
// cosInner - cosOuter >= 1e-4 (a hard edge never divides by 0), and non-spots pack -1 / -2 so
// that spotF = 1 for every spotDot.
float lp_spotFactor(vec4 color, vec4 spotDirection, vec3 L) {
  float spotDot = dot(-L, spotDirection.xyz);
  float t = clamp((spotDot - spotDirection.w) / (color.w - spotDirection.w), 0.0, 1.0);
#ifdef LP_FALLOFF_GLTF
  return t * t;
#else
  return t;
#endif
}

// The light's weight k = f * spotF at world point P, and L, the unit vector to the light.
float lp_lightFactor(vec3 P, vec4 position, vec4 color, vec4 spotDirection, vec4 attenuation, out vec3 L) {
  float w = position.w;
  vec3 toLight = position.xyz - w * P;      // the lecture's branchless positional/directional
  float d = w * length(toLight);            // directional lights: d = 0, so f = 1
  L = lp_safeNormalize(toLight);
  return lp_distanceFactor(attenuation, d) * lp_spotFactor(color, spotDirection, L);
}

// Adds one light's Blinn-Phong diffuse and specular at world point P with unit normal N and
// unit view vector V (from P to the eye). Branchless, as the lecture writes it; with LP_EARLY_OUT
// defined (lightpack's renderers do by default: docs/lighting-model.md#the-per-light-loop) it
// skips the rest where k = 0 or the surface faces away, which adds exactly 0 either way.
// `shadowSlot` ≥ 0 (programs with LP_SHADOWS): k is multiplied by the light's visibility there.
void lp_addShadowedLight(inout vec3 diffuse, inout vec3 specular, vec3 P, vec3 N, vec3 V, float shininess,
                         vec4 position, vec4 color, vec4 spotDirection, vec4 attenuation, int shadowSlot) {
  vec3 L;
  float k = lp_lightFactor(P, position, color, spotDirection, attenuation, L);
  float NdotL = dot(N, L);
#ifdef LP_EARLY_OUT
  if (k <= 0.0 || NdotL <= 0.0) return;
#endif
#ifdef LP_SHADOWS
  if (shadowSlot >= 0) k *= lp_shadowVisibility(shadowSlot, P, L, position.xyz);
#endif
  diffuse += k * max(0.0, NdotL) * color.rgb;
  vec3 H = lp_safeNormalize(L + V);
  float facing = float(NdotL > 0.0);        // no highlight on a surface facing away
  specular += k * facing * pow(max(0.0, dot(N, H)), shininess) * color.rgb;
}

// The same for a light without a shadow: the lecture's light.
void lp_addLight(inout vec3 diffuse, inout vec3 specular, vec3 P, vec3 N, vec3 V, float shininess,
                 vec4 position, vec4 color, vec4 spotDirection, vec4 attenuation) {
  lp_addShadowedLight(diffuse, specular, P, N, V, shininess, position, color, spotDirection, attenuation, -1);
}

// 1 when the light adds anything at P (k > 0, N.L > 0 and a colour that is not black), else 0:
// the light-count view's "lights that add something", for either layout.
float lp_lightAffects(vec3 P, vec3 N, vec4 position, vec4 color, vec4 spotDirection, vec4 attenuation) {
  vec3 L;
  float k = lp_lightFactor(P, position, color, spotDirection, attenuation, L);
  return float(k > 0.0 && dot(N, L) > 0.0 && max(color.r, max(color.g, color.b)) > 0.0);
}

// The fragment's colour from the summed light (docs/lighting-model.md):
// out = ambient * base + diffuse * base + specular * specularColor.
vec3 lp_combine(vec3 ambient, vec3 base, vec3 diffuse, vec3 specular, vec3 specularColor) {
  return ambient * base + diffuse * base + specular * specularColor;
}
