// Shows a linear RGBA32F image on an 8-bit window: exposure and tone mapping, clamp to [0, 1],
// then the sRGB transfer function (IEC 61966-2-1): the same as `lightpack render` does for PNG.
// LP_HEAT_MAP: the image holds light counts in R; show them on lp_heatMap's ramp.
// LP_HEAT_RAMP: no image; the ramp itself, 0 at the left edge to heatMax at the right (legends).
// LP_LINEAR_OUTPUT: write linear values (into a float target that an image file encodes later).
#include "lightpack/heat_map.glsl"
#include "lightpack/tone_mapping.glsl"

uniform sampler2D image;
uniform float heatMax;
uniform float exposure;
uniform int toneMapper;
in vec2 v_uv;
out vec4 color;

void main() {
#if defined(LP_HEAT_RAMP)
  vec3 c = lp_heatMap(v_uv.x * heatMax, heatMax);
#elif defined(LP_HEAT_MAP)
  vec3 c = lp_heatMap(texture(image, v_uv).r, heatMax);
#else
  vec3 c = clamp(lp_toneMap(texture(image, v_uv).rgb, exposure, toneMapper), 0.0, 1.0);
#endif
#ifdef LP_LINEAR_OUTPUT
  color = vec4(c, 1.0);
#else
  color = vec4(mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c)), 1.0);
#endif
}
