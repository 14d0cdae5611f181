// The forward renderer: the lecture's classic uniform arrays and loop (docs/light-layouts.md).
#include "lightpack/error.hpp"
#include "lightpack/gl/light_uniforms.hpp"
#include "lightpack/light_manager.hpp"
#include "renderer_base.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace lightpack::gl {
namespace {

class ForwardRenderer final : public RendererBase {
 public:
  ForwardRenderer(const Scene& scene, const SceneAssets& assets, int maxLights)
      : RendererBase(scene, assets),
        lights_(maxLights, scene.lightFalloff),
        program_(sources(lights_, false)),
        countProgram_(sources(lights_, true)) {
    setLights(scene.lights);
  }

  RendererKind kind() const override { return RendererKind::Forward; }

  void setLights(std::span<const Light> lights) override {
    if (static_cast<int>(lights.size()) > lights_.capacity()) {
      throw Error(fmt::format("{} lights, but the forward renderer holds at most {} (MAX_LIGHTS, the lecture's "
                              "uniform arrays); the clustered renderer takes thousands",
                              lights.size(), lights_.capacity()));
    }
    LightManager next(lights_.capacity(), lights_.falloff());
    for (const Light& light : lights) next.add(light);  // validates, naming the light's index
    // A fresh manager marks every slot changed; each Program's cache still uploads only the
    // values that differ from what GL holds.
    lights_ = std::move(next);
    countLights_ = lights_;
  }

 private:
  static ProgramSources sources(const LightManager& lights, bool counts) {
    checkUniformBudget(lights.capacity());
    auto defines = lightDefines(lights);
    if (counts) defines.emplace_back("LP_COUNT_LIGHTS", "1");
    return {"forward.vert", "forward.frag", defines, nullptr, !counts};
  }

  void drawFrame(const Camera& camera, glm::ivec2 viewport, bool counts) override {
    GeometryProgram& program = counts ? countProgram_ : program_;
    beginFrame(program, camera, viewport);
    setLightUniforms(counts ? countLights_ : lights_, program.program);
    geometry_.draw(program);
  }

  LightManager lights_;
  LightManager countLights_;  // its own change tracking for the second program
  GeometryProgram program_;
  GeometryProgram countProgram_;
};

}  // namespace

std::unique_ptr<Renderer> makeForwardRenderer(const Scene& scene, const SceneAssets& assets, int maxLights) {
  if (maxLights <= 0) maxLights = std::max(kDefaultMaxLights, static_cast<int>(scene.lights.size()));
  return std::make_unique<ForwardRenderer>(scene, assets, maxLights);
}

}  // namespace lightpack::gl
