// The uniform-array layout's file before the layouts were named: kept for one release so that
// existing shaders compile (CHANGELOG.md); include "lightpack/uniform_array_lights.glsl".
#include "lightpack/uniform_array_lights.glsl"
