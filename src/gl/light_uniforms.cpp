#include "lightpack/gl/light_uniforms.hpp"

namespace lightpack::gl {

std::vector<std::pair<std::string, std::string>> lightDefines(const LightManager& lights) {
  return UniformArrayLights(lights.capacity()).defines(lights.falloff());
}

void setLightUniforms(LightManager& lights, Program& program) {
  for (const LightArrayField& f : kLightArrayFields) {
    if (const auto range = lights.dirty(f.which)) {
      const auto values = lights.array(f.which).subspan(static_cast<std::size_t>(range->first),
                                                        static_cast<std::size_t>(range->count));
      program.setUniform(f.uniformName, values, range->first);
    }
  }
  if (lights.countDirty()) program.setUniform(uniform_names::kCount, lights.lightCount());
  lights.markUploaded();
}

}  // namespace lightpack::gl
