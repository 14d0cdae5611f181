// Shadow maps (docs/shadows.md): a light's radiance × visibility, visibility in [0, 1], for
// programs built with LP_SHADOWS (the counts come from C++: LP_SHADOW_SLOTS, LP_SHADOW_CASCADES,
// LP_CUBE_BORDER); shadowed_lights.glsl loops over the shadowed lights with these. Without
// LP_SHADOWS this file declares nothing but an empty lp_beginShadows. The maps are read as
// lightpack::ShadowPlan (include/lightpack/shadows.hpp) describes them; gl's ShadowMaps sets
// these uniforms.
#ifdef LP_SHADOWS

uniform sampler2DArrayShadow lp_shadowMaps;  // every map of the frame, one layer per face or cascade
// World → clip: slot s's map at [s] (spot lights), the cascades' from [LP_SHADOW_SLOTS].
uniform mat4 lp_shadowMatrices[LP_SHADOW_SLOTS + LP_SHADOW_CASCADES];
// x = kind (ShadowKind: 0 perspective, 1 cube, 2 cascades), y = first layer,
// z = the map's side / the layer's side (its square starts at the layer's corner),
// w = world size of a texel per unit of depth along the map's axis (perspective and cube).
uniform vec4 lp_shadowMapping[LP_SHADOW_SLOTS];
// x = normal offset and y = slope-scaled bias (texels, ShadowSettings); z, w = a cube's near, far.
uniform vec4 lp_shadowOffsets[LP_SHADOW_SLOTS];
uniform vec4 lp_cascadeEnds;     // the camera's view depth where each cascade ends
uniform vec4 lp_cascadeTexels;   // the world size of a texel of each cascade
uniform vec4 lp_viewDepthRow;    // view depth = dot(lp_viewDepthRow, (P, 1)): minus the view matrix's third row

// The surface's own normal at this fragment (the triangle's, from the position's derivatives), on
// the side of the shading normal: what the map holds is the triangles, so the offsets below follow
// them, not the interpolated normal (on a tessellated sphere the two differ by up to half a facet,
// enough for acne). lp_beginShadows sets it once per fragment, outside every loop (derivatives
// need uniform control flow).
vec3 lp_shadowSurfaceNormal = vec3(0.0);

void lp_beginShadows(vec3 P, vec3 N) {
  vec3 g = cross(dFdx(P), dFdy(P));
  float len = length(g);
  g = len > 1e-30 ? g / len : N;
  lp_shadowSurfaceNormal = dot(g, N) < 0.0 ? -g : g;
}

// How far the lookup moves from P so that a surface does not shadow itself (acne): `texel` world
// units per texel, normalOffset texels along N and bias × tan(θ) texels towards the light, θ the
// angle between N and L (capped at tan θ = 10, 84°).
vec3 lp_shadowOffset(vec3 N, vec3 L, float texel, vec4 offsets) {
  float c = clamp(dot(N, L), 1e-4, 1.0);
  float tanTheta = min(sqrt(1.0 - c * c) / c, 10.0);
  return texel * (N * offsets.x + L * (offsets.y * tanTheta));
}

// 3×3 hardware comparisons one texel apart (each itself a bilinear 2×2), kept inside the map's
// square of the layer: the fraction of the neighbourhood nearer the light than `depth` is not.
float lp_shadowPcf(float layer, vec2 uv, float depth, float used) {
  vec2 texel = 1.0 / vec2(textureSize(lp_shadowMaps, 0).xy);
  vec2 lo = 0.5 * texel, hi = vec2(used) - 0.5 * texel;
  float lit = 0.0;
  for (int y = -1; y <= 1; ++y) {
    for (int x = -1; x <= 1; ++x) {
      lit += texture(lp_shadowMaps, vec4(clamp(uv + vec2(x, y) * texel, lo, hi), layer, min(depth, 1.0)));
    }
  }
  return lit / 9.0;
}

