// Renderers: what draws a scene. All share the scene's geometry and the lighting GLSL.
//  - forward:    the lecture's uniform arrays, every light for every fragment
//                (at most MAX_LIGHTS lights, within the fragment uniform budget);
//  - clustered:  lights in texel tables (buffer textures; rows of a 2D texture in the web
//                build), assigned to screen tiles × depth slices on the CPU each frame; a
//                fragment loops over its cluster's lights (docs/clustered.md);
//  - bruteforce: the texel tables, every fragment over every light (tests and benchmarks).
// This header is the interface; the implementations are private to the library.
#pragma once

#include "lightpack/clustering.hpp"
#include "lightpack/frame_view.hpp"
#include "lightpack/image_io.hpp"
#include "lightpack/scene.hpp"
#include "lightpack/scene_assets.hpp"
#include "lightpack/shadows.hpp"
#include "lightpack/tone_mapping.hpp"
#include "lightpack/gl/texel_layout.hpp"

#include <glm/vec2.hpp>

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>

namespace lightpack::gl {

class EnvironmentMaps;

enum class RendererKind { Forward, Clustered, BruteForce };

/// Every renderer's name, in RendererKind order: "forward", "clustered", "bruteforce".
inline constexpr std::array<const char*, 3> kRendererNames = {"forward", "clustered", "bruteforce"};

/// A name of kRendererNames, or "auto": forward while the lights fit kDefaultMaxLights,
/// clustered above. Throws lightpack::Error for anything else.
RendererKind rendererKindFor(const std::string& name, std::size_t lightCount);
const char* toString(RendererKind kind);

/// What the last frame did, for benchmarks and the log.
struct FrameStats {
  double assignMs = 0;          ///< CPU light assignment and upload (clustered)
  double depthPassMs = 0;       ///< the depth pre-pass and its readback (clustered with depth bounds)
  double shadowPassMs = 0;      ///< planning and issuing the shadow maps' passes; with
                                ///< RendererOptions::finishShadowPasses, until the GPU has drawn them
  std::size_t indexCount = 0;   ///< light index list entries (clustered)
  bool fellBack = false;        ///< the index list overflowed: every fragment looped over every light
  /// Compiling and linking the scene's programs, summed over the renderer's life (they are made
  /// on the first frame that needs each, and again when the materials' features change).
  double programBuildMs = 0;
};

/// An 8-bit picture's mapping from the shader's linear values (docs/lighting-model.md#exposure-and-tone-mapping).
struct DisplayMapping {
  float exposureEV = 0;
  ToneMapper mapper = ToneMapper::None;
};

/// How Renderer::render samples a picture (docs/anti-aliasing.md).
struct Sampling {
  int samples = 1;  ///< MSAA samples per pixel: 1 (none) or one of gl::supportedSampleCounts()
  /// For 8-bit output: each sample is exposed, tone-mapped and clamped to [0, 1] before a pixel's
  /// samples are averaged, and the image holds those display-linear values (the PNG writer
  /// sRGB-encodes them). nullopt: the shader's linear values, the samples' plain average (EXR, PFM).
  std::optional<DisplayMapping> display;
};

class Renderer {
 public:
  virtual ~Renderer() = default;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  virtual RendererKind kind() const = 0;
  /// Replaces the lights (validated; throws lightpack::Error naming the light or the limit).
  virtual void setLights(std::span<const Light> lights) = 0;
  virtual void setAmbient(glm::vec3 ambient) = 0;
  /// Lights the scene with an environment (docs/environment.md): `maps` prefiltered from a
  /// panorama (nullptr: none), scaled by `intensity` and turned by `rotationDegrees` about +Y,
  /// and shown behind it as `background` says. It adds to the constant ambient light; the maps
  /// may be shared by any number of renderers. With no maps, Background::None still makes the
  /// background transparent (alpha 0 where nothing is drawn; the colour is then premultiplied by
  /// alpha, as blending over it makes it); any other background is then opaque black.
  virtual void setEnvironment(std::shared_ptr<const EnvironmentMaps> maps, float intensity = 1, float rotationDegrees = 0,
                              Background background = Background::Blurred) = 0;
  /// Replaces the factors of the scene's materials (by name); their textures stay as loaded.
  virtual void setMaterials(const std::map<std::string, SceneMaterial>& materials) = 0;

