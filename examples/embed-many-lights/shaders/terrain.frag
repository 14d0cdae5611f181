#version 330 core
// Your own fragment shader with thousands of lights: include the clustered lights, call the loop.
// Each fragment visits the global lights and its cluster's, not all of them.
#include "lightpack/clustered_lights.glsl"
uniform vec3 eye;
uniform vec3 ambient;
uniform vec3 baseColor;
uniform vec3 specularColor;
uniform float shininess;
in vec3 worldPos;
in vec3 normal;
out vec4 color;
void main() {
  vec3 N = lp_safeNormalize(normal);
  vec3 V = lp_safeNormalize(eye - worldPos);
  vec3 diffuse, specular;
  lp_accumulateClusteredLights(worldPos, N, V, shininess, diffuse, specular);
  // The lecture's sum: ambient and diffuse take the base colour, specular its own.
  color = vec4(lp_combine(ambient, baseColor, diffuse, specular, specularColor), 1.0);
}
