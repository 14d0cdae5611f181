// Clustered lights for any fragment shader (docs/clustered.md): #include this, let
// gl::TexelTableLights (or gl::ClusteredLights) set its uniforms, and call lp_accumulateClusteredLights (Blinn-Phong) or
// lp_accumulateClusteredLightsPbr. Each fragment finds its cluster (screen tile × exponential depth
// slice) and loops over that cluster's lights only, plus the global ones. The built-in clustered
// renderer draws through exactly these functions.
// LP_BRUTE_FORCE loops over every light in the texel table instead (for tests and benchmarks).
#include "lightpack/texel_table_lights.glsl"

uniform LP_UINT_TABLE lp_clusterRanges;   // RG32UI per cluster: offset into lp_clusterLights, count;
                                          // then per tile: the float bits of its slices' scale, bias
uniform LP_UINT_TABLE lp_clusterLights;   // R32UI light indices, cluster by cluster
uniform LP_FLOAT_TABLE lp_globalLightTexels;  // this frame's global lights, copied out of lp_lightTexels
uniform int lp_globalLightCount;          // lights every fragment visits: those in lp_globalLightTexels
uniform int lp_lightTotal;                // lights in the texel table (brute force)
uniform mat4 lp_viewMatrix;               // world to view space: the depth slices
uniform ivec3 lp_gridSize;                // tiles x, tiles y, slices
uniform int lp_tileSize;                  // pixels on a side of a tile

// Brute force has no global lights: its loop is the one over the whole table, and the global
// lights' loops are compiled out (so that lp_globalLightTexels is never an active sampler left on
// unit 0). The global lights are copied, not listed by index: a fragment visits every one of
// them, and an index fetch each cost 5 % of a frame of 64 lights on llvmpipe.

// The culled lights this fragment visits: indices [x, x + y) of lp_clusterLights (brute force:
// of the table itself, every light; there are no global lights then).
ivec2 lp_clusterRange(vec3 P) {
#ifdef LP_BRUTE_FORCE
  return ivec2(0, lp_lightTotal);
#else
  ivec2 tile = min(ivec2(gl_FragCoord.xy) / lp_tileSize, lp_gridSize.xy - 1);
  int tileIndex = tile.y * lp_gridSize.x + tile.x;
  int tileCount = lp_gridSize.x * lp_gridSize.y;
  // The tile's slicing: the grid's, or its own between its depth bounds (docs/clustered.md).
  vec2 scaleBias = uintBitsToFloat(LP_TEXEL_FETCH(lp_clusterRanges, tileCount * lp_gridSize.z + tileIndex).xy);
  float depth = -(lp_viewMatrix * vec4(P, 1.0)).z;
  int slice = clamp(int(floor(log(max(depth, 1e-30)) * scaleBias.x + scaleBias.y)), 0, lp_gridSize.z - 1);
  uvec2 range = LP_TEXEL_FETCH(lp_clusterRanges, slice * tileCount + tileIndex).xy;
  return ivec2(range);
#endif
}

// The table index of the j-th listed light from `first`.
int lp_clusterLight(int first, int j) {
#ifdef LP_BRUTE_FORCE
  return first + j;
#else
  return int(LP_TEXEL_FETCH(lp_clusterLights, first + j).r);
#endif
}

// Blinn-Phong diffuse and specular from every light that reaches P: the lecture's loop, over the
// global lights and this fragment's cluster.
void lp_accumulateClusteredLights(vec3 P, vec3 N, vec3 V, float shininess, out vec3 diffuse, out vec3 specular) {
  ivec2 range = lp_clusterRange(P);  // looked up before the loops, as the renderer always did
  diffuse = vec3(0.0);
  specular = vec3(0.0);
#ifndef LP_BRUTE_FORCE
  for (int g = 0; g < lp_globalLightCount; ++g) lp_addTexelLight(diffuse, specular, P, N, V, shininess, lp_globalLightTexels, g);
#endif
  for (int j = 0; j < range.y; ++j) lp_addTexelTableLight(diffuse, specular, P, N, V, shininess, lp_clusterLight(range.x, j));
  lp_addShadowedLights(diffuse, specular, P, N, V, shininess);  // nothing without LP_SHADOWS
}

// The PBR form: sum of radiance (N.L) f over the same lights.
vec3 lp_accumulateClusteredLightsPbr(vec3 P, vec3 N, vec3 V, LpPbrSurface s) {
  ivec2 range = lp_clusterRange(P);
  vec3 color = vec3(0.0);
#ifndef LP_BRUTE_FORCE
  for (int g = 0; g < lp_globalLightCount; ++g) lp_addTexelLightPbr(color, P, N, V, s, lp_globalLightTexels, g);
#endif
  for (int j = 0; j < range.y; ++j) lp_addTexelTableLightPbr(color, P, N, V, s, lp_clusterLight(range.x, j));
  return color + lp_shadowedLightsPbr(P, N, V, s);
}

// The light-count view: x = lights evaluated at P, y = lights that add something there.
vec2 lp_countClusteredLights(vec3 P, vec3 N) {
  ivec2 range = lp_clusterRange(P);
  vec2 counts = vec2(0.0);
#ifndef LP_BRUTE_FORCE
  for (int g = 0; g < lp_globalLightCount; ++g) counts += vec2(1.0, lp_texelLightAffects(P, N, lp_globalLightTexels, g));
#endif
  for (int j = 0; j < range.y; ++j) counts += vec2(1.0, lp_texelLightAffects(P, N, lp_lightTexels, lp_clusterLight(range.x, j)));
  return counts;
}
