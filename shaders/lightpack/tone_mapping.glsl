// Exposure and tone mapping for 8-bit output (docs/lighting-model.md#exposure-and-tone-mapping),
// the same functions as include/lightpack/tone_mapping.hpp (tests/gl checks they agree).
// LP_TONE_MAP selects the mapper: 0 none (clamp later), 1 Khronos PBR Neutral, 2 Hill's ACES fit.

// Khronos PBR Neutral (github.com/KhronosGroup/ToneMapping, PBR_Neutral).
vec3 lp_toneMapPbrNeutral(vec3 color) {
  const float startCompression = 0.8 - 0.04;
  const float desaturation = 0.15;
  float x = min(color.r, min(color.g, color.b));
  float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
  color -= offset;
  float peak = max(color.r, max(color.g, color.b));
  if (peak < startCompression) return color;
  const float d = 1.0 - startCompression;
  float newPeak = 1.0 - d * d / (peak + d - startCompression);
  color *= newPeak / peak;
  float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
  return mix(color, vec3(newPeak), g);
}

// Stephen Hill's fit of the ACES RRT + ODT (the Khronos sample renderer's ACES_HILL).
vec3 lp_toneMapAcesHill(vec3 color) {
  const mat3 inputMatrix = mat3(0.59719, 0.07600, 0.02840, 0.35458, 0.90834, 0.13383, 0.04823, 0.01566, 0.83777);
  const mat3 outputMatrix = mat3(1.60475, -0.10208, -0.00327, -0.53108, 1.10813, -0.07276, -0.07367, -0.00605, 1.07602);
  vec3 v = inputMatrix * color;
  vec3 a = v * (v + 0.0245786) - 0.000090537;
  vec3 b = v * (0.983729 * v + 0.4329510) + 0.238081;
  return clamp(outputMatrix * (a / b), 0.0, 1.0);
}

// color × 2^exposure, then the mapper `mapper` (0, 1, 2 as above).
vec3 lp_toneMap(vec3 color, float exposure, int mapper) {
  color *= exp2(exposure);
  if (mapper == 1) return lp_toneMapPbrNeutral(color);
  if (mapper == 2) return lp_toneMapAcesHill(color);
  return color;
}
