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
  ForwardRenderer(const Scene& scene, const SceneAssets& assets, int maxLights, const RendererOptions& options)
      : RendererBase(scene, assets, options),
        capacity_(maxLights),
        managers_{LightManager(maxLights), LightManager(maxLights), LightManager(maxLights)} {
    checkUniformBudget(capacity_);
    ForwardRenderer::setLights(scene.lights);
  }

  RendererKind kind() const override { return RendererKind::Forward; }

  void setShadedLights(std::span<const Light> lights) override {
    if (static_cast<int>(lights.size()) > capacity_) {
      throw Error(fmt::format("{} lights, but the forward renderer holds at most {} (MAX_LIGHTS, the lecture's "
                              "uniform arrays); the clustered renderer takes thousands",
                              lights.size(), capacity_));
    }
    LightManager next(capacity_, falloff_);
    for (const Light& light : lights) next.add(light);  // validates, naming the light's index
    if (std::any_of(lights.begin(), lights.end(), [](const Light& l) { return l.shadow.has_value(); })) {
      // The shadowed lights' uniforms share the fragment budget with the lecture's arrays.
      checkUniformBudget(capacity_, kReservedUniformVectors + shadowUniformVectors());
    }
    // Each pass's program has its own manager, so that each gets every change; a fresh manager
    // marks every slot changed, and each Program's cache still uploads only the values that
    // differ from what GL holds.
    for (LightManager& manager : managers_) manager = next;
  }

 private:
  ProgramSources sources(Pass pass) const override {
    auto defines = passDefines(pass);
    defines.emplace_back("MAX_LIGHTS", std::to_string(capacity_));
    return {"forward.vert", "forward.frag", defines, nullptr, pass != Pass::Counts};
  }

  void prepare(GeometryProgram& program, Pass pass) override {
    setLightUniforms(managers_[static_cast<std::size_t>(pass)], program.program);
  }

  void drawFrame(const FrameView& view, glm::ivec2 viewport, bool counts) override {
    if (!counts) drawShadows(view);
    drawScene(view, viewport, counts);
  }

  int capacity_;
  std::array<LightManager, kPassCount> managers_;
};

}  // namespace

std::unique_ptr<Renderer> makeForwardRenderer(const Scene& scene, const SceneAssets& assets, const RendererOptions& options) {
  const int maxLights = options.maxLights > 0 ? options.maxLights : std::max(kDefaultMaxLights, static_cast<int>(scene.lights.size()));
  return std::make_unique<ForwardRenderer>(scene, assets, maxLights, options);
}

}  // namespace lightpack::gl
