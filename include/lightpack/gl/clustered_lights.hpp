// Thousands of lights in your own renderer: the clustered path's light buffer and cluster tables
// as one GL type, for any Program that includes "lightpack/clustered_lights.glsl"
// (docs/clustered.md). No Scene, no Renderer: your meshes, your materials, your shaders.
//
//   gl::ClusteredLights lights;
//   LightHandle h = lights.add(Light::point({0, 1, 0}).withRange(4));  // as a LightManager
//   Program program({"my.vert", "my.frag", lights.defines(), &shaders});
//   // each frame:
//   lights.update(h, moved);                          // only this light's 64 bytes go up
//   lights.prepareFrame(view, projection, viewport);  // assign to clusters, upload what changed
//   lights.bind(program, 0);                          // texture units 0..3 and the lp_ uniforms
//   program.updateUniforms();
//   draw…
//
// The built-in clustered renderer draws through this type and this include: there is one path.
#pragma once

#include "lightpack/clustering.hpp"
#include "lightpack/frame_view.hpp"
#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/program.hpp"
#include "lightpack/light.hpp"
#include "lightpack/light_manager.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace lightpack::gl {

struct ClusteredLightsOptions {
  LightFalloff falloff = LightFalloff::Lecture;  ///< the program must be built with defines()
  ClusterConfig clusters{};
  /// Every fragment loops over every light, no tables (a reference for tests and benchmarks);
  /// defines() then adds LP_BRUTE_FORCE.
  bool bruteForce = false;
  /// Where the tables live (the program must be built with defines()).
  TexelLayout layout = nativeTexelLayout();
};

class ClusteredLights {
 public:
  /// Texture units bind() uses, from its first: the light texels, cluster ranges, light lists,
  /// and this frame's global lights (a copy, so that no fragment fetches an index for them).
  static constexpr int kTextureUnits = 4;

  /// Needs a current context (it reads GL_MAX_TEXTURE_SIZE, which bounds the light count: TexelTable::maxTexels() / 4).
  explicit ClusteredLights(const ClusteredLightsOptions& options = {});

  // --- The lights, with LightManager's handles ------------------------------------------------
  /// Validates `light` (lightpack::Error names it: "light 17: …") and puts it in the lowest free
  /// slot. Throws when this GL's texel tables cannot hold another light.
  LightHandle add(const Light& light);
  /// Replaces the light behind `handle`: its 64 bytes are uploaded by the next prepareFrame().
  void update(LightHandle handle, const Light& light);
  void remove(LightHandle handle);
  bool contains(LightHandle handle) const;
  const Light& get(LightHandle handle) const;
  /// Lights held.
  int size() const { return occupied_; }
  /// Replaces every light: light i goes to slot i; handles from add() become stale. Only the
  /// slots whose packed values changed are uploaded.
  void setLights(std::span<const Light> lights);

  // --- Once a frame -----------------------------------------------------------------------------
  /// Assigns the lights to the clusters of this view (screen tiles of `viewport` pixels ×
  /// depth slices between the projection's near and far planes) and uploads what changed: the
  /// changed lights' texels, and the tables. Call it before drawing, after the last light edit.
  void prepareFrame(const FrameView& view, glm::ivec2 viewport);
  /// The same with each tile's depth bounds (readTileDepthBounds() after a depth pre-pass):
  /// each tile is sliced between its own bounds, and lights reach only the clusters near what
  /// the tile shows (docs/clustered.md#depth-bounds). Empty: the grid's slices.
  void prepareFrame(const FrameView& view, glm::ivec2 viewport, std::span<const glm::vec2> tileDepthBounds);
  /// The tiles' count for `viewport` (what tileDepthBounds must hold: x × y).
  glm::ivec2 tilesFor(glm::ivec2 viewport) const { return tileCountFor(viewport, options_.clusters.tileSize); }
  void prepareFrame(const glm::mat4& view, const glm::mat4& projection, glm::ivec2 viewport);

  /// Binds the four texel tables (2D textures) to units firstTextureUnit … +3 and sets the lp_ uniforms
  /// of clustered_lights.glsl on `program` (deferred: program.updateUniforms() uploads them).
  void bind(Program& program, int firstTextureUnit) const;
  /// Unbinds them again (units firstTextureUnit … +3), e.g. before the units are used otherwise.
  void unbind(int firstTextureUnit) const;

  /// The `#define`s a program including "lightpack/clustered_lights.glsl" needs: the falloff
  /// (LP_FALLOFF_GLTF) and, for bruteForce, LP_BRUTE_FORCE.
  std::vector<std::pair<std::string, std::string>> defines() const;

  /// The last frame's tables (which lights each cluster lists).
  const ClusterFrame& frame() const { return frame_; }
  /// True when the last frame's index list outgrew ClusterConfig::maxIndices (or what a buffer
  /// texture holds): it was drawn as one cluster listing every light (nothing dropped).
  bool fellBack() const { return fellBack_; }
  LightFalloff falloff() const { return options_.falloff; }
  /// Bytes of light texels the last prepareFrame() uploaded: 64 per changed light (all of the
  /// buffer when it had to grow).
  std::size_t lightBytesUploaded() const { return lastUploadBytes_; }

 private:
  struct Slot {
    bool used = false;
    std::uint32_t generation = 0;
  };

  int requireHandle(LightHandle handle, const char* call) const;
  void checkRoom(std::size_t lights) const;
  void store(int slot, const Light& light);
  void uploadLights();
  void fallBackToOneCluster(int lightCount);
  void uploadTables();
  int lightCount() const;

  ClusteredLightsOptions options_;
  std::size_t maxTexels_ = 0;
  std::vector<Slot> slots_;
  std::vector<Light> lights_;           // slot order; a free slot holds a black light
  std::vector<PackedLight> packed_;     // packForClusters(lights_[i])
  std::vector<std::uint32_t> dirty_;    // slots changed since the last upload
  std::vector<bool> isDirty_;
  std::size_t bufferLights_ = 0;        // lights the GL buffer has room for
  std::size_t lastUploadBytes_ = 0;
  int occupied_ = 0;
  std::optional<ClusterAssigner> assigner_;
  ClusterFrame frame_;
  std::vector<std::uint32_t> rangesAndSlices_;  // what lp_clusterRanges holds (reused each frame)
  glm::mat4 viewMatrix_{1};
  bool fellBack_ = false;
  bool warnedOverflow_ = false;
  TexelTable lightTexels_;
  TexelTable clusterRanges_;
  TexelTable clusterLights_;
  TexelTable globalTexels_;
};

/// The defines a program needs to read texel tables of `layout` (LP_TEXEL_TABLES_2D for Rows2D on
/// the desktop; none otherwise). ClusteredLights::defines() includes them.
std::vector<std::pair<std::string, std::string>> texelLayoutDefines(TexelLayout layout);

/// Each tile's (nearest, farthest) view-space depth in the bound framebuffer's depth buffer, as
/// ClusteredLights::prepareFrame takes them, after a depth-only pass of what the frame draws.
/// Pixels still at the cleared depth 1 show nothing. `onlyOpaqueDrawn`: the pass left out
/// objects that do not write depth where they are seen (alpha-masked or blended); every tile then
/// reaches from the near plane to its farthest opaque depth (the far plane where a pixel shows
/// no opaque object), which still holds every fragment those objects shade.
std::vector<glm::vec2> readTileDepthBounds(const FrameView& view, glm::ivec2 viewport, int tileSize,
                                           bool onlyOpaqueDrawn);

}  // namespace lightpack::gl
