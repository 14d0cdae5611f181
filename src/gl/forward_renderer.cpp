// The forward renderer: the lecture's uniform arrays and loop (docs/light-layouts.md#uniform-arrays).
#include "lightpack/error.hpp"
#include "lightpack/gl/uniform_array_lights.hpp"
#include "renderer_base.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace lightpack::gl {
namespace {

class ForwardRenderer final : public RendererBase {
 public:
  ForwardRenderer(const Scene& scene, const SceneAssets& assets, int maxLights, const RendererOptions& options)
      : RendererBase(scene, assets, options), uniforms_(maxLights) {
    checkUniformBudget(uniforms_.capacity());
    ForwardRenderer::setLights(scene.lights);
  }

  RendererKind kind() const override { return RendererKind::Forward; }

  void checkLights(std::span<const Light> lights) const override {
    const int capacity = uniforms_.capacity();
    if (static_cast<int>(lights.size()) > capacity) {
      throw Error(fmt::format("{} lights, but the forward renderer holds at most {} (MAX_LIGHTS, the lecture's "
                              "uniform arrays); the clustered renderer takes thousands",
                              lights.size(), capacity));
    }
    if (std::any_of(lights.begin(), lights.end(), [](const Light& l) { return l.shadow.has_value(); })) {
      // The shadowed lights' uniforms share the fragment budget with the uniform arrays.
      checkUniformBudget(capacity, kReservedUniformVectors + shadowUniformVectors());
    }
  }

 private:
  ProgramSources sources(Pass pass) const override {
    auto defines = passDefines(pass);
    defines.emplace_back("MAX_LIGHTS", std::to_string(uniforms_.capacity()));
    return {"forward.vert", "forward.frag", defines, nullptr, pass != Pass::Counts};
  }

  // One reader for every pass's program: it remembers what each program was given last.
  void prepare(GeometryProgram& program, Pass) override { uniforms_.setUniforms(lights(), program.program); }

  void drawFrame(const FrameView& view, glm::ivec2 viewport, bool counts) override {
    if (!counts) drawShadows(view);
    drawScene(view, viewport, counts);
  }

  UniformArrayLights uniforms_;
};

}  // namespace

std::unique_ptr<Renderer> makeForwardRenderer(const Scene& scene, const SceneAssets& assets, const RendererOptions& options) {
  const int maxLights = options.maxLights > 0 ? options.maxLights : std::max(kDefaultMaxLights, static_cast<int>(scene.lights.size()));
  return std::make_unique<ForwardRenderer>(scene, assets, maxLights, options);
}

}  // namespace lightpack::gl
