// The lights with a shadow map this frame (docs/shadows.md#in-the-shaders): a loop of their own
// after the layout's, over uniforms of their own, so that the lecture's loops (and the clustered
// lists) carry no shadow code and no branch for the other lights: the renderer gives those
// loops a black light in each shadowed light's place. Without LP_SHADOWS both functions add
// nothing. Needs lighting.glsl and pbr.glsl.
#ifdef LP_SHADOWS
uniform vec4 lp_shadowLights[4 * LP_SHADOW_SLOTS];  // slot s's light: the uniform arrays' four vec4 at 4s …
uniform int lp_shadowCount;                         // slots in use this frame: 0 … lp_shadowCount − 1
#endif

// Adds the shadowed lights' Blinn-Phong diffuse and specular at P, each times its visibility.
void lp_addShadowedLights(inout vec3 diffuse, inout vec3 specular, vec3 P, vec3 N, vec3 V, float shininess) {
#ifdef LP_SHADOWS
  lp_beginShadows(P, N);
  for (int s = 0; s < lp_shadowCount; ++s) {
    lp_addShadowedLight(diffuse, specular, P, N, V, shininess, lp_shadowLights[4 * s], lp_shadowLights[4 * s + 1],
                        lp_shadowLights[4 * s + 2], lp_shadowLights[4 * s + 3], s);
  }
#endif
}

// The same for the PBR model.
vec3 lp_shadowedLightsPbr(vec3 P, vec3 N, vec3 V, LpPbrSurface surface) {
  vec3 color = vec3(0.0);
#ifdef LP_SHADOWS
  lp_beginShadows(P, N);
  for (int s = 0; s < lp_shadowCount; ++s) {
    lp_addShadowedLightPbr(color, P, N, V, surface, lp_shadowLights[4 * s], lp_shadowLights[4 * s + 1],
                           lp_shadowLights[4 * s + 2], lp_shadowLights[4 * s + 3], s);
  }
#endif
  return color;
}