  /// Draws into the bound framebuffer's `viewport` (clears colour and depth first).
  void draw(const Camera& camera, glm::ivec2 viewport) { draw(FrameView::of(camera, viewport), viewport); }
  virtual void draw(const FrameView& view, glm::ivec2 viewport) = 0;
  /// The light-count debug view into the bound framebuffer: R = lights evaluated per pixel,
  /// G = lights whose contribution there is not zero.
  void drawLightCounts(const Camera& camera, glm::ivec2 viewport) { drawLightCounts(FrameView::of(camera, viewport), viewport); }
  virtual void drawLightCounts(const FrameView& view, glm::ivec2 viewport) = 0;

  /// Renders offscreen into RGBA32F targets: the linear values the shader computed, or with
  /// `sampling.display` the exposed and tone-mapped ones; with `sampling.samples` > 1 each pixel
  /// is the average of that many samples (throws lightpack::Error for a count this GL does not
  /// offer, naming those it does). Images larger than a tile (kMaxTileSide, or this GL's
  /// framebuffer limit) are drawn tile by tile, each through its part of the camera's frustum,
  /// and stitched: the same picture.
  Image render(const Camera& camera, glm::ivec2 size, const Sampling& sampling = {});
  Image renderLightCounts(const Camera& camera, glm::ivec2 size);
  /// The light-count view as a heat map (linear RGB; shaders/lightpack/heat_map.glsl's ramp):
  /// black for 0 lights, red for `maxCount` or more; `maxCount` 0: the image's largest count.
  /// `largest`, when given, receives the largest count.
  Image renderHeatMap(const Camera& camera, glm::ivec2 size, float maxCount = 0, float* largest = nullptr);

  virtual const FrameStats& stats() const = 0;
  /// The last frame's shadow maps (docs/shadows.md); nullptr while no light casts a shadow.
  virtual const ShadowPlan* shadowPlan() const = 0;
  /// The last frame's shadow map layers as images (side² pixels, grey = depth, 1 white = far),
  /// in the plan's layer order; empty while no light casts a shadow. Waits for the GPU.
  virtual std::vector<Image> shadowMapLayers() const = 0;

 protected:
  Renderer() = default;
};

/// The largest side of one offscreen tile (GL allows more on some drivers; llvmpipe's RGBA32F
/// framebuffers above about 11,000² are incomplete, so lightpack never asks for one).
inline constexpr int kMaxTileSide = 4096;
/// The same with several samples per pixel: a 4-sample RGBA32F + depth tile of 2048² is 320 MiB.
inline constexpr int kMaxMultisampleTileSide = 2048;

/// How the shader's per-light loop body is compiled: the lecture's branchless form, or one that
/// skips the shading of a light that adds nothing (k = 0, or N·L ≤ 0). Same picture, bit for bit
/// (tests/gl/clustered_gl_test.cpp); early-out is the default because it is faster or even
/// everywhere it was measured (docs/lighting-model.md#the-per-light-loop).
enum class LightLoop { Branchless, EarlyOut };

/// The scene programs a batch of renderers share (RendererOptions::programs): a renderer whose
/// passes compile the same sources and defines as an earlier one's reuses those programs instead
/// of compiling and linking them again (on llvmpipe also the code it makes at a program's first
/// draw). Give it to renderers of one context; destroy it before that context.
class ProgramCache {
 public:
  ProgramCache();
  ~ProgramCache();
  ProgramCache(const ProgramCache&) = delete;
  ProgramCache& operator=(const ProgramCache&) = delete;
  /// Programs held.
  std::size_t size() const;

  struct Entries;  ///< (the renderers' own)
  Entries& entries() { return *entries_; }

 private:
  std::unique_ptr<Entries> entries_;
};

struct RendererOptions {
  int maxLights = 0;        ///< forward: MAX_LIGHTS; 0 = max(kDefaultMaxLights, the scene's lights)
  ClusterConfig clusters;   ///< clustered
  LightLoop loop = LightLoop::EarlyOut;
  /// Waits (glFinish) after the shadow maps' passes, so that FrameStats::shadowPassMs is the time
  /// they take to draw (benchmarks; it costs the overlap of those passes with the rest).
  bool finishShadowPasses = false;
  /// clustered and bruteforce: where the light tables live (benchmarks compare the two).
  TexelLayout texelLayout = nativeTexelLayout();
  /// Set: the renderer's programs come from (and go to) this cache, shared with the other
  /// renderers given it. Unset: the renderer compiles its own.
  std::shared_ptr<ProgramCache> programs;
};

/// Makes a renderer for `scene` (needs a current context for its whole life).
std::unique_ptr<Renderer> makeRenderer(RendererKind kind, const Scene& scene, const SceneAssets& assets,
                                       const RendererOptions& options = {});

}  // namespace lightpack::gl
