#include "lightpack/gl/texel_table_lights.hpp"

#include "lightpack/error.hpp"
#include "lightpack/gl/shader_library.hpp"
#include "lightpack/gl/uniform_array_lights.hpp"
#include "lightpack/log.hpp"

#include "lightpack/gl/gl_api.hpp"
#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <numeric>

namespace lightpack::gl {

namespace {

constexpr std::size_t kTexelsPerLight = sizeof(PackedLight) / sizeof(glm::vec4);

// A float's bits, as the shader's uintBitsToFloat reads them (std::bit_cast is missing from the
// web build's libc++).
std::uint32_t floatBits(float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

// What the texel tables hold for `slot`: dark where it is free or excluded (another loop draws
// it), else the light with the range clustering culls by.
PackedLight texelsOf(const LightTable& table, int slot) {
  if (!table.isTaken(slot) || table.excluded(slot)) return kDarkLight;
  return packForClusters(table.lights()[static_cast<std::size_t>(slot)], slot, table.falloff());
}

}  // namespace

TexelTableLights::TexelTableLights(const TexelTableOptions& options)
    : options_(options), maxTexels_(TexelTable::maxTexels(options.layout)), lightTexels_(GL_RGBA32F, options.layout),
      clusterRanges_(GL_RG32UI, options.layout), clusterLights_(GL_R32UI, options.layout),
      globalTexels_(GL_RGBA32F, options.layout) {}

std::size_t TexelTableLights::maxLights() const { return maxTexels_ / kTexelsPerLight; }

void TexelTableLights::checkRoom(std::size_t lights) const {
  if (lights > maxLights()) {
    throw Error(fmt::format("{} lights need {} texels, but this GL's texel tables hold {} "
                            "({} a row × GL_MAX_TEXTURE_SIZE rows)", lights, lights * kTexelsPerLight, maxTexels_,
                            kTexelTableWidth));
  }
}

// The changed slots' texels (stamped after the last upload), run by run of adjacent slots. The
// whole table when it must grow, for another table, or when most lights changed: then one
// upload that gives the texture new storage instead of waiting for the last frame's draws to
// finish reading the old (a sub-upload must wait).
void TexelTableLights::uploadLights(const LightTable& table) {
  const auto slots = static_cast<std::size_t>(table.slots());
  checkRoom(slots);
  for (int s = 0; s < table.slotCount(); ++s) {
    if (table.isRecord(s)) {
      throw Error(fmt::format("texel tables: light {} was written through LightManager's slot API, which keeps "
                              "no Light to cull by; add it with add(Light)", s));
    }
  }
  const bool sameTable = tableId_ == table.id();
  std::vector<std::uint32_t> changed;
  if (sameTable) {
    for (std::size_t s = 0; s < slots; ++s) {
      if (table.versionOf(static_cast<int>(s)) > uploadedVersion_) changed.push_back(static_cast<std::uint32_t>(s));
    }
  }
  lastUploadBytes_ = 0;
  if (!sameTable || slots > bufferLights_ || 2 * changed.size() > slots) {
    bufferLights_ = std::max(bufferLights_, std::min(std::max<std::size_t>(64, slots * 2), maxLights()));
    staging_.assign(bufferLights_, kDarkLight);
    for (std::size_t s = 0; s < slots; ++s) staging_[s] = texelsOf(table, static_cast<int>(s));
    lightTexels_.upload(std::as_bytes(std::span(staging_)));
    lastUploadBytes_ = staging_.size() * sizeof(PackedLight);
  } else {
    for (std::size_t run = 0; run < changed.size();) {
      std::size_t end = run + 1;
      while (end < changed.size() && changed[end] == changed[end - 1] + 1) ++end;
      staging_.clear();
      for (std::size_t i = run; i < end; ++i) staging_.push_back(texelsOf(table, static_cast<int>(changed[i])));
      lightTexels_.update(changed[run] * sizeof(PackedLight), std::as_bytes(std::span(staging_)));
      lastUploadBytes_ += staging_.size() * sizeof(PackedLight);
      run = end;
    }
  }
  tableId_ = table.id();
  uploadedVersion_ = table.version();
}

// A frame whose index list is too long is drawn as one cluster that lists every light: the same
// shader, every fragment over every light, no light dropped.
void TexelTableLights::fallBackToOneCluster(int lightCount) {
  frame_.globalCount = 0;
  frame_.grid = ClusterGrid{};
  frame_.grid.tileSize = 1 << 30;
  frame_.clusters = {0, static_cast<std::uint32_t>(lightCount)};
  frame_.tileSlices = {glm::vec2(1, 0)};  // one slice: every depth is in it
  frame_.indices.resize(static_cast<std::size_t>(lightCount));
  std::iota(frame_.indices.begin(), frame_.indices.end(), 0u);
  if (!warnedOverflow_) {
    warnedOverflow_ = true;
    logWarning(fmt::format("texel tables: the light index list needs more than {} entries; "
                           "looping over all {} lights for such frames instead (no light is dropped)",
                           assigner_->config().maxIndices, lightCount));
  }
}

void TexelTableLights::prepareFrame(const LightTable& table, const FrameView& view, glm::ivec2 viewport,
                                    std::span<const glm::vec2> tileDepthBounds) {
  uploadLights(table);
  lightCount_ = table.slotCount();
  viewMatrix_ = view.view;
  if (options_.bruteForce) return;
  ClusterConfig config = options_.clusters;
  // The index list may not outgrow what a texel table holds on this GL.
  if (config.maxIndices == 0 || config.maxIndices > maxTexels_) config.maxIndices = maxTexels_;
  if (!assigner_ || assigner_->config().maxIndices != config.maxIndices) assigner_.emplace(config);
  const auto count = static_cast<std::size_t>(lightCount_);
  assigner_->assign(table.lights().first(count), view, viewport, table.falloff(), tileDepthBounds, frame_,
                    table.exclusions().first(count));
  fellBack_ = frame_.overflowed;
  if (fellBack_) fallBackToOneCluster(lightCount_);
  uploadTables(table);
}

// The cluster tables (the ranges, then each tile's slicing as float bits), and a copy of the
// global lights' texels (a handful, typically).
void TexelTableLights::uploadTables(const LightTable& table) {
  rangesAndSlices_.assign(frame_.clusters.begin(), frame_.clusters.end());
  for (const glm::vec2 slicing : frame_.tileSlices) {
    rangesAndSlices_.push_back(floatBits(slicing.x));
    rangesAndSlices_.push_back(floatBits(slicing.y));
  }
  clusterRanges_.upload(std::as_bytes(std::span(rangesAndSlices_)));
  clusterLights_.upload(std::as_bytes(std::span(frame_.indices)));
  staging_.clear();
  for (int g = 0; g < frame_.globalCount; ++g) {
    staging_.push_back(texelsOf(table, static_cast<int>(frame_.indices[static_cast<std::size_t>(g)])));
  }
  globalTexels_.upload(std::as_bytes(std::span(staging_)));
}

void TexelTableLights::bind(Program& program, int firstTextureUnit) const {
  program.setUniform("lp_lightTexels", firstTextureUnit);
  lightTexels_.bind(firstTextureUnit);
  if (options_.bruteForce) {
    program.setUniform("lp_lightTotal", lightCount_);
  } else {
    const ClusterGrid& grid = frame_.grid;
    program.setUniform("lp_globalLightCount", frame_.globalCount);
    program.setUniform("lp_clusterRanges", firstTextureUnit + 1);
    program.setUniform("lp_clusterLights", firstTextureUnit + 2);
    program.setUniform("lp_viewMatrix", viewMatrix_);
    program.setUniform("lp_gridSize", glm::ivec3(grid.tiles, grid.slices));
    program.setUniform("lp_tileSize", grid.tileSize);
    program.setUniform("lp_globalLightTexels", firstTextureUnit + 3);
    clusterRanges_.bind(firstTextureUnit + 1);
    clusterLights_.bind(firstTextureUnit + 2);
    globalTexels_.bind(firstTextureUnit + 3);
  }
  glActiveTexture(GL_TEXTURE0);
}

void TexelTableLights::unbind(int firstTextureUnit) const {
  const TexelTable* tables[] = {&lightTexels_, &clusterRanges_, &clusterLights_, &globalTexels_};
  for (int i = 0; i < kTextureUnits; ++i) {
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + firstTextureUnit + i));
    glBindTexture(tables[i]->target(), 0);
  }
  glActiveTexture(GL_TEXTURE0);
}