// The cube face of direction v from the light (+X −X +Y −Y +Z −Z), where in it (uv) and how
// far along its axis (major): lightpack::cubeFaceOf.
float lp_cubeFace(vec3 v, out vec2 uv, out float major) {
  vec3 a = abs(v);
  vec2 sc;
  float face;
  if (a.x >= a.y && a.x >= a.z) {
    major = a.x;
    face = v.x >= 0.0 ? 0.0 : 1.0;
    sc = vec2(v.x >= 0.0 ? -v.z : v.z, -v.y);
  } else if (a.y >= a.z) {
    major = a.y;
    face = v.y >= 0.0 ? 2.0 : 3.0;
    sc = vec2(v.x, v.y >= 0.0 ? v.z : -v.z);
  } else {
    major = a.z;
    face = v.z >= 0.0 ? 4.0 : 5.0;
    sc = vec2(v.z >= 0.0 ? v.x : -v.x, -v.y);
  }
  uv = (sc / major + 1.0) * 0.5;
  return face;
}

float lp_cascadeVisibility(vec4 mapping, vec4 offsets, vec3 P, vec3 N, vec3 L) {
  float depth = dot(lp_viewDepthRow, vec4(P, 1.0));
  int c = int(dot(step(lp_cascadeEnds, vec4(depth)), vec4(1.0)));  // cascades that end before P
  if (c >= LP_SHADOW_CASCADES) return 1.0;                          // beyond the last: unshadowed
  vec3 Q = P + lp_shadowOffset(N, L, lp_cascadeTexels[c], offsets);
  vec3 w = (lp_shadowMatrices[LP_SHADOW_SLOTS + c] * vec4(Q, 1.0)).xyz * 0.5 + 0.5;
  return lp_shadowPcf(mapping.y + float(c), w.xy * mapping.z, w.z, mapping.z);
}

float lp_cubeVisibility(vec4 mapping, vec4 offsets, vec3 P, vec3 N, vec3 L, vec3 lightPosition) {
  vec2 uv;
  float major;
  lp_cubeFace(P - lightPosition, uv, major);
  vec3 Q = P + lp_shadowOffset(N, L, mapping.w * major, offsets);
  float face = lp_cubeFace(Q - lightPosition, uv, major);
  // Each face is drawn kCubeBorderTexels wider on every side (lightpack::cubeFaceTangent).
  float side = float(textureSize(lp_shadowMaps, 0).x) * mapping.z;
  uv = 0.5 + (uv - 0.5) * ((side - 2.0 * float(LP_CUBE_BORDER)) / side);
  float near = offsets.z, far = offsets.w;
  float depth = 0.5 * ((far + near) / (far - near) - 2.0 * far * near / ((far - near) * major)) + 0.5;
  return lp_shadowPcf(mapping.y + face, uv * mapping.z, depth, mapping.z);
}

float lp_perspectiveVisibility(int slot, vec4 mapping, vec4 offsets, vec3 P, vec3 N, vec3 L) {
  float axial = (lp_shadowMatrices[slot] * vec4(P, 1.0)).w;  // a perspective clip w: depth along the axis
  vec3 Q = P + lp_shadowOffset(N, L, mapping.w * axial, offsets);
  vec4 clip = lp_shadowMatrices[slot] * vec4(Q, 1.0);
  vec3 w = clip.xyz / clip.w * 0.5 + 0.5;
  // Outside the map is outside the cone (the map's field of view is wider): nothing to shadow.
  if (clip.w <= 0.0 || any(lessThan(w.xy, vec2(0.0))) || any(greaterThan(w.xy, vec2(1.0)))) return 1.0;
  return lp_shadowPcf(mapping.y, w.xy * mapping.z, w.z, mapping.z);
}

// The visibility of the light in shadow slot `slot` from world point P (lp_beginShadows gave its
// surface normal), L the unit vector to the light.
float lp_shadowVisibility(int slot, vec3 P, vec3 L, vec3 lightPosition) {
  vec3 N = lp_shadowSurfaceNormal;
  vec4 mapping = lp_shadowMapping[slot];
  vec4 offsets = lp_shadowOffsets[slot];
  if (mapping.x > 1.5) return lp_cascadeVisibility(mapping, offsets, P, N, L);
  if (mapping.x > 0.5) return lp_cubeVisibility(mapping, offsets, P, N, L, lightPosition);
  return lp_perspectiveVisibility(slot, mapping, offsets, P, N, L);
}

#else
void lp_beginShadows(vec3 P, vec3 N) {}
#endif
