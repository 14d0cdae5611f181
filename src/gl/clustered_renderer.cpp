// The clustered forward renderer (and its brute-force mode): the scene's geometry drawn through
// gl::ClusteredLights and lightpack/clustered_lights.glsl, the same type and include a program
// with its own shaders uses (docs/clustered.md).
#include "lightpack/gl/clustered_lights.hpp"
#include "renderer_base.hpp"

#include <epoxy/gl.h>

#include <chrono>

namespace lightpack::gl {
namespace {

// Texture units 0 and 1 hold the scene's texture arrays; the lights take the next three.
constexpr int kFirstLightUnit = 2;

class ClusteredRenderer final : public RendererBase {
 public:
  ClusteredRenderer(const Scene& scene, const SceneAssets& assets, bool bruteForce, const RendererOptions& options)
      : RendererBase(scene, assets, options.loop), bruteForce_(bruteForce),
        lights_({scene.lightFalloff, options.clusters, bruteForce}) {
    setLights(scene.lights);
  }

  RendererKind kind() const override { return bruteForce_ ? RendererKind::BruteForce : RendererKind::Clustered; }

  void setLights(std::span<const Light> lights) override { lights_.setLights(lights); }

 private:
  ProgramSources sources(Pass pass) const override {
    auto defines = passDefines(pass);  // the model's and the falloff's: lights_.defines() but for brute force
    if (bruteForce_) defines.emplace_back("LP_BRUTE_FORCE", "1");
    return {"forward.vert", "clustered.frag", defines, nullptr, pass != Pass::Counts};
  }

  void drawFrame(const FrameView& view, glm::ivec2 viewport, bool counts) override {
    const auto start = std::chrono::steady_clock::now();
    lights_.prepareFrame(view, viewport);
    stats_.assignMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    stats_.indexCount = lights_.frame().indices.size();
    stats_.fellBack = lights_.fellBack();
    drawScene(view, viewport, counts);
    for (int unit = kFirstLightUnit; unit < kFirstLightUnit + ClusteredLights::kTextureUnits; ++unit) {
      glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
      glBindTexture(GL_TEXTURE_BUFFER, 0);
    }
    glActiveTexture(GL_TEXTURE0);
  }

  void prepare(GeometryProgram& target, Pass) override { lights_.bind(target.program, kFirstLightUnit); }

  bool bruteForce_;
  ClusteredLights lights_;
};

}  // namespace

std::unique_ptr<Renderer> makeClusteredRenderer(const Scene& scene, const SceneAssets& assets, bool bruteForce,
                                                const RendererOptions& options) {
  return std::make_unique<ClusteredRenderer>(scene, assets, bruteForce, options);
}

}  // namespace lightpack::gl
