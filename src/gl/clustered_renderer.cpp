// The clustered forward renderer (and its brute-force mode): the scene's geometry drawn through
// gl::TexelTableLights and lightpack/clustered_lights.glsl, the same type and include a program
// with its own shaders uses (docs/clustered.md).
#include "lightpack/gl/texel_table_lights.hpp"
#include "renderer_base.hpp"

#include "lightpack/gl/gl_api.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <vector>

namespace lightpack::gl {

namespace {

// Depth bounds read the depth buffer back (glReadPixels of GL_DEPTH_COMPONENT), which WebGL 2
// does not allow: the web build slices every tile over the grid's whole depth instead.
#if defined(__EMSCRIPTEN__)
constexpr bool kCanReadDepth = false;
#else
constexpr bool kCanReadDepth = true;
#endif

// Fewer lights than this left to cull (not global) in the last frame: no depth pre-pass.
constexpr int kMinListedLights = 16;

class ClusteredRenderer final : public RendererBase {
 public:
  ClusteredRenderer(const Scene& scene, const SceneAssets& assets, bool bruteForce, const RendererOptions& options)
      : RendererBase(scene, assets, options), bruteForce_(bruteForce),
        depthBounds_(!bruteForce && options.clusters.depthBounds && kCanReadDepth), tileSize_(options.clusters.tileSize),
        texels_({options.clusters, bruteForce, options.texelLayout}) {
    ClusteredRenderer::setLights(scene.lights);
  }

  RendererKind kind() const override { return bruteForce_ ? RendererKind::BruteForce : RendererKind::Clustered; }

  void checkLights(std::span<const Light> lights) const override { texels_.checkRoom(lights.size()); }

 private:
  ProgramSources sources(Pass pass) const override {
    auto defines = passDefines(pass);  // the model's and the falloff's, then the texel tables' own
    for (auto& define : texels_.defines(falloff_)) {
      if (std::find(defines.begin(), defines.end(), define) == defines.end()) defines.push_back(std::move(define));
    }
    return {"forward.vert", "clustered.frag", defines, nullptr, pass != Pass::Counts};
  }

  void drawFrame(const FrameView& view, glm::ivec2 viewport, bool counts) override {
    using Clock = std::chrono::steady_clock;
    if (!counts) drawShadows(view);
    const auto start = Clock::now();
    // Bounds only shorten the clusters' lists; the pre-pass costs about what 300,000 pairs do
    // (2.3 ms at 1280x720 on llvmpipe), which fewer than 16 listed lights never paid back in the
    // grid sweep (docs/clustered.md#depth-bounds).
    const bool bounded = depthBounds_ && listedLastFrame_ >= kMinListedLights;
    const std::vector<glm::vec2> bounds = bounded ? measureDepthBounds(view, viewport) : std::vector<glm::vec2>{};
    const auto measured = Clock::now();
    texels_.prepareFrame(lights(), view, viewport, bounds);
    const ClusterFrame& frame = texels_.frame();
    const auto excluded = std::count(lights().exclusions().begin(), lights().exclusions().end(), std::uint8_t{1});
    listedLastFrame_ = texels_.fellBack() ? 0 : lights().size() - frame.globalCount - static_cast<int>(excluded);
    stats_.depthPassMs = std::chrono::duration<double, std::milli>(measured - start).count();
    stats_.assignMs = std::chrono::duration<double, std::milli>(Clock::now() - measured).count();
    stats_.indexCount = frame.indices.size();
    stats_.fellBack = texels_.fellBack();
    drawScene(view, viewport, counts);
    texels_.unbind(texture_units::kFirstLight);
  }

  void prepare(GeometryProgram& target, Pass) override { texels_.bind(target.program, texture_units::kFirstLight); }

  // A depth-only pass of the opaque objects into the bound framebuffer, read back as each
  // tile's depth bounds (docs/clustered.md#depth-bounds); the colour pass clears it again.
  std::vector<glm::vec2> measureDepthBounds(const FrameView& view, glm::ivec2 viewport) {
    if (!depthProgram_) {
      depthProgram_.emplace(ProgramSources{"forward.vert", "depth.frag", {}, nullptr, false});
      depthWorld_ = depthProgram_->slot("worldMatrix");
      depthViewProj_ = depthProgram_->slot("viewProjMatrix");
    }
    glViewport(0, 0, viewport.x, viewport.y);
    glClear(GL_DEPTH_BUFFER_BIT);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    depthProgram_->setUniform(depthViewProj_, view.projection * view.view);
    const bool leftOut = geometry_.drawOpaqueDepth(*depthProgram_, depthWorld_);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    GLint samples = 0;
    glGetIntegerv(GL_SAMPLES, &samples);
    if (samples <= 1) return readTileDepthBounds(view, viewport, tileSize_, leftOut);
    return readSampleDepthBounds(view, viewport, samples, leftOut);
  }

  // The bounds over every sample of a multisample depth texture (glReadPixels cannot read one):
  // shaders/depth_range.frag's per-pixel range into a float target, read back. A depth
  // renderbuffer cannot be sampled: no bounds then (every tile spans the grid's whole depth).
  std::vector<glm::vec2> readSampleDepthBounds(const FrameView& view, glm::ivec2 viewport, int samples, bool leftOut) {
    GLint bound = 0, type = 0, depth = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
    if (bound == 0) return {};  // a multisample window: its depth is no texture (and has no GL_DEPTH_ATTACHMENT)
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (type != GL_TEXTURE) return {};
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &depth);
    if (!rangeProgram_) rangeProgram_.emplace(ProgramSources{"present.vert", "depth_range.frag", {}, nullptr, true});
    if (!rangeTarget_ || rangeTarget_->size() != viewport) rangeTarget_.emplace(viewport);
    rangeTarget_->bind();
    glDisable(GL_DEPTH_TEST);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, static_cast<GLuint>(depth));
    rangeProgram_->setUniform("depth", 0);
    rangeProgram_->setUniform("samples", samples);
    rangeProgram_->updateUniforms();
    emptyVertices_.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glUseProgram(0);
    rangeTarget_->readRgba(ranges_);
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(bound));
    glViewport(0, 0, viewport.x, viewport.y);
    return tileDepthBoundsOfSamples(view, viewport, tileSize_, leftOut, ranges_);
  }

  bool bruteForce_;
  bool depthBounds_;
  int tileSize_;
  int listedLastFrame_ = kMinListedLights;  // lights not global in the last frame
  TexelTableLights texels_;
  std::optional<Program> depthProgram_;
  UniformSlot depthWorld_, depthViewProj_;
  std::optional<Program> rangeProgram_;   // multisample depth bounds, made when first needed
  std::optional<Framebuffer> rangeTarget_;
  VertexArray emptyVertices_;
  std::vector<float> ranges_;
};

}  // namespace

std::unique_ptr<Renderer> makeClusteredRenderer(const Scene& scene, const SceneAssets& assets, bool bruteForce,
                                                const RendererOptions& options) {
  return std::make_unique<ClusteredRenderer>(scene, assets, bruteForce, options);
}

}  // namespace lightpack::gl
