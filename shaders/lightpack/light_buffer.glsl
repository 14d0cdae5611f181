// The texel-table layout's file before the layouts were named: kept for one release so that
// existing shaders compile (CHANGELOG.md); include "lightpack/texel_table_lights.glsl".
#include "lightpack/texel_table_lights.glsl"
