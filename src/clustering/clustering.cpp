#include "lightpack/clustering.hpp"

#include "lightpack/error.hpp"

#include <fmt/format.h>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace lightpack {

float automaticRange(const Light& light, LightFalloff falloff) { return distanceWhereBelow(light, 1.0f / 1024, falloff); }

float distanceWhereBelow(const Light& light, float fraction, LightFalloff falloff) {
  const glm::vec3 radiance = light.color * light.intensity;
  const float brightest = std::max({radiance.x, radiance.y, radiance.z});
  if (brightest <= 0) return 0;
  if (falloff == LightFalloff::Gltf) {
    // brightest / max(d², 1e-4) = fraction (the unranged inverse square law).
    const double d2 = static_cast<double>(brightest) / fraction;
    return d2 <= kGltfMinDistanceSquared ? 0.0f : static_cast<float>(std::sqrt(d2));
  }
  // f(d) * brightest = fraction  <=>  A2 d² + A1 d + A0 = brightest / fraction  (f below the clamp).
  const double target = static_cast<double>(brightest) / fraction;
  const double a0 = light.attenuation.constant, a1 = light.attenuation.linear, a2 = light.attenuation.quadratic;
  if (a0 >= target) return 0;  // never brighter than 1/1024 anywhere
  double d = 0;
  if (a2 > 0) {
    d = (-a1 + std::sqrt(a1 * a1 + 4 * a2 * (target - a0))) / (2 * a2);
  } else if (a1 > 0) {
    d = (target - a0) / a1;
  } else {
    return std::numeric_limits<float>::infinity();
  }
  return static_cast<float>(d);
}

float cullingRange(const Light& light, LightFalloff falloff) {
  return light.range ? *light.range : automaticRange(light, falloff);
}

namespace {

bool isGlobal(const Light& light, LightFalloff falloff) {
  return light.type == LightType::Directional || std::isinf(cullingRange(light, falloff));
}

}  // namespace

// The lecture's falloff rebases f as an explicit range does; the glTF falloff, which has no clamp
// to keep, subtracts fr = f(r) instead, so that no light changes by more than 1/1024 (its range
// window would dim the whole light).
PackedLight packForClusters(const Light& light, int index, LightFalloff falloff) {
  if (!light.isPositional() || light.range) return pack(light, index, falloff);
  const float r = automaticRange(light, falloff);
  // A black or everywhere-dim light keeps no range (it contributes at most 1/1024, and is
  // never assigned); an infinite one stays unranged and global.
  if (!std::isfinite(r) || !(r > 0)) return pack(light, index, falloff);
  if (falloff == LightFalloff::Gltf) {
    PackedLight packed = pack(light, index, falloff);
    packed.attenuation.y = 1.0f / std::max(r * r, kGltfMinDistanceSquared);
    return packed;
  }
  Light ranged = light;
  if (attenuationAt(light.attenuation, r) < 1.0f) ranged.range = r;
  return pack(ranged, index, falloff);
}

std::vector<PackedLight> packForClusters(std::span<const Light> lights, LightFalloff falloff) {
  std::vector<PackedLight> packed;
  packed.reserve(lights.size());
  for (std::size_t i = 0; i < lights.size(); ++i) packed.push_back(packForClusters(lights[i], static_cast<int>(i), falloff));
  return packed;
}

namespace {

struct Sphere {
  glm::vec3 center;
  float radius;
};

// The smallest simple sphere around a spotlight's lit region (a cone of half-angle θ capped by
// the sphere of radius R): through the apex and the rim for θ < 45°, around the rim beyond.
Sphere boundingSphere(const Light& light, float range) {
  if (light.type != LightType::Spot) return {light.position, range};
  const glm::vec3 axis = glm::normalize(light.direction);
  const float theta = glm::radians(light.outerAngle);
  if (theta < glm::radians(45.0f)) {
    const float r = range / (2 * std::cos(theta));
    return {light.position + axis * r, r};
  }
  return {light.position + axis * (range * std::cos(theta)), range * std::sin(theta)};
}

struct Box {
  glm::vec3 lo, hi;
};

float distanceSquared(const Box& box, glm::vec3 p) {
  const glm::vec3 q = glm::clamp(p, box.lo, box.hi);
  return glm::dot(p - q, p - q);
}

// Bart Wronski's cone test ("Cull that cone!", 2017): can a sphere touch the cone of `apex`,
// unit `axis`, half-angle θ and length `range`?
bool sphereTouchesCone(glm::vec3 center, float radius, glm::vec3 apex, glm::vec3 axis, float theta, float range) {
  const glm::vec3 v = center - apex;
  const float lengthSq = glm::dot(v, v);
  const float along = glm::dot(v, axis);
  const float closest = std::cos(theta) * std::sqrt(std::max(0.0f, lengthSq - along * along)) - along * std::sin(theta);
  return !(closest > radius || along > radius + range || along < -radius);
}

}  // namespace

