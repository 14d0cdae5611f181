#version 330 core
// The lecture's forward shader: every light in the classic uniform arrays, Blinn-Phong ambient +
// diffuse + specular, base colour from a layer of a 2D array texture (docs/lighting-model.md).
#include "lightpack/lights.glsl"

uniform vec3 eyePos;
uniform vec3 ambient;
uniform vec3 baseColor;
uniform vec3 specularColor;
uniform float shininess;
uniform sampler2DArray tex;   // sRGB layers, sampled as linear
uniform float texLayer;       // layer 0 is white (untextured materials)

in vec3 v_worldPos;
in vec3 v_normal;
in vec2 v_texCoord;

out vec4 color;

void main() {
#ifdef LP_COUNT_LIGHTS
  // The light-count debug view: (lights evaluated, lights that add something).
  vec3 N = lp_safeNormalize(v_normal);
  float affecting = 0.0;
  for (int i = 0; i < lightCount; ++i) {
    affecting += lp_lightAffects(v_worldPos, N, lightPositions[i], lightColors[i], spotlightDirections[i],
                                 lightAttenuations[i]);
  }
  color = vec4(float(lightCount), affecting, 0.0, 1.0);
#else
  vec3 base = baseColor * texture(tex, vec3(v_texCoord, texLayer)).rgb;
  color = vec4(lp_shade(v_worldPos, v_normal, eyePos, base, specularColor, shininess, ambient), 1.0);
#endif
}
