// The lecture's forward shader: every light in the uniform arrays, one formula for all
// of them (docs/lighting-model.md): the lecture's Blinn-Phong with a layer of a 2D array texture,
// or (LP_SHADING_PBR, a program of its own) glTF's metallic-roughness PBR, or (LP_SHADING_UNLIT)
// KHR_materials_unlit's base colour, lit by nothing.
// LP_COUNT_LIGHTS writes (lights evaluated, lights that add something) instead of a colour.
#include "lightpack/uniform_array_lights.glsl"
#include "scene_surface.glsl"

uniform vec3 eyePos;
uniform vec3 ambient;

out vec4 color;

void main() {
#if defined(LP_COUNT_LIGHTS)
  vec3 N = lp_safeNormalize(v_normal);
  float affecting = 0.0;
  for (int i = 0; i < lightCount; ++i) {
    affecting += lp_lightAffects(v_worldPos, N, lightPositions[i], lightColors[i], spotlightDirections[i],
                                 lightAttenuations[i]);
  }
  color = vec4(float(lightCount), affecting, 0.0, 1.0);
#elif defined(LP_SHADING_UNLIT)
  color = vec4(lp_sceneBaseColor(), lp_sceneAlpha());  // KHR_materials_unlit: the base colour term as it is
#elif defined(LP_SHADING_PBR)
  float alpha = lp_sceneAlpha();
  color = vec4(lp_shadePbr(v_worldPos, lp_sceneNormal(), eyePos, lp_sceneSurface(), ambient), alpha);
#else
  float alpha = lp_sceneAlpha();
  vec3 ambientHere = lp_ambientWithEnvironment(ambient, lp_safeNormalize(lp_sideNormal(v_normal)));
  color = vec4(lp_shade(v_worldPos, lp_sideNormal(v_normal), eyePos, lp_sceneBaseColor(), specularColor, shininess, ambientHere), alpha);
#endif
}
