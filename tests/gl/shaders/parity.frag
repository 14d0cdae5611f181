#version 330 core
// GPU = CPU parity: each pixel shades the fragment whose position, normal and texel are stored
// in three RGBA32F textures, with the library's own lp_shade (lights.glsl + lighting.glsl).
#include "lightpack/lights.glsl"

uniform sampler2D positions;
uniform sampler2D normals;
uniform sampler2D texels;
uniform vec3 eyePos;
uniform vec3 ambient;
uniform vec3 baseColor;
uniform vec3 specularColor;
uniform float shininess;

out vec4 color;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec3 P = texelFetch(positions, pixel, 0).xyz;
  vec3 N = texelFetch(normals, pixel, 0).xyz;
  vec3 base = baseColor * texelFetch(texels, pixel, 0).rgb;
  color = vec4(lp_shade(P, N, eyePos, base, specularColor, shininess, ambient), 1.0);
}
