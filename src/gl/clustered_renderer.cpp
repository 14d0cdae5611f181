// The clustered forward renderer (and its brute-force mode): lights in a buffer texture,
// assigned to clusters on the CPU every frame (docs/clustered.md).
#include "lightpack/error.hpp"
#include "lightpack/log.hpp"
#include "lightpack/gl/light_uniforms.hpp"
#include "renderer_base.hpp"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <chrono>
#include <optional>
#include <vector>

namespace lightpack::gl {
namespace {

class ClusteredRenderer final : public RendererBase {
 public:
  ClusteredRenderer(const Scene& scene, const SceneAssets& assets, bool bruteForce, const ClusterConfig& config)
      : RendererBase(scene, assets), bruteForce_(bruteForce), config_(config) {
    GLint texels = 0;
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &texels);
    maxTexels_ = static_cast<std::size_t>(texels);
    setLights(scene.lights);
  }

  RendererKind kind() const override { return bruteForce_ ? RendererKind::BruteForce : RendererKind::Clustered; }

  void setLights(std::span<const Light> lights) override {
    for (std::size_t i = 0; i < lights.size(); ++i) requireValid(lights[i], static_cast<int>(i), falloff_);
    if (lights.size() * 4 > maxTexels_) {
      throw Error(fmt::format("{} lights need {} texels, but this GL's buffer textures hold {} "
                              "(GL_MAX_TEXTURE_BUFFER_SIZE)", lights.size(), lights.size() * 4, maxTexels_));
    }
    lights_.assign(lights.begin(), lights.end());
  }

 private:
  ProgramSources sources(Pass pass) const override {
    auto defines = passDefines(pass);
    if (bruteForce_ || programSet() == kFallbackSet) defines.emplace_back("LP_BRUTE_FORCE", "1");
    return {"forward.vert", "clustered.frag", defines, nullptr, pass != Pass::Counts};
  }

  void drawFrame(const FrameView& view, glm::ivec2 viewport, bool counts) override {
    const auto start = std::chrono::steady_clock::now();
    assigned_ = assign(view, viewport);
    const bool fallBack = !bruteForce_ && assigned_.overflowed;
    upload(assigned_, fallBack);
    stats_.assignMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    stats_.indexCount = assigned_.indices.size();
    stats_.fellBack = fallBack;
    view_ = view.view;
    // A frame whose index list overflowed is drawn by the brute-force programs (compiled the first
    // time it happens): every fragment over every light, no light dropped.
    useProgramSet(fallBack ? kFallbackSet : 0);
    drawScene(view, viewport, counts);
    for (int unit : {4, 3, 2}) {
      glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
      glBindTexture(GL_TEXTURE_BUFFER, 0);
    }
    glActiveTexture(GL_TEXTURE0);
  }

  // The light tables' uniforms and texture units (0 and 1 hold the scene's texture arrays).
  void prepare(GeometryProgram& target, Pass) override {
    Program& program = target.program;
    program.setUniform("lp_lightTexels", 2);
    program.setUniform("lp_globalLightCount", assigned_.globalCount);
    lightTexels_.bind(2);
    if (bruteForce_ || programSet() == kFallbackSet) {
      program.setUniform("lp_lightTotal", static_cast<int>(assigned_.lights.size()));
      return;
    }
    program.setUniform("lp_clusterRanges", 3);
    program.setUniform("lp_clusterLights", 4);
    program.setUniform("lp_viewMatrix", view_);
    program.setUniform("lp_gridSize", glm::ivec3(assigned_.grid.tiles, assigned_.grid.slices));
    program.setUniform("lp_tileSize", assigned_.grid.tileSize);
    program.setUniform("lp_sliceScaleBias", glm::vec2(assigned_.grid.sliceScale, assigned_.grid.sliceBias));
    clusterRanges_.bind(3);
    clusterLights_.bind(4);
  }

  // This frame's packed lights and, unless brute force, their cluster tables.
  ClusteredLights assign(const FrameView& view, glm::ivec2 viewport) {
    ClusterConfig config = config_;
    // The index list may not outgrow what a buffer texture holds on this GL.
    if (config.maxIndices == 0 || config.maxIndices > maxTexels_) config.maxIndices = maxTexels_;
    ClusteredLights assigned =
        bruteForce_ ? packForBuffer(lights_, falloff_) : assigner(config).assign(lights_, view, viewport, falloff_);
    if (!bruteForce_ && assigned.overflowed && !warnedOverflow_) {
      warnedOverflow_ = true;
      logWarning(fmt::format("clustered renderer: the light index list needs more than {} entries; "
                             "looping over all {} lights for such frames instead (no light is dropped)",
                             config.maxIndices, lights_.size()));
    }
    return assigned;
  }

  void upload(const ClusteredLights& assigned, bool fallBack) {
    lightTexels_.upload(std::as_bytes(std::span(assigned.lights)));
    if (!bruteForce_ && !fallBack) {
      clusterRanges_.upload(std::as_bytes(std::span(assigned.clusters)));
      clusterLights_.upload(std::as_bytes(std::span(assigned.indices)));
    }
  }

  // The assigner keeps the grid's tile planes and cluster boxes while projection and viewport stay.
  ClusterAssigner& assigner(const ClusterConfig& config) {
    if (!assigner_ || assigner_->config().maxIndices != config.maxIndices) assigner_.emplace(config);
    return *assigner_;
  }

  static constexpr int kFallbackSet = 1;

  bool bruteForce_;
  ClusterConfig config_;
  std::size_t maxTexels_ = 0;
  std::vector<Light> lights_;
  std::optional<ClusterAssigner> assigner_;
  ClusteredLights assigned_;
  glm::mat4 view_{1};
  TextureBuffer lightTexels_{GL_RGBA32F};
  TextureBuffer clusterRanges_{GL_RG32UI};
  TextureBuffer clusterLights_{GL_R32UI};
  bool warnedOverflow_ = false;
};

}  // namespace

std::unique_ptr<Renderer> makeClusteredRenderer(const Scene& scene, const SceneAssets& assets, bool bruteForce,
                                                const ClusterConfig& config) {
  return std::make_unique<ClusteredRenderer>(scene, assets, bruteForce, config);
}

}  // namespace lightpack::gl
