// The glue between the lecture's LightManager (no GL) and Program: the lecture's
// LightManager.setUniforms(), over the uniform-array layout (uniform_array_lights.hpp).
#pragma once

#include "lightpack/gl/program.hpp"
#include "lightpack/gl/uniform_array_lights.hpp"
#include "lightpack/light_manager.hpp"

#include <string>
#include <utility>
#include <vector>

namespace lightpack::gl {

/// The `#define`s a program including "lightpack/uniform_array_lights.glsl" needs: MAX_LIGHTS =
/// capacity, and the manager's falloff (falloffDefines).
std::vector<std::pair<std::string, std::string>> lightDefines(const LightManager& lights);

/// Hands the arrays (only the ranges that changed) and lightCount to `program`, then marks the
/// manager uploaded. The upload itself happens in program.updateUniforms() (deferred).
void setLightUniforms(LightManager& lights, Program& program);

}  // namespace lightpack::gl
