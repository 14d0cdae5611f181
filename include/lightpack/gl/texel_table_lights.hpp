// The texel-table layout (docs/light-layouts.md#texel-tables, docs/clustered.md): thousands of
// lights from a LightTable in texel tables, and each frame's cluster tables, for any program that
// includes "lightpack/clustered_lights.glsl".
//
//   LightTable table;
//   gl::TexelTableLights texels;
//   gl::Program program({"my.vert", "my.frag", texels.defines(table.falloff()), &shaders});
//   // each frame:
//   texels.prepareFrame(table, view, viewport);   // the changed lights' texels, then the clusters
//   texels.bind(program, 0);                       // texture units 0..3 and the lp_ uniforms
//   program.updateUniforms();
//
// The reader keeps no lights: the GL tables are its only copy, and it remembers the table's
// version it last uploaded, so only the lights stamped later go up (64 bytes each). An unranged
// positional light is packed with the automatic range that clustering culls by
// (packForClusters, docs/lighting-model.md#ranges). gl::ClusteredLights bundles a table with one.
#pragma once

#include "lightpack/clustering.hpp"
#include "lightpack/frame_view.hpp"
#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/program.hpp"
#include "lightpack/light_table.hpp"

#include <glm/vec2.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace lightpack::gl {

struct TexelTableOptions {
  ClusterConfig clusters{};
  /// Every fragment loops over every light, no cluster tables (a reference for tests and
  /// benchmarks); defines() then adds LP_BRUTE_FORCE.
  bool bruteForce = false;
  /// Where the tables live (the program must be built with defines()).
  TexelLayout layout = nativeTexelLayout();
};

class TexelTableLights {
 public:
  /// Texture units bind() uses, from its first: the light texels, cluster ranges, light lists,
  /// and this frame's global lights (a copy, so that no fragment fetches an index for them).
  static constexpr int kTextureUnits = 4;

  /// Needs a current context (it reads the GL's limits, which bound the light count).
  explicit TexelTableLights(const TexelTableOptions& options = {});

  /// The most lights this GL's texel tables hold (TexelTable::maxTexels() / 4).
  std::size_t maxLights() const;
  /// Throws lightpack::Error when `lights` lights do not fit maxLights(), naming the limit.
  void checkRoom(std::size_t lights) const;

  /// Uploads the lights of `table` that changed since the last call (every light the first time
  /// or for another table), then assigns them to the clusters of this view (screen tiles of
  /// `viewport` pixels × depth slices between the projection's near and far planes; with
  /// `tileDepthBounds`, readTileDepthBounds() after a depth pre-pass, each tile between its own
  /// bounds: docs/clustered.md#depth-bounds) and uploads the tables. Excluded slots are left
  /// out. Throws lightpack::Error for a table holding a record slot (the lecture's slot API).
  void prepareFrame(const LightTable& table, const FrameView& view, glm::ivec2 viewport,
                    std::span<const glm::vec2> tileDepthBounds = {});
  /// The tiles' count for `viewport` (what tileDepthBounds must hold: x × y).
  glm::ivec2 tilesFor(glm::ivec2 viewport) const { return tileCountFor(viewport, options_.clusters.tileSize); }

  /// Binds the four texel tables to units firstTextureUnit … +3 and sets the lp_ uniforms of
  /// clustered_lights.glsl on `program` (deferred: program.updateUniforms() uploads them).
  void bind(Program& program, int firstTextureUnit) const;
  /// Unbinds them again (units firstTextureUnit … +3), e.g. before the units are used otherwise.
  void unbind(int firstTextureUnit) const;

  /// The `#define`s a program including "lightpack/clustered_lights.glsl" needs: the falloff's
  /// (LP_FALLOFF_GLTF), LP_BRUTE_FORCE for bruteForce, and the layout's.
  std::vector<std::pair<std::string, std::string>> defines(LightFalloff falloff) const;

  /// The last frame's tables (which lights each cluster lists).
  const ClusterFrame& frame() const { return frame_; }
  /// True when the last frame's index list outgrew ClusterConfig::maxIndices (or what a texel
  /// table holds): it was drawn as one cluster listing every light (nothing dropped).
  bool fellBack() const { return fellBack_; }
  /// Bytes of light texels the last prepareFrame() uploaded: 64 per changed light (all of the
  /// table when it had to grow, or when most lights changed).
  std::size_t lightBytesUploaded() const { return lastUploadBytes_; }
  const TexelTableOptions& options() const { return options_; }

 private:
  void uploadLights(const LightTable& table);
  void fallBackToOneCluster(int lightCount);
  void uploadTables(const LightTable& table);

  TexelTableOptions options_;
  std::size_t maxTexels_ = 0;
  std::uint64_t tableId_ = 0;         // the table last uploaded (0: none yet)
  std::uint64_t uploadedVersion_ = 0;  // and its version then
  std::size_t bufferLights_ = 0;      // lights the GL table has room for
  std::size_t lastUploadBytes_ = 0;
  int lightCount_ = 0;                // the table's slotCount() at the last prepareFrame
  std::vector<PackedLight> staging_;  // the records of one upload (reused)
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
/// the desktop; none otherwise). TexelTableLights::defines() includes them.
std::vector<std::pair<std::string, std::string>> texelLayoutDefines(TexelLayout layout);

/// Each tile's (nearest, farthest) view-space depth in the bound framebuffer's depth buffer, as
/// TexelTableLights::prepareFrame takes them, after a depth-only pass of what the frame draws.
/// Pixels still at the cleared depth 1 show nothing. `onlyOpaqueDrawn`: the pass left out
/// objects that do not write depth where they are seen (alpha-masked or blended); every tile then
/// reaches from the near plane to its farthest opaque depth (the far plane where a pixel shows
/// no opaque object), which still holds every fragment those objects shade.
std::vector<glm::vec2> readTileDepthBounds(const FrameView& view, glm::ivec2 viewport, int tileSize,
                                           bool onlyOpaqueDrawn);
/// The same for a multisample depth buffer, from `ranges`: per pixel (rows bottom first) RGBA
/// floats of window depth, R = the nearest sample, G = the farthest sample that is not the
/// cleared 1 (0 if none), B = 1 where a sample is still cleared (shaders/depth_range.frag).
std::vector<glm::vec2> tileDepthBoundsOfSamples(const FrameView& view, glm::ivec2 viewport, int tileSize,
                                                bool onlyOpaqueDrawn, std::span<const float> ranges);

}  // namespace lightpack::gl
