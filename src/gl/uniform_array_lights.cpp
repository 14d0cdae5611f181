#include "lightpack/gl/uniform_array_lights.hpp"

#include "lightpack/error.hpp"

#include "lightpack/gl/gl_api.hpp"
#include <fmt/format.h>

#include <algorithm>
#include <atomic>

namespace lightpack::gl {

std::vector<std::pair<std::string, std::string>> falloffDefines(LightFalloff falloff) {
  if (falloff == LightFalloff::Gltf) return {{"LP_FALLOFF_GLTF", "1"}};
  return {};
}

int uniformArrayVectors(int capacity) { return kLightArrayCount * capacity + 1; }

bool fitsUniformBudget(int capacity, int budget, int reserved) {
  return uniformArrayVectors(capacity) + reserved <= budget;
}

int uniformArrayCapacity(int budget, int reserved) {
  return std::max(0, (budget - reserved - uniformArrayVectors(0)) / kLightArrayCount);
}

void checkUniformBudget(int capacity, int reserved) {
  GLint budget = 0;
  glGetIntegerv(GL_MAX_FRAGMENT_UNIFORM_VECTORS, &budget);
  const int needed = uniformArrayVectors(capacity) + reserved;
  if (!fitsUniformBudget(capacity, budget, reserved)) {
    throw Error(fmt::format(
        "{} lights need {} vec4 of fragment uniforms (4 per light + {} for the rest), but this GL "
        "allows {} (GL_MAX_FRAGMENT_UNIFORM_VECTORS); use at most {} lights in uniform arrays, or "
        "texel tables (gl::ClusteredLights in your program, the clustered renderer in lightpack's), "
        "which keep lights in a buffer texture",
        capacity, needed, reserved + uniformArrayVectors(0), budget, uniformArrayCapacity(budget, reserved)));
  }
}

namespace {
std::atomic<std::uint64_t> nextReader{1};
}  // namespace

UniformArrayLights::UniformArrayLights(int capacity) : capacity_(capacity), serial_(nextReader++) {
  if (capacity < 1) throw Error(fmt::format("UniformArrayLights capacity {} must be at least 1", capacity));
}

std::vector<std::pair<std::string, std::string>> UniformArrayLights::defines(LightFalloff falloff) const {
  auto defines = falloffDefines(falloff);
  defines.emplace_back("MAX_LIGHTS", std::to_string(capacity_));
  return defines;
}

// The record of what `program` was given; a new one (version 0: give everything) for a program
// not fed lately. Programs that were deleted leave their records, so only the last few are kept.
UniformArrayLights::Fed& UniformArrayLights::fedFor(const Program& program) {
  constexpr std::size_t kRemembered = 8;
  const auto it = std::find_if(fed_.begin(), fed_.end(), [&](const Fed& f) { return f.program == program.serial(); });
  if (it != fed_.end()) return *it;
  if (fed_.size() == kRemembered) fed_.erase(fed_.begin());
  return fed_.emplace_back(Fed{program.serial(), 0, 0, 0});
}

void UniformArrayLights::setUniforms(const LightTable& table, Program& program) {
  const int count = table.slotCount();
  if (count > capacity_) {
    throw Error(fmt::format("{} lights, but these uniform arrays hold at most {} (MAX_LIGHTS); texel tables "
                            "(gl::ClusteredLights, the clustered renderer) take thousands", count, capacity_));
  }
  Fed& fed = fedFor(program);
  // Another reader fed the program since (renderers sharing a ProgramCache): give everything.
  const bool sameTable = fed.table == table.id() && program.lightFeeder() == serial_;
  const std::uint64_t since = sameTable ? fed.version : 0;
  // Slots at or past the count last given were not sent when they changed (the shader did not
  // read them), so they go up whole: a field equal to the dark light's never gets a new version.
  const int sentBefore = sameTable ? fed.count : 0;
  for (const LightArrayField& f : kLightArrayFields) {
    // The changed elements of this array, as one range (Program uploads it as one call).
    int first = count, end = 0;
    for (int slot = 0; slot < count; ++slot) {
      if (since == 0 || slot >= sentBefore || table.versionOf(slot, f.which) > since) {
        first = std::min(first, slot);
        end = slot + 1;
      }
    }
    if (first < end) {
      const auto values = table.array(f.which).subspan(static_cast<std::size_t>(first), static_cast<std::size_t>(end - first));
      program.setUniform(f.uniformName, values, first);
    }
  }
  program.setUniform(uniform_names::kCount, count);  // Program's cache drops an unchanged value
  fed = Fed{program.serial(), table.id(), table.version(), count};
  program.setLightFeeder(serial_);
}

}  // namespace lightpack::gl
