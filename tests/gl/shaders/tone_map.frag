#version 330 core
// The GLSL tone mappers and heat-map ramp on the colours of a float texture, written linearly.
#include "lightpack/heat_map.glsl"
#include "lightpack/tone_mapping.glsl"

uniform sampler2D colors;
uniform float exposure;
uniform int mapper;      // lp_toneMap's: 0 none, 1 PBR Neutral, 2 ACES; -1: the heat map of R
uniform float heatMax;
out vec4 color;

void main() {
  vec3 c = texelFetch(colors, ivec2(gl_FragCoord.xy), 0).rgb;
  color = vec4(mapper < 0 ? lp_heatMap(c.r, heatMax) : lp_toneMap(c, exposure, mapper), 1.0);
}
