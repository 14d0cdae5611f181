// The built-in renderers' vertex stage: world position, world normal, world tangent, both UV
// sets and the vertex colour for the fragment stage.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_texCoord;
layout(location = 3) in vec4 a_tangent;   // xyz, w = handedness; (0, 0, 0, 0) where the mesh has none (PBR only)
layout(location = 4) in vec4 a_color;     // linear RGBA (glTF's COLOR_0); (1, 1, 1, 1) where the mesh has none
layout(location = 5) in vec2 a_texCoord1; // the second UV set (TEXCOORD_1); 0 where the mesh has none

uniform mat4 worldMatrix;
uniform mat3 normalMatrix;   // inverse transpose of worldMatrix's upper 3x3
uniform mat4 viewProjMatrix;

// The depth pre-pass (depth.frag) must put every pixel exactly where the colour pass does.
invariant gl_Position;

out vec3 v_worldPos;
out vec3 v_normal;
out vec2 v_texCoord;
out vec2 v_texCoord1;
out vec4 v_color;
#ifdef LP_SHADING_PBR
out vec4 v_tangent;
#endif

void main() {
  vec4 world = worldMatrix * vec4(a_position, 1.0);
  v_worldPos = world.xyz;
  v_normal = normalMatrix * a_normal;
  v_texCoord = a_texCoord;
  v_texCoord1 = a_texCoord1;
  v_color = a_color;
#ifdef LP_SHADING_PBR
  // Tangents follow the surface, as positions do (not the normal matrix); mirrored worlds flip w.
  v_tangent = vec4(mat3(worldMatrix) * a_tangent.xyz, a_tangent.w * sign(determinant(mat3(worldMatrix))));
#endif
  gl_Position = viewProjMatrix * world;
}
