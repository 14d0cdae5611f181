#version 330 core
// The forward path's vertex stage: world position, world normal and UV for the fragment stage.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_texCoord;

uniform mat4 worldMatrix;
uniform mat3 normalMatrix;   // inverse transpose of worldMatrix's upper 3x3
uniform mat4 viewProjMatrix;

out vec3 v_worldPos;
out vec3 v_normal;
out vec2 v_texCoord;

void main() {
  vec4 world = worldMatrix * vec4(a_position, 1.0);
  v_worldPos = world.xyz;
  v_normal = normalMatrix * a_normal;
  v_texCoord = a_texCoord;
  gl_Position = viewProjMatrix * world;
}
