// Shows a linear RGBA32F image on an 8-bit window: exposure and tone mapping, clamp to [0, 1],
// then the sRGB transfer function (IEC 61966-2-1): the same as `lightpack render` does for PNG.
// LP_HEAT_MAP: the image holds light counts in R; show them on lp_heatMap's ramp.
// LP_HEAT_RAMP: no image; the ramp itself, 0 at the left edge to heatMax at the right (legends).
// LP_LINEAR_OUTPUT: write linear values (into a float target that an image file encodes later).
// LP_MULTISAMPLE: the image is a multisample texture; each sample is exposed, tone-mapped and
// clamped before the samples are averaged, so that an edge between a highlight far above 1 and a
// dark background is the fraction of the pixel each covers (docs/anti-aliasing.md); with
// LP_RAW_AVERAGE the samples are averaged as they are (linear EXR and PFM output).
#include "lightpack/heat_map.glsl"
#include "lightpack/tone_mapping.glsl"

#ifdef LP_MULTISAMPLE
uniform sampler2DMS image;
uniform int samples;
#else
uniform sampler2D image;
#endif
uniform float heatMax;
uniform float exposure;
uniform int toneMapper;
in vec2 v_uv;
out vec4 color;

#ifdef LP_MULTISAMPLE
vec4 lp_resolve() {
  ivec2 texel = ivec2(v_uv * vec2(textureSize(image)));
  vec4 sum = vec4(0.0);
  for (int i = 0; i < samples; ++i) {
    vec4 s = texelFetch(image, texel, i);
#ifndef LP_RAW_AVERAGE
    s.rgb = clamp(lp_toneMap(s.rgb, exposure, toneMapper), 0.0, 1.0);
#endif
    sum += s;
  }
  return sum / float(samples);
}
#endif

void main() {
#if defined(LP_RAW_AVERAGE)
  color = lp_resolve();
#else
  float alpha = 1.0;  // coverage: kept in float targets (a "none" background is transparent), not on screen
#if defined(LP_MULTISAMPLE)
  vec4 resolved = lp_resolve();
  vec3 c = resolved.rgb;
  alpha = resolved.a;
#elif defined(LP_HEAT_RAMP)
  vec3 c = lp_heatMap(v_uv.x * heatMax, heatMax);
#elif defined(LP_HEAT_MAP)
  vec3 c = lp_heatMap(texture(image, v_uv).r, heatMax);
#else
  vec3 c = clamp(lp_toneMap(texture(image, v_uv).rgb, exposure, toneMapper), 0.0, 1.0);
#endif
#ifdef LP_LINEAR_OUTPUT
  color = vec4(c, alpha);
#else
  color = vec4(mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c)), 1.0);
#endif
#endif
}
