#version 330 core
// Exercises Program's reflection: the classic arrays, a uniform block, an unused uniform.
#include "lightpack/uniform_array_lights.glsl"

layout(std140) uniform Material {
  vec4 tint;
  float gloss;
  mat4 extra;
};

uniform float unusedButDeclared;   // never read: the linker drops it
uniform vec3 eyePos;

out vec4 color;

void main() {
  vec3 diffuse, specular;
  lp_accumulateLights(vec3(0.0), vec3(0.0, 1.0, 0.0), normalize(eyePos), gloss, diffuse, specular);
  color = vec4(diffuse + specular, 1.0) * tint + extra[0];
}
