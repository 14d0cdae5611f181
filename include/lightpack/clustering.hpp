// Clustered light assignment on the CPU: the scalable layout (docs/light-layouts.md, docs/clustered.md).
//
// The view frustum is cut into screen tiles × exponential depth slices ("clusters"). Each light
// gets a bounding volume (a sphere for point lights, a cone for spotlights) from its range; every
// cluster it may touch lists it. A fragment then loops only over its cluster's list, plus the
// "global" lights that reach everywhere (directional lights, and positional lights whose
// attenuation never falls to 1/1024).
//
// Unranged positional lights get an automatic range (docs/lighting-model.md): the distance where
// f(d) * max(colour) = 1/1024, rebased like a ranged light, so the picture moves by at most
// 1/1024 per light compared with the forward path.
#pragma once

#include "lightpack/frame_view.hpp"
#include "lightpack/light.hpp"
#include "lightpack/packing.hpp"
#include "lightpack/scene.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

namespace lightpack {

/// Where the unranged attenuation times the brightest channel of colour × intensity falls to
/// `fraction` (e.g. 1/256); +infinity when it never does, 0 when it never reaches it.
float distanceWhereBelow(const Light& light, float fraction, LightFalloff falloff = LightFalloff::ConstantLinearQuadratic);

/// Where the unranged attenuation, times the brightest colour channel, falls to 1/1024.
/// +infinity when it never does (no linear or quadratic term): such a light is global.
/// 0 for a black light (it adds nothing anywhere).
float automaticRange(const Light& light, LightFalloff falloff = LightFalloff::ConstantLinearQuadratic);

/// The range the clustered path culls with: the light's own range, else automaticRange().
float cullingRange(const Light& light, LightFalloff falloff = LightFalloff::ConstantLinearQuadratic);

struct ClusterConfig {
  int tileSize = 32;  ///< pixels on a side of a screen tile
  int slices = 128;   ///< exponential depth slices between near and far (see docs/clustered.md)
  /// Exponential depth slices per tile between that tile's own depth bounds, when the assigner
  /// is given them (docs/clustered.md#depth-bounds).
  int boundedSlices = 16;
  /// Whether the built-in clustered renderer measures each tile's depth bounds (a depth-only
  /// pre-pass read back to the CPU) and clusters between them.
  bool depthBounds = true;
  /// Largest light index list; 0 = no limit beyond memory. When a frame needs more, the renderer
  /// falls back to looping over every light (and says so once).
  std::size_t maxIndices = 0;
};

/// Tiles of `tileSize` pixels across and up `viewport` (the last ones may be partial).
inline glm::ivec2 tileCountFor(glm::ivec2 viewport, int tileSize) { return (viewport + tileSize - 1) / tileSize; }

/// The grid's shape, as the shader needs it.
struct ClusterGrid {
  glm::ivec2 tiles{1, 1};
  int slices = 1;
  int tileSize = 32;
  /// slice = floor(log(viewDepth) * sliceScale + sliceBias), clamped to [0, slices), for tiles
  /// without depth bounds (ClusterFrame::tileSlices holds each tile's own pair).
  float sliceScale = 1;
  float sliceBias = 0;
  int clusterCount() const { return tiles.x * tiles.y * slices; }
  /// tile x fastest, then tile y (from the bottom row of pixels), then slice.
  int clusterIndex(int tx, int ty, int slice) const { return (slice * tiles.y + ty) * tiles.x + tx; }
};

/// One frame's cluster tables: which lights each cluster lists. Lights are named by their index
/// in the span given to the assigner; the light texel table itself (packForClusters of each light, in
/// that order) does not depend on the view, so it changes only where lights change.
struct ClusterFrame {
  /// indices[0, globalCount) are the global lights (every fragment visits them).
  int globalCount = 0;
  ClusterGrid grid;
  /// Two per cluster: offset into `indices` (after the global lights), count.
  std::vector<std::uint32_t> clusters;
  /// Light indices: the global lights, then each cluster's list, in input order within each.
  std::vector<std::uint32_t> indices;
  /// Per tile (x fastest, from the bottom row): the (scale, bias) of slice = floor(log(viewDepth)
  /// * scale + bias). Every tile has the grid's pair unless the assigner had depth bounds; a tile
  /// with no geometry has (0, 0) and lists no light.
  std::vector<glm::vec2> tileSlices;
  /// True when the index list would exceed ClusterConfig::maxIndices: `clusters` and `indices`
  /// are then empty and every fragment must loop over every light.
  bool overflowed = false;
};

/// `light` as the clustered path packs it (the uniform arrays' encoding): an unranged
/// positional light is cut where it falls below 1/1024 (docs/lighting-model.md#ranges).
PackedLight packForClusters(const Light& light, int lightIndex = 0, LightFalloff falloff = LightFalloff::ConstantLinearQuadratic);

/// packForClusters() of every light, in order.
std::vector<PackedLight> packForClusters(std::span<const Light> lights, LightFalloff falloff = LightFalloff::ConstantLinearQuadratic);

namespace detail {
struct ClusterGeometry;  // tile planes and cluster boxes (src/clustering/clustering.cpp)
}

/// Assigns lights to clusters frame after frame, keeping the grid's geometry (tile planes and
/// cluster boxes) while the projection and viewport stay the same.
class ClusterAssigner {
 public:
  explicit ClusterAssigner(ClusterConfig config = {});
  ~ClusterAssigner();
  ClusterAssigner(ClusterAssigner&&) noexcept;
  ClusterAssigner& operator=(ClusterAssigner&&) noexcept;