std::vector<std::pair<std::string, std::string>> TexelTableLights::defines(LightFalloff falloff) const {
  auto defines = falloffDefines(falloff);
  if (options_.bruteForce) defines.emplace_back("LP_BRUTE_FORCE", "1");
  for (auto& define : texelLayoutDefines(options_.layout)) defines.push_back(std::move(define));
  return defines;
}

std::vector<std::pair<std::string, std::string>> texelLayoutDefines(TexelLayout layout) {
  // The WebGL 2 header defines LP_TEXEL_TABLES_2D already (glslHeader): that target has no other.
  if (layout == TexelLayout::Rows2D && nativeGlslTarget() == GlslTarget::Desktop) return {{"LP_TEXEL_TABLES_2D", "1"}};
  return {};
}

namespace {

constexpr std::uint32_t kCleared = 0xffffffffu;  // window depth 1 as an unsigned integer

// One pixel's window depths (× (2³² − 1)) over its samples: the nearest, the farthest that shows
// something (0 if none does), and whether any sample shows nothing (still cleared).
struct PixelDepths {
  std::uint32_t nearest, farthest;
  bool uncovered;
};

// Each tile's view-space bounds from `pixel(x, y)`'s PixelDepths (readTileDepthBounds says how).
template <class Pixel>
std::vector<glm::vec2> tileBounds(const FrameView& view, glm::ivec2 viewport, int tileSize, bool onlyOpaqueDrawn,
                                  Pixel pixel) {
  // Window depth grows with view depth, so each tile's extremes are found in window depth first.
  const glm::ivec2 tiles = tileCountFor(viewport, tileSize);
  std::vector<glm::uvec2> window(static_cast<std::size_t>(tiles.x * tiles.y), glm::uvec2(kCleared, 0));
  std::vector<bool> uncovered(window.size(), false);
  for (int y = 0; y < viewport.y; ++y) {
    const std::size_t tileRow = static_cast<std::size_t>((y / tileSize) * tiles.x);
    for (int x0 = 0; x0 < viewport.x; x0 += tileSize) {
      glm::uvec2& w = window[tileRow + static_cast<std::size_t>(x0 / tileSize)];
      const int x1 = std::min(viewport.x, x0 + tileSize);
      std::uint32_t lo = w.x, hi = w.y;
      bool empty = false;
      for (int x = x0; x < x1; ++x) {
        const PixelDepths p = pixel(x, y);
        empty |= p.uncovered;
        lo = std::min(lo, p.nearest);
        hi = std::max(hi, p.farthest);
      }
      w = {lo, hi};
      if (empty) uncovered[tileRow + static_cast<std::size_t>(x0 / tileSize)] = true;
    }
  }
  const float near = view.nearPlane(), far = view.farPlane();
  auto viewDepth = [&](std::uint32_t w) { return view.depthAt(static_cast<float>(2.0 * w / kCleared - 1)); };
  std::vector<glm::vec2> bounds(window.size());
  for (std::size_t t = 0; t < window.size(); ++t) {
    const bool covered = window[t].x <= window[t].y && window[t].x != kCleared;
    glm::vec2 b = covered ? glm::vec2(viewDepth(window[t].x), viewDepth(window[t].y)) : glm::vec2(1, 0);  // (1, 0): nothing here
    if (onlyOpaqueDrawn) b = {near, covered && !uncovered[t] ? b.y : far};
    bounds[t] = b;
  }
  return bounds;
}

}  // namespace