namespace {

struct Plane {
  glm::vec3 normal;  // pointing into the tile's frustum
  float offset;      // dot(normal, p) + offset >= 0 inside
  float signedDistance(glm::vec3 p) const { return glm::dot(normal, p) + offset; }
};

// The plane through three points a, b, c, oriented so that `inside` is on its positive side.
Plane planeThrough(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 inside) {
  glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
  Plane plane{n, -glm::dot(n, a)};
  if (plane.signedDistance(inside) < 0) plane = {-n, -plane.offset};
  return plane;
}

}  // namespace

// Tiles (corner rays and side planes) and cluster boxes for one projection and viewport.
struct detail::ClusterGeometry {
  // Scratch kept from frame to frame, so that assigning allocates nothing once warm.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;  // (cluster, light index)
  std::vector<std::uint32_t> cursor;                           // per cluster, while sorting
  std::vector<glm::vec2> bounds;                               // per tile, padded, when given

  struct Tile {
    glm::vec3 nearCorner[4], farCorner[4];  // corners 0..3: (x0,y0) (x1,y0) (x0,y1) (x1,y1)
    Plane sides[4];
  };
  glm::mat4 projection{0};
  glm::ivec2 viewport{0, 0};
  std::vector<Tile> tiles;
  std::vector<Box> boxes;  // by cluster index
  bool gridBoxes = false;  // boxes hold the grid's own slices (not a frame's depth bounds)

  const Tile& tile(const ClusterGrid& grid, int tx, int ty) const {
    return tiles[static_cast<std::size_t>(ty * grid.tiles.x + tx)];
  }

  // The grid geometry depends only on the projection and the viewport (the config is fixed):
  // it is rebuilt when one of them changes, not every frame.
  // Boxes between each tile's depth bounds are rebuilt every frame that has them.
  void update(const ClusterGrid& grid, float near, float far, const glm::mat4& proj, glm::ivec2 size) {
    if (refreshTiles(grid, proj, size)) gridBoxes = false;
    if (gridBoxes) return;
    boxes.resize(static_cast<std::size_t>(grid.clusterCount()));
    for (int ty = 0; ty < grid.tiles.y; ++ty) {
      for (int tx = 0; tx < grid.tiles.x; ++tx) buildTileBoxes(grid, tx, ty, near, far);
    }
    gridBoxes = true;
  }

  // Each tile's boxes between its own bounds (empty tiles keep stale boxes: nothing reads them).
  void updateBounded(const ClusterGrid& grid, const glm::mat4& proj, glm::ivec2 size, std::span<const glm::vec2> tileBounds) {
    refreshTiles(grid, proj, size);
    gridBoxes = false;
    boxes.resize(static_cast<std::size_t>(grid.clusterCount()));
    for (int ty = 0; ty < grid.tiles.y; ++ty) {
      for (int tx = 0; tx < grid.tiles.x; ++tx) {
        const glm::vec2 b = tileBounds[static_cast<std::size_t>(ty * grid.tiles.x + tx)];
        if (b.x <= b.y) buildTileBoxes(grid, tx, ty, b.x, b.y);
      }
    }
  }

  // The tiles for this projection and viewport; true when they had to be rebuilt.
  bool refreshTiles(const ClusterGrid& grid, const glm::mat4& proj, glm::ivec2 size) {
    if (projection == proj && viewport == size) return false;
    buildTiles(grid, glm::inverse(proj), size);
    projection = proj;
    viewport = size;
    return true;
  }

