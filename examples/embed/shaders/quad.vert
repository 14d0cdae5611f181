#version 330 core
// A quad in the XZ plane (y = 0), 4 x 4 world units, seen from above.
uniform mat4 viewProj;
out vec3 worldPos;
void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1)) * 4.0 - 2.0;
  worldPos = vec3(corner.x, 0.0, corner.y);
  gl_Position = viewProj * vec4(worldPos, 1.0);
}
