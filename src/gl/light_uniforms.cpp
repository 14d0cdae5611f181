#include "lightpack/gl/light_uniforms.hpp"

#include "lightpack/error.hpp"
#include "lightpack/packing.hpp"

#include "lightpack/gl/gl_api.hpp"
#include <fmt/format.h>

#include <algorithm>

namespace lightpack::gl {

std::vector<std::pair<std::string, std::string>> falloffDefines(LightFalloff falloff) {
  if (falloff == LightFalloff::Gltf) return {{"LP_FALLOFF_GLTF", "1"}};
  return {};
}

std::vector<std::pair<std::string, std::string>> lightDefines(const LightManager& lights) {
  auto defines = falloffDefines(lights.falloff());
  defines.emplace_back("MAX_LIGHTS", std::to_string(lights.capacity()));
  return defines;
}

int classicLayoutVectors(int capacity) { return 4 * capacity + 1; }

bool fitsUniformBudget(int capacity, int budget, int reserved) {
  return classicLayoutVectors(capacity) + reserved <= budget;
}

int forwardCapacity(int budget, int reserved) { return std::max(0, (budget - reserved - classicLayoutVectors(0)) / 4); }

void checkUniformBudget(int capacity, int reserved) {
  GLint budget = 0;
  glGetIntegerv(GL_MAX_FRAGMENT_UNIFORM_VECTORS, &budget);
  const int needed = classicLayoutVectors(capacity) + reserved;
  if (!fitsUniformBudget(capacity, budget, reserved)) {
    throw Error(fmt::format(
        "{} lights need {} vec4 of fragment uniforms (4 per light + {} for the rest), but this GL "
        "allows {} (GL_MAX_FRAGMENT_UNIFORM_VECTORS); use at most {} lights on the forward path, or "
        "the clustered path (gl::ClusteredLights in your program, the clustered renderer in lightpack's), "
        "which keeps lights in a buffer texture",
        capacity, needed, reserved + classicLayoutVectors(0), budget, forwardCapacity(budget, reserved)));
  }
}

void setLightUniforms(LightManager& lights, Program& program) {
  namespace names = uniform_names;
  const std::pair<LightArray, const char*> arrays[] = {
      {LightArray::Positions, names::kPositions},
      {LightArray::Colors, names::kColors},
      {LightArray::SpotDirections, names::kSpotDirections},
      {LightArray::Attenuations, names::kAttenuations}};
  for (const auto& [which, name] : arrays) {
    if (const auto range = lights.dirty(which)) {
      const auto values = lights.array(which).subspan(static_cast<std::size_t>(range->first),
                                                      static_cast<std::size_t>(range->count));
      program.setUniform(name, values, range->first);
    }
  }
  if (lights.countDirty()) program.setUniform(names::kCount, lights.lightCount());
  lights.markUploaded();
}

}  // namespace lightpack::gl
