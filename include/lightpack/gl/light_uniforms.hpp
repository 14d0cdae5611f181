// The glue between LightManager (no GL) and Program: the lecture's LightManager.setUniforms().
#pragma once

#include "lightpack/gl/program.hpp"
#include "lightpack/light_manager.hpp"

#include <string>
#include <utility>
#include <vector>

namespace lightpack::gl {

/// The `#define`s a program including "lightpack/lights.glsl" needs: MAX_LIGHTS = capacity,
/// and the manager's falloff (falloffDefines).
std::vector<std::pair<std::string, std::string>> lightDefines(const LightManager& lights);

/// The `#define` that selects `falloff` in lighting.glsl: LP_FALLOFF_GLTF for the glTF falloff,
/// none for the lecture's.
std::vector<std::pair<std::string, std::string>> falloffDefines(LightFalloff falloff);

/// Vec4 slots the classic layout takes for `capacity` lights (four arrays plus lightCount).
int classicLayoutVectors(int capacity);

/// Vec4 slots the forward shader keeps for its other uniforms (material, its texture slots' UV
/// maps, coverage, eye, ambient, …: 28 in the PBR program).
inline constexpr int kReservedUniformVectors = 32;

/// True when `capacity` lights and `reserved` other vec4 fit `budget` vec4 of fragment uniforms.
bool fitsUniformBudget(int capacity, int budget, int reserved = kReservedUniformVectors);

/// The most lights that fit `budget` vec4 of fragment uniforms beside `reserved` others.
int forwardCapacity(int budget, int reserved = kReservedUniformVectors);

/// Throws lightpack::Error when `capacity` lights do not fit this GL's fragment uniform budget
/// (GL_MAX_FRAGMENT_UNIFORM_VECTORS, 256 vec4 guaranteed on GL 3.3 hardware), leaving
/// `reserved` vec4 for the shader's other uniforms. Call it before compiling.
void checkUniformBudget(int capacity, int reserved = kReservedUniformVectors);

/// Hands the arrays (only the ranges that changed) and lightCount to `program`, then marks the
/// manager uploaded. The upload itself happens in program.updateUniforms() (deferred).
void setLightUniforms(LightManager& lights, Program& program);

}  // namespace lightpack::gl