  // Each tile's corner rays in view space (unprojected at the near and far planes: this works
  // for perspective and orthographic cameras alike) and its four side planes.
  void buildTiles(const ClusterGrid& grid, const glm::mat4& inverseProjection, glm::ivec2 size) {
    auto unproject = [&](float ndcX, float ndcY, float ndcZ) {
      const glm::vec4 p = inverseProjection * glm::vec4(ndcX, ndcY, ndcZ, 1);
      return glm::vec3(p) / p.w;
    };
    tiles.assign(static_cast<std::size_t>(grid.tiles.x * grid.tiles.y), Tile{});
    for (int ty = 0; ty < grid.tiles.y; ++ty) {
      for (int tx = 0; tx < grid.tiles.x; ++tx) {
        Tile& t = tiles[static_cast<std::size_t>(ty * grid.tiles.x + tx)];
        for (int c = 0; c < 4; ++c) {
          const float px = float(std::min((tx + (c & 1)) * grid.tileSize, size.x));
          const float py = float(std::min((ty + (c >> 1)) * grid.tileSize, size.y));
          const float ndcX = px / float(size.x) * 2 - 1, ndcY = py / float(size.y) * 2 - 1;
          t.nearCorner[c] = unproject(ndcX, ndcY, -1);
          t.farCorner[c] = unproject(ndcX, ndcY, 1);
        }
        glm::vec3 centre(0);
        for (int c = 0; c < 4; ++c) centre += (t.nearCorner[c] + t.farCorner[c]) * 0.125f;
        const int edges[4][2] = {{0, 1}, {1, 3}, {3, 2}, {2, 0}};
        for (int e = 0; e < 4; ++e) {
          const int a = edges[e][0], b = edges[e][1];
          t.sides[e] = planeThrough(t.nearCorner[a], t.nearCorner[b], t.farCorner[a], centre);
        }
      }
    }
  }

  // The view-space box of each cluster of one tile: the tile's rays cut at the depths of its
  // exponential slices from `near` to `far`, padded a little so that a fragment on a boundary
  // still finds its lights.
  void buildTileBoxes(const ClusterGrid& grid, int tx, int ty, float near, float far) {
    float depths[2] = {near, 0};
    for (int k = 0; k < grid.slices; ++k) {
      depths[1] = near * std::pow(far / near, static_cast<float>(k + 1) / static_cast<float>(grid.slices));
      boxes[static_cast<std::size_t>(grid.clusterIndex(tx, ty, k))] = clusterBox(tile(grid, tx, ty), depths);
      depths[0] = depths[1];
    }
  }

  static Box clusterBox(const Tile& tile, const float (&depths)[2]) {
    Box box{glm::vec3(1e30f), glm::vec3(-1e30f)};
    for (const float depth : depths) {
      for (int c = 0; c < 4; ++c) {
        const glm::vec3 a = tile.nearCorner[c], b = tile.farCorner[c];
        const glm::vec3 p = a + (b - a) * ((depth + a.z) / (a.z - b.z));
        box.lo = glm::min(box.lo, p);
        box.hi = glm::max(box.hi, p);
      }
    }
    const glm::vec3 pad = 1e-4f * (glm::abs(box.lo) + glm::abs(box.hi)) + 1e-6f;
    return Box{box.lo - pad, box.hi + pad};
  }
};

ClusterAssigner::ClusterAssigner(ClusterConfig config) : config_(config), geometry_(std::make_unique<detail::ClusterGeometry>()) {}
ClusterAssigner::~ClusterAssigner() = default;
ClusterAssigner::ClusterAssigner(ClusterAssigner&&) noexcept = default;
ClusterAssigner& ClusterAssigner::operator=(ClusterAssigner&&) noexcept = default;

ClusterFrame assignLights(std::span<const Light> lights, const Camera& camera, glm::ivec2 viewport,
                             const ClusterConfig& config, LightFalloff falloff) {
  return ClusterAssigner(config).assign(lights, FrameView::of(camera, viewport), viewport, falloff);
}