std::vector<glm::vec2> readTileDepthBounds(const FrameView& view, glm::ivec2 viewport, int tileSize,
                                           bool onlyOpaqueDrawn) {
  // As unsigned integers (depth × (2³² − 1)): llvmpipe copies its 24-bit depth out that way at
  // about twice the speed of converting it to floats.
  std::vector<std::uint32_t> depth(static_cast<std::size_t>(viewport.x) * static_cast<std::size_t>(viewport.y));
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, viewport.x, viewport.y, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth.data());
  const auto width = static_cast<std::size_t>(viewport.x);
  return tileBounds(view, viewport, tileSize, onlyOpaqueDrawn, [&](int x, int y) {
    const std::uint32_t d = depth[static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x)];
    return PixelDepths{d, d == kCleared ? 0u : d, d == kCleared};
  });
}

std::vector<glm::vec2> tileDepthBoundsOfSamples(const FrameView& view, glm::ivec2 viewport, int tileSize,
                                                bool onlyOpaqueDrawn, std::span<const float> ranges) {
  const auto width = static_cast<std::size_t>(viewport.x);
  const auto integer = [](float windowDepth) { return static_cast<std::uint32_t>(double(windowDepth) * kCleared); };
  return tileBounds(view, viewport, tileSize, onlyOpaqueDrawn, [&](int x, int y) {
    const float* r = &ranges[(static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x)) * 4];
    return PixelDepths{integer(r[0]), integer(r[1]), r[2] > 0.5f};
  });
}

}  // namespace lightpack::gl