  /// Packs and assigns `lights` to the clusters of `camera` at `viewport` pixels.
  /// Throws lightpack::Error (naming the light) for an invalid light.
  ClusterFrame assign(std::span<const Light> lights, const Camera& camera, glm::ivec2 viewport,
                         LightFalloff falloff = LightFalloff::ConstantLinearQuadratic);
  /// The same for any view and projection (a tile of a larger image, a program's own camera);
  /// the depth slices span the projection's near and far planes.
  ClusterFrame assign(std::span<const Light> lights, const FrameView& view, glm::ivec2 viewport,
                         LightFalloff falloff = LightFalloff::ConstantLinearQuadratic);
  /// The same into `out`, reusing its memory (and the assigner's scratch): once warm, a frame
  /// allocates nothing.
  void assign(std::span<const Light> lights, const FrameView& view, glm::ivec2 viewport, LightFalloff falloff,
              ClusterFrame& out);
  /// The same with each tile's depth bounds: (nearest, farthest) view-space depth of what the
  /// tile's pixels may shade, one per tile of the grid (x fastest, from the bottom row); a tile
  /// whose nearest is beyond its farthest shades nothing. Each tile is then cut into
  /// ClusterConfig::boundedSlices exponential slices between its own bounds (padded by 0.1 %).
  /// Throws lightpack::Error when the count is not the grid's tile count. `leftOut` (empty, or one
  /// byte per light): a light whose byte is not 0 is listed nowhere (LightTable::exclusions(), the
  /// lights another loop draws).
  void assign(std::span<const Light> lights, const FrameView& view, glm::ivec2 viewport, LightFalloff falloff,
              std::span<const glm::vec2> tileDepthBounds, ClusterFrame& out,
              std::span<const std::uint8_t> leftOut = {});
  const ClusterConfig& config() const { return config_; }

 private:
  ClusterConfig config_;
  std::unique_ptr<detail::ClusterGeometry> geometry_;
};

/// One-off assignment (no cached geometry).
ClusterFrame assignLights(std::span<const Light> lights, const Camera& camera, glm::ivec2 viewport,
                             const ClusterConfig& config = {}, LightFalloff falloff = LightFalloff::ConstantLinearQuadratic);

}  // namespace lightpack
