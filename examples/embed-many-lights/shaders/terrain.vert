#version 330 core
// The terrain is already in world space: no model matrix.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 viewProj;
out vec3 worldPos;
out vec3 normal;
void main() {
  worldPos = a_position;
  normal = a_normal;
  gl_Position = viewProj * vec4(a_position, 1.0);
}
