#version 330 core
// Your own shader, lit by lightpack: include the classic light arrays and loop.
#include "lightpack/uniform_array_lights.glsl"
uniform vec3 eye;
in vec3 worldPos;
out vec4 color;
void main() {
  vec3 diffuse, specular;
  lp_accumulateLights(worldPos, vec3(0.0, 1.0, 0.0), normalize(eye - worldPos), 16.0, diffuse, specular);
  color = vec4(diffuse * 0.8 + specular * 0.2, 1.0);
}
