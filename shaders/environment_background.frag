// The environment behind the scene (docs/environment.md#background): each pixel's view ray,
// from the inverse of the view-projection, read from the specular levels at `roughness`
// (0: sharp, 0.5: blurred) with the environment's rotation and intensity. Drawn first, at the
// far plane, without depth.
#ifndef LP_ENVIRONMENT
#define LP_ENVIRONMENT 1  // this stage is the environment: it always reads it
#endif
#include "lightpack/environment.glsl"

uniform mat4 inverseViewProj;
uniform float roughness;
in vec2 v_uv;
out vec4 color;

void main() {
  vec4 near = inverseViewProj * vec4(v_uv * 2.0 - 1.0, -1.0, 1.0);
  vec4 far = inverseViewProj * vec4(v_uv * 2.0 - 1.0, 1.0, 1.0);
  vec3 direction = normalize(far.xyz / far.w - near.xyz / near.w);
  color = vec4(lp_environmentSpecular(direction, roughness), 1.0);
}
