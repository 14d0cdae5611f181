// The shadow maps' depth of alpha-masked casters (docs/shadows.md): forward.vert's positions and
// UVs, and no depth where the base colour's alpha (factor × texel × vertex colour) is below the
// material's alphaCutoff: leaves and fences cast the shadow of what they show.
#include "lightpack/lighting.glsl"  // what scene_surface.glsl needs under any model's defines
#include "lightpack/pbr.glsl"
#include "scene_surface.glsl"

uniform vec3 eyePos;   // what every GeometryProgram names (set per frame); unused here
uniform vec3 ambient;

void main() { lp_sceneAlpha(); }  // discards below the cutoff