namespace {

// (scale, bias) of slice = floor(log(depth) * scale + bias): `slices` exponential slices from
// `near` to `far`.
glm::vec2 sliceScaleBias(float near, float far, int slices) {
  const float logRatio = std::log(far / near);
  return {static_cast<float>(slices) / logRatio, -static_cast<float>(slices) * std::log(near) / logRatio};
}

// The grid's shape for a view and viewport: tiles of config.tileSize, exponential slices
// (config.slices over the view, or config.boundedSlices in each tile's bounds).
ClusterGrid makeGrid(const ClusterConfig& config, float near, float far, glm::ivec2 viewport, bool bounded) {
  ClusterGrid grid;
  grid.tileSize = config.tileSize;
  grid.tiles = tileCountFor(viewport, config.tileSize);
  grid.slices = bounded ? config.boundedSlices : config.slices;
  const glm::vec2 scaleBias = sliceScaleBias(near, far, grid.slices);
  grid.sliceScale = scaleBias.x;
  grid.sliceBias = scaleBias.y;
  return grid;
}

// A tile's measured bounds, padded by 0.1 % (a 24-bit depth buffer is off by about 1e-4 of the
// depth at the far plane) and kept inside [near, far]; (1, 0) for a tile with no geometry.
glm::vec2 paddedBounds(glm::vec2 bounds, float near, float far) {
  if (!(bounds.x <= bounds.y)) return {1, 0};
  const float lo = std::max(near, bounds.x * 0.999f);
  const float hi = std::max(lo * 1.001f, std::min(far, bounds.y * 1.001f));
  return {lo, hi};
}

// A light's candidate clusters: the slices and tiles its bounding sphere may touch.
struct Candidate {
  std::uint32_t light;  // input index
  int k0, k1, x0, x1, y0, y1;  // slices of the grid's own slicing, for deciding what is global
  float zLo, zHi;              // the view depths the light's sphere spans
  std::size_t clusterCount() const {
    return static_cast<std::size_t>(k1 - k0 + 1) * static_cast<std::size_t>(x1 - x0 + 1) *
           static_cast<std::size_t>(y1 - y0 + 1);
  }
};

struct Frame {
  float near, far;
  glm::mat4 view, projection;
  glm::ivec2 viewport;
  const ClusterGrid& grid;
  LightFalloff falloff;
};

// The tile rectangle of a view-space sphere: the projected corners of its view-space box cut at
// [zLo, zHi] (the part of a box in front of the camera projects inside its corners' hull).
// False when it is off screen.
bool tileRectangle(const Frame& f, glm::vec3 center, float radius, float zLo, float zHi, Candidate& c) {
  glm::vec2 lo(1e30f), hi(-1e30f);
  for (int corner = 0; corner < 8; ++corner) {
    const float cornerDepth = corner & 4 ? zHi : zLo;
    const glm::vec3 p{center.x + (corner & 1 ? radius : -radius), center.y + (corner & 2 ? radius : -radius),
                      -cornerDepth};
    const glm::vec4 clip = f.projection * glm::vec4(p, 1);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    lo = glm::min(lo, ndc);
    hi = glm::max(hi, ndc);
  }
  if (hi.x < -1 || lo.x > 1 || hi.y < -1 || lo.y > 1) return false;
  const glm::vec2 size(f.viewport);
  const float t = static_cast<float>(f.grid.tileSize);
  auto tileOf = [&](float ndc, float pixels, int tiles) {
    return std::clamp(int(std::floor((ndc * 0.5f + 0.5f) * pixels / t)), 0, tiles - 1);
  };
  c.x0 = tileOf(lo.x, size.x, f.grid.tiles.x);
  c.x1 = tileOf(hi.x, size.x, f.grid.tiles.x);
  c.y0 = tileOf(lo.y, size.y, f.grid.tiles.y);
  c.y1 = tileOf(hi.y, size.y, f.grid.tiles.y);
  return true;
}

// Each culled light's candidate clusters; lights that reach everywhere are marked in `global`.
std::vector<Candidate> findCandidates(std::span<const Light> lights, std::span<const std::uint8_t> leftOut,
                                      const Frame& f, std::vector<bool>& global) {
  std::vector<Candidate> candidates;
  global.assign(lights.size(), false);
  const auto clusterTotal = static_cast<std::size_t>(f.grid.clusterCount());
  for (std::size_t i = 0; i < lights.size(); ++i) {
    if (i < leftOut.size() && leftOut[i] != 0) continue;
    const Light& light = lights[i];
    global[i] = isGlobal(light, f.falloff);
    if (global[i]) continue;
    const float range = cullingRange(light, f.falloff);
    if (!(range > 0)) continue;  // black: adds nothing anywhere
    const Sphere world = boundingSphere(light, range);
    const glm::vec3 center = glm::vec3(f.view * glm::vec4(world.center, 1));
    const float depth = -center.z, near = f.near, far = f.far;
    if (depth + world.radius < near || depth - world.radius > far) continue;
    const float zLo = std::max(near, depth - world.radius), zHi = std::min(far, depth + world.radius);
    Candidate c{static_cast<std::uint32_t>(i), 0, 0, 0, 0, 0, 0, zLo, zHi};
    auto sliceOf = [&](float z) {
      return std::clamp(int(std::floor(std::log(z) * f.grid.sliceScale + f.grid.sliceBias)), 0, f.grid.slices - 1);
    };
    c.k0 = sliceOf(zLo);
    c.k1 = sliceOf(zHi);
    if (!tileRectangle(f, center, world.radius, zLo, zHi, c)) continue;
    // A light whose candidates are nearly every cluster is cheaper to evaluate everywhere than
    // to list everywhere: it joins the global lights. Nine tenths, not half: listed, a large
    // light still skips the pixels it misses (at 16 and 64 grid lights, half cost 11-14 % of
    // the frame; docs/clustered.md#assignment-cpu-every-frame).
    if (10 * c.clusterCount() > 9 * clusterTotal) {
      global[i] = true;
      continue;
    }
    candidates.push_back(c);
  }
  return candidates;
}

// The global lights' indices, in input order: the start of the index list.
void listGlobals(const std::vector<bool>& global, ClusterFrame& out) {
  for (std::size_t i = 0; i < global.size(); ++i) {
    if (global[i]) out.indices.push_back(static_cast<std::uint32_t>(i));
  }
  out.globalCount = static_cast<int>(out.indices.size());
}

using Pairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;  // (cluster, light index)

// Each candidate cluster must pass (1) the light's range sphere against the tile's four side
// planes, (2) the range sphere against the cluster's box, and (3) for a spot, its cone against
// the box's bounding sphere.
void collectPairs(const Light& light, std::uint32_t lightIndex, const Candidate& c, const Frame& f,
                  const detail::ClusterGeometry& geometry, std::span<const glm::vec2> tileSlices, Pairs& pairs) {
  const float range = cullingRange(light, f.falloff);
  const bool spot = light.type == LightType::Spot;
  const glm::vec3 lightCenter = glm::vec3(f.view * glm::vec4(light.position, 1));
  const glm::vec3 axis = spot ? glm::normalize(glm::mat3(f.view) * glm::normalize(light.direction)) : glm::vec3(0);
  const float theta = glm::radians(light.outerAngle);
  const float slack = 1e-4f * (std::abs(lightCenter.z) + range);  // the same padding as the boxes
  for (int ty = c.y0; ty <= c.y1; ++ty) {
    for (int tx = c.x0; tx <= c.x1; ++tx) {
      bool outside = false;
      for (const Plane& side : geometry.tile(f.grid, tx, ty).sides) {
        outside |= side.signedDistance(lightCenter) < -(range + slack);
      }
      if (outside) continue;
      // The tile's own slices the sphere spans; none for a tile with no geometry.
      const glm::vec2 slicing = tileSlices[static_cast<std::size_t>(ty * f.grid.tiles.x + tx)];
      if (slicing.x == 0) continue;
      const float lo = std::floor(std::log(c.zLo) * slicing.x + slicing.y);
      const float hi = std::floor(std::log(c.zHi) * slicing.x + slicing.y);
      if (hi < 0 || lo > static_cast<float>(f.grid.slices - 1)) continue;  // in front of or behind what it shows
      const int k0 = std::max(0, static_cast<int>(lo)), k1 = std::min(f.grid.slices - 1, static_cast<int>(hi));
      for (int k = k0; k <= k1; ++k) {
        const int cluster = f.grid.clusterIndex(tx, ty, k);
        const Box& box = geometry.boxes[static_cast<std::size_t>(cluster)];
        if (distanceSquared(box, lightCenter) > range * range) continue;
        if (spot) {
          const glm::vec3 boxCenter = (box.lo + box.hi) * 0.5f;
          if (!sphereTouchesCone(boxCenter, glm::length(box.hi - boxCenter), lightCenter, axis, theta, range)) continue;
        }
        pairs.emplace_back(static_cast<std::uint32_t>(cluster), lightIndex);
      }
    }
  }
}

// Counting sort of (cluster, light) pairs into the two tables, after the global lights' indices;
// within a cluster, lights stay in input order.
void buildTables(const Pairs& pairs, std::vector<std::uint32_t>& cursor, ClusterFrame& out) {
  const auto clusterCount = static_cast<std::size_t>(out.grid.clusterCount());
  out.clusters.assign(clusterCount * 2, 0);
  for (const auto& [cluster, light] : pairs) ++out.clusters[2 * cluster + 1];
  auto offset = static_cast<std::uint32_t>(out.globalCount);
  for (std::size_t c = 0; c < clusterCount; ++c) {
    out.clusters[2 * c] = offset;
    offset += out.clusters[2 * c + 1];
  }
  out.indices.resize(out.indices.size() + pairs.size());
  cursor.resize(clusterCount);
  for (std::size_t c = 0; c < clusterCount; ++c) cursor[c] = out.clusters[2 * c];
  for (const auto& [cluster, light] : pairs) out.indices[cursor[cluster]++] = light;
}

}  // namespace

