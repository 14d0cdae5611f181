// Clustered forward shading (docs/clustered.md): the lights of this fragment's cluster, plus the
// global ones, through lightpack/clustered_lights.glsl (the include user shaders get too); the
// lecture's Blinn-Phong, or (LP_SHADING_PBR, a program of its own) glTF's PBR, or (LP_SHADING_UNLIT)
// KHR_materials_unlit's base colour, lit by nothing.
// LP_BRUTE_FORCE loops over every light in the texel table instead (for tests and benchmarks);
// LP_COUNT_LIGHTS writes (lights evaluated, lights that add something) instead of a colour.
#include "lightpack/clustered_lights.glsl"
#include "scene_surface.glsl"

uniform vec3 eyePos;
uniform vec3 ambient;

out vec4 color;

void main() {
  vec3 P = v_worldPos;
#if defined(LP_COUNT_LIGHTS)
  color = vec4(lp_countClusteredLights(P, lp_safeNormalize(v_normal)), 0.0, 1.0);
#elif defined(LP_SHADING_UNLIT)
  color = vec4(lp_sceneBaseColor(), lp_sceneAlpha());  // KHR_materials_unlit: the base colour term as it is
#elif defined(LP_SHADING_PBR)
  float alpha = lp_sceneAlpha();
  vec3 V = lp_safeNormalize(eyePos - P);
  LpPbrSurface s = lp_sceneSurface();
  vec3 N = lp_safeNormalize(lp_sceneNormal());
  color = vec4(lp_pbrFinalColor(s, N, V, ambient, lp_accumulateClusteredLightsPbr(P, N, V, s)), alpha);
#else
  float alpha = lp_sceneAlpha();
  vec3 V = lp_safeNormalize(eyePos - P);
  vec3 N = lp_safeNormalize(lp_sideNormal(v_normal));
  vec3 diffuse, specular;
  lp_accumulateClusteredLights(P, N, V, shininess, diffuse, specular);
  color = vec4(lp_combine(lp_ambientWithEnvironment(ambient, N), lp_sceneBaseColor(), diffuse, specular, specularColor), alpha);
#endif
}
