#version 330 core
// GPU = CPU parity: each pixel shades the fragment whose position, normal and texel are stored
// in three RGBA32F textures, with the library's own functions: lp_shade / lp_shadePbr over the
// classic arrays, or (LP_BUFFER_LAYOUT) the buffer-texture layout's per-light functions over every
// light in the buffer. The falloff is whichever LP_FALLOFF_GLTF selects.
#ifdef LP_BUFFER_LAYOUT
#include "lightpack/texel_table_lights.glsl"
uniform int lightTotal;
#else
#include "lightpack/uniform_array_lights.glsl"
#endif

uniform sampler2D positions;
uniform sampler2D normals;
uniform sampler2D texels;
uniform vec3 eyePos;
uniform vec3 ambient;
uniform vec3 baseColor;
uniform vec3 specularColor;
uniform float shininess;
uniform int shadingModel;  // 0 Blinn-Phong, 1 PBR
uniform float metallic;
uniform float roughness;
uniform float occlusion;
uniform vec3 emissive;
uniform vec3 f0Dielectric;
uniform float specularWeight;
uniform vec2 clearcoat;        // factor, roughness
uniform vec3 clearcoatNormal;  // the coat's own normal; 0: the fragment's

out vec4 color;

#ifdef LP_BUFFER_LAYOUT
vec3 shadeBlinnPhong(vec3 P, vec3 normal, vec3 base) {
  vec3 N = lp_safeNormalize(normal), V = lp_safeNormalize(eyePos - P);
  vec3 diffuse = vec3(0.0), specular = vec3(0.0);
  for (int i = 0; i < lightTotal; ++i) lp_addTexelTableLight(diffuse, specular, P, N, V, shininess, i);
  return lp_combine(ambient, base, diffuse, specular, specularColor);
}
vec3 shadePbr(vec3 P, vec3 normal, LpPbrSurface s) {
  vec3 N = lp_safeNormalize(normal), V = lp_safeNormalize(eyePos - P);
  vec3 lit = vec3(0.0);
  for (int i = 0; i < lightTotal; ++i) lp_addTexelTableLightPbr(lit, P, N, V, s, i);
  return lp_pbrFinalColor(s, N, V, ambient, lit);
}
#else
vec3 shadeBlinnPhong(vec3 P, vec3 normal, vec3 base) {
  return lp_shade(P, normal, eyePos, base, specularColor, shininess, ambient);
}
vec3 shadePbr(vec3 P, vec3 normal, LpPbrSurface s) { return lp_shadePbr(P, normal, eyePos, s, ambient); }
#endif

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec3 P = texelFetch(positions, pixel, 0).xyz;
  vec3 N = texelFetch(normals, pixel, 0).xyz;
  vec3 base = baseColor * texelFetch(texels, pixel, 0).rgb;
  if (shadingModel == 1) {
    color = vec4(shadePbr(P, N, LpPbrSurface(base, metallic, roughness, occlusion, emissive, f0Dielectric, specularWeight,
                                                   clearcoat.x, clearcoat.y, clearcoatNormal)), 1.0);
  } else {
    color = vec4(shadeBlinnPhong(P, N, base), 1.0);
  }
}