ClusterFrame ClusterAssigner::assign(std::span<const Light> lights, const Camera& camera, glm::ivec2 viewport,
                                        LightFalloff falloff) {
  return assign(lights, FrameView::of(camera, viewport), viewport, falloff);
}

ClusterFrame ClusterAssigner::assign(std::span<const Light> lights, const FrameView& view, glm::ivec2 viewport,
                                     LightFalloff falloff) {
  ClusterFrame out;
  assign(lights, view, viewport, falloff, out);
  return out;
}

void ClusterAssigner::assign(std::span<const Light> lights, const FrameView& view, glm::ivec2 viewport,
                             LightFalloff falloff, ClusterFrame& out) {
  assign(lights, view, viewport, falloff, {}, out);
}

void ClusterAssigner::assign(std::span<const Light> lights, const FrameView& view, glm::ivec2 viewport,
                             LightFalloff falloff, std::span<const glm::vec2> tileDepthBounds, ClusterFrame& out,
                             std::span<const std::uint8_t> leftOut) {
  for (std::size_t i = 0; i < lights.size(); ++i) requireValid(lights[i], static_cast<int>(i), falloff);
  if (!leftOut.empty() && leftOut.size() != lights.size()) {
    throw Error(fmt::format("cluster assignment: {} left-out flags for {} lights", leftOut.size(), lights.size()));
  }
  const float near = view.nearPlane(), far = view.farPlane();
  const bool bounded = !tileDepthBounds.empty();
  const ClusterGrid grid = makeGrid(config_, near, far, viewport, bounded);
  const auto tileCount = static_cast<std::size_t>(grid.tiles.x * grid.tiles.y);
  if (bounded && tileDepthBounds.size() != tileCount) {
    throw Error(fmt::format("cluster assignment: {} tile depth bounds for a grid of {} x {} = {} tiles",
                            tileDepthBounds.size(), grid.tiles.x, grid.tiles.y, tileCount));
  }
  const Frame frame{near, far, view.view, view.projection, viewport, grid, falloff};
  out.tileSlices.assign(tileCount, glm::vec2(grid.sliceScale, grid.sliceBias));
  if (bounded) {
    std::vector<glm::vec2>& padded = geometry_->bounds;
    padded.resize(tileCount);
    for (std::size_t t = 0; t < tileCount; ++t) {
      padded[t] = paddedBounds(tileDepthBounds[t], near, far);
      out.tileSlices[t] = padded[t].x <= padded[t].y ? sliceScaleBias(padded[t].x, padded[t].y, grid.slices) : glm::vec2(0);
    }
    geometry_->updateBounded(grid, frame.projection, viewport, padded);
  } else {
    geometry_->update(grid, near, far, frame.projection, viewport);
  }

  std::vector<bool> global;
  const std::vector<Candidate> candidates = findCandidates(lights, leftOut, frame, global);
  out.grid = grid;
  out.overflowed = false;
  out.indices.clear();
  out.clusters.clear();
  listGlobals(global, out);

  Pairs& pairs = geometry_->pairs;
  pairs.clear();
  for (const Candidate& c : candidates) collectPairs(lights[c.light], c.light, c, frame, *geometry_, out.tileSlices, pairs);
  if (config_.maxIndices != 0 && pairs.size() + out.indices.size() > config_.maxIndices) {
    out.overflowed = true;
    out.indices.clear();
    return;
  }
  buildTables(pairs, geometry_->cursor, out);
}

}  // namespace lightpack
