// The uniform-array layout (docs/light-layouts.md#uniform-arrays): the lecture's MAX_LIGHTS vec4
// arrays (shaders/lightpack/uniform_array_lights.glsl), fed from a LightTable.
//
//   LightTable table;
//   gl::UniformArrayLights uniforms(8);
//   gl::Program program({"my.vert", "my.frag", uniforms.defines(table.falloff()), &shaders});
//   uniforms.setUniforms(table, program);   // each frame: only what changed since this program's last
//   program.updateUniforms();
//
// The reader keeps no lights: it remembers, for each program it fed, the table and the version
// it last gave it, and hands over only the array elements stamped later. One reader serves any
// number of programs (each pass of a renderer, say).
#pragma once

#include "lightpack/gl/program.hpp"
#include "lightpack/light_table.hpp"
#include "lightpack/packing.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace lightpack::gl {

/// The `#define` that selects `falloff` in lighting.glsl: LP_FALLOFF_GLTF for the glTF falloff,
/// none for the constant-linear-quadratic one.
std::vector<std::pair<std::string, std::string>> falloffDefines(LightFalloff falloff);

/// Vec4 slots the uniform-array layout takes for `capacity` lights (four arrays plus lightCount).
int uniformArrayVectors(int capacity);

/// Vec4 slots the renderers' shaders keep for their other uniforms (material, its texture slots'
/// UV maps and layers, coverage, eye, ambient, the environment light, …: at most 47 in the PBR
/// program with the environment light and its ten texture slots, counted uniform by uniform; 56
/// leaves room for the material extensions to come).
inline constexpr int kReservedUniformVectors = 56;

/// True when `capacity` lights and `reserved` other vec4 fit `budget` vec4 of fragment uniforms.
bool fitsUniformBudget(int capacity, int budget, int reserved = kReservedUniformVectors);

/// The most lights that fit `budget` vec4 of fragment uniforms beside `reserved` others.
int uniformArrayCapacity(int budget, int reserved = kReservedUniformVectors);

/// Throws lightpack::Error when `capacity` lights do not fit this GL's fragment uniform budget
/// (GL_MAX_FRAGMENT_UNIFORM_VECTORS, 256 vec4 guaranteed on GL 3.3 hardware), leaving
/// `reserved` vec4 for the shader's other uniforms. Call it before compiling.
void checkUniformBudget(int capacity, int reserved = kReservedUniformVectors);

/// The names before the layouts were named (one release, then removed: CHANGELOG.md).
[[deprecated("renamed uniformArrayVectors")]] inline int classicLayoutVectors(int capacity) {
  return uniformArrayVectors(capacity);
}
[[deprecated("renamed uniformArrayCapacity")]] inline int forwardCapacity(int budget, int reserved = kReservedUniformVectors) {
  return uniformArrayCapacity(budget, reserved);
}

class UniformArrayLights {
 public:
  /// `capacity` is the program's MAX_LIGHTS (≥ 1).
  explicit UniformArrayLights(int capacity = kDefaultMaxLights);

  int capacity() const { return capacity_; }
  /// What a program including "lightpack/uniform_array_lights.glsl" needs: MAX_LIGHTS and the
  /// falloff's define.
  std::vector<std::pair<std::string, std::string>> defines(LightFalloff falloff) const;

  /// Sets on `program` the elements of the four arrays that changed in `table` since this reader
  /// last fed `program` (every element the first time, and every element of a slot the count
  /// grew over), and lightCount. Deferred: the upload is
  /// program.updateUniforms(). Throws lightpack::Error when the table uses more slots than the
  /// capacity.
  void setUniforms(const LightTable& table, Program& program);

 private:
  struct Fed {
    std::uint64_t program = 0;
    std::uint64_t table = 0;
    std::uint64_t version = 0;
    int count = 0;  // the lightCount it gave: slots past it were never sent, whatever their version
  };
  Fed& fedFor(const Program& program);

  int capacity_;
  std::uint64_t serial_;  // this reader, as Program::lightFeeder() names the last one
  std::vector<Fed> fed_;  // the programs fed lately, most recent last
};

}  // namespace lightpack::gl
