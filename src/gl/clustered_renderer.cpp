// The clustered forward renderer (and its brute-force mode): lights in a buffer texture,
// assigned to clusters on the CPU every frame (docs/clustered.md).
#include "lightpack/error.hpp"
#include "lightpack/log.hpp"
#include "lightpack/gl/light_uniforms.hpp"
#include "renderer_base.hpp"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <chrono>
#include <vector>

namespace lightpack::gl {
namespace {

class ClusteredRenderer final : public RendererBase {
 public:
  ClusteredRenderer(const Scene& scene, const SceneAssets& assets, bool bruteForce, const ClusterConfig& config)
      : RendererBase(scene, assets),
        bruteForce_(bruteForce),
        falloff_(scene.lightFalloff),
        config_(config),
        program_(sources(bruteForce, false, falloff_)),
        countProgram_(sources(bruteForce, true, falloff_)) {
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
  static ProgramSources sources(bool bruteForce, bool counts, LightFalloff falloff) {
    std::vector<std::pair<std::string, std::string>> defines = falloffDefines(falloff);
    if (bruteForce) defines.emplace_back("LP_BRUTE_FORCE", "1");
    if (counts) defines.emplace_back("LP_COUNT_LIGHTS", "1");
    return {"forward.vert", "clustered.frag", defines, nullptr, !counts};
  }

  void drawFrame(const Camera& camera, glm::ivec2 viewport, bool counts) override {
    const auto start = std::chrono::steady_clock::now();
    const ClusteredLights assigned = assign(camera, viewport);
    const bool fallBack = !bruteForce_ && assigned.overflowed;
    upload(assigned, fallBack);
    stats_.assignMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    stats_.indexCount = assigned.indices.size();
    stats_.fellBack = fallBack;

    GeometryProgram& target = fallBack ? fallbackProgram(counts) : counts ? countProgram_ : program_;
    beginFrame(target, camera, viewport);
    Program& program = target.program;
    // Units 0 and 1 hold the scene's texture arrays; the light tables follow.
    program.setUniform("lp_lightTexels", 2);
    program.setUniform("lp_globalLightCount", assigned.globalCount);
    lightTexels_.bind(2);
    if (bruteForce_ || fallBack) {
      program.setUniform("lp_lightTotal", static_cast<int>(assigned.lights.size()));
    } else {
      program.setUniform("lp_clusterRanges", 3);
      program.setUniform("lp_clusterLights", 4);
      program.setUniform("lp_viewMatrix", camera.view());
      program.setUniform("lp_gridSize", glm::ivec3(assigned.grid.tiles, assigned.grid.slices));
      program.setUniform("lp_tileSize", assigned.grid.tileSize);
      program.setUniform("lp_sliceScaleBias", glm::vec2(assigned.grid.sliceScale, assigned.grid.sliceBias));
      clusterRanges_.bind(3);
      clusterLights_.bind(4);
    }
    geometry_.draw(target, 0);
    for (int unit : {4, 3, 2}) {
      glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
      glBindTexture(GL_TEXTURE_BUFFER, 0);
    }
    glActiveTexture(GL_TEXTURE0);
  }

  // This frame's packed lights and, unless brute force, their cluster tables.
  ClusteredLights assign(const Camera& camera, glm::ivec2 viewport) {
    ClusterConfig config = config_;
    // The index list may not outgrow what a buffer texture holds on this GL.
    if (config.maxIndices == 0 || config.maxIndices > maxTexels_) config.maxIndices = maxTexels_;
    ClusteredLights assigned =
        bruteForce_ ? packForBuffer(lights_, falloff_) : assignLights(lights_, camera, viewport, config, falloff_);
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

  // The brute-force programs, made the first time a frame overflows.
  GeometryProgram& fallbackProgram(bool counts) {
    std::optional<GeometryProgram>& p = counts ? fallbackCounts_ : fallback_;
    if (!p) p.emplace(sources(true, counts, falloff_));
    return *p;
  }

  bool bruteForce_;
  LightFalloff falloff_;
  ClusterConfig config_;
  std::size_t maxTexels_ = 0;
  std::vector<Light> lights_;
  GeometryProgram program_;
  GeometryProgram countProgram_;
  std::optional<GeometryProgram> fallback_, fallbackCounts_;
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
