#include "lightpack/gl/clustered_lights.hpp"
#include "lightpack/gl/shader_library.hpp"

#include "lightpack/error.hpp"
#include "lightpack/gl/light_uniforms.hpp"
#include "lightpack/log.hpp"

#include "lightpack/gl/gl_api.hpp"
#include <fmt/format.h>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cstring>
#include <numeric>

namespace lightpack::gl {

namespace {

// What a free slot holds: a black light adds nothing, is never assigned to a cluster, and packs
// to zero colour.
const Light kFreeSlot = Light::point({0, 0, 0}).withIntensity(0);

constexpr std::size_t kTexelsPerLight = sizeof(PackedLight) / sizeof(glm::vec4);

// A float's bits, as the shader's uintBitsToFloat reads them (std::bit_cast is missing from the
// web build's libc++).
std::uint32_t floatBits(float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

}  // namespace

ClusteredLights::ClusteredLights(const ClusteredLightsOptions& options)
    : options_(options), lightTexels_(GL_RGBA32F, options.layout), clusterRanges_(GL_RG32UI, options.layout),
      clusterLights_(GL_R32UI, options.layout), globalTexels_(GL_RGBA32F, options.layout) {
  maxTexels_ = TexelTable::maxTexels(options.layout);
}

// --- Lights ------------------------------------------------------------------------------------

void ClusteredLights::checkRoom(std::size_t lights) const {
  if (lights * kTexelsPerLight > maxTexels_) {
    throw Error(fmt::format("{} lights need {} texels, but this GL's texel tables hold {} "
                            "({} a row × GL_MAX_TEXTURE_SIZE rows)", lights, lights * kTexelsPerLight, maxTexels_, kTexelTableWidth));
  }
}

// Writes `light` into `slot`, marking it for upload when its packed value changes.
void ClusteredLights::store(int slot, const Light& light) {
  const auto s = static_cast<std::size_t>(slot);
  if (s >= lights_.size()) {
    lights_.resize(s + 1, kFreeSlot);
    packed_.resize(s + 1, kDarkLight);
    isDirty_.resize(s + 1, false);
  }
  const PackedLight packed = packForClusters(light, slot, options_.falloff);
  lights_[s] = light;
  if (std::memcmp(&packed, &packed_[s], sizeof packed) == 0) return;
  packed_[s] = packed;
  if (!isDirty_[s]) {
    isDirty_[s] = true;
    dirty_.push_back(static_cast<std::uint32_t>(slot));
  }
}

LightHandle ClusteredLights::add(const Light& light) {
  const auto free = std::find_if(slots_.begin(), slots_.end(), [](const Slot& s) { return !s.used; });
  const int slot = static_cast<int>(free - slots_.begin());
  requireValid(light, slot, options_.falloff);
  if (free == slots_.end()) {
    checkRoom(slots_.size() + 1);
    slots_.emplace_back();
  }
  Slot& s = slots_[static_cast<std::size_t>(slot)];
  s.used = true;
  ++s.generation;
  ++occupied_;
  store(slot, light);
  return LightHandle{static_cast<std::uint32_t>(slot), s.generation};
}

int ClusteredLights::requireHandle(LightHandle handle, const char* call) const {
  if (!contains(handle)) {
    throwStaleHandle("ClusteredLights", call, handle, "these ClusteredLights");
  }
  return static_cast<int>(handle.slot);
}

bool ClusteredLights::contains(LightHandle handle) const {
  return handle.slot < slots_.size() && handle.generation != 0 && slots_[handle.slot].used &&
         slots_[handle.slot].generation == handle.generation;
}

void ClusteredLights::update(LightHandle handle, const Light& light) {
  const int slot = requireHandle(handle, "update");
  requireValid(light, slot, options_.falloff);
  store(slot, light);
}

void ClusteredLights::remove(LightHandle handle) {
  const int slot = requireHandle(handle, "remove");
  slots_[handle.slot].used = false;
  --occupied_;
  store(slot, kFreeSlot);
}

const Light& ClusteredLights::get(LightHandle handle) const {
  return lights_[static_cast<std::size_t>(requireHandle(handle, "get"))];
}

void ClusteredLights::setLights(std::span<const Light> lights) {
  for (std::size_t i = 0; i < lights.size(); ++i) requireValid(lights[i], static_cast<int>(i), options_.falloff);
  checkRoom(lights.size());
  const std::size_t before = slots_.size();
  slots_.resize(std::max(before, lights.size()));
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    Slot& s = slots_[i];
    const bool used = i < lights.size();
    if (s.used || used) ++s.generation;  // every earlier handle goes stale
    s.used = used;
    store(static_cast<int>(i), used ? lights[i] : kFreeSlot);
  }
  occupied_ = static_cast<int>(lights.size());
}

int ClusteredLights::lightCount() const {
  for (std::size_t i = slots_.size(); i > 0; --i) {
    if (slots_[i - 1].used) return static_cast<int>(i);
  }
  return 0;
}

// --- Once a frame --------------------------------------------------------------------------------

// The changed slots' texels, run by run of adjacent slots. The whole buffer when it must grow, or
// when most lights changed: then one glBufferData, which gives the buffer new storage instead of
// waiting for the last frame's draws to finish reading the old (glBufferSubData must wait).
void ClusteredLights::uploadLights() {
  lastUploadBytes_ = 0;
  if (packed_.size() > bufferLights_ || 2 * dirty_.size() > packed_.size()) {
    // Room to grow (add() and setLights() checked that the lights themselves fit).
    bufferLights_ = std::max(bufferLights_,
                             std::min(std::max<std::size_t>(64, packed_.size() * 2), maxTexels_ / kTexelsPerLight));
    std::vector<PackedLight> all(bufferLights_, kDarkLight);
    std::copy(packed_.begin(), packed_.end(), all.begin());
    lightTexels_.upload(std::as_bytes(std::span(all)));
    lastUploadBytes_ = all.size() * sizeof(PackedLight);
  } else {
    std::sort(dirty_.begin(), dirty_.end());
    for (std::size_t run = 0; run < dirty_.size();) {
      std::size_t end = run + 1;
      while (end < dirty_.size() && dirty_[end] == dirty_[end - 1] + 1) ++end;
      const auto first = std::span(packed_).subspan(dirty_[run], end - run);
      lightTexels_.update(dirty_[run] * sizeof(PackedLight), std::as_bytes(first));
      lastUploadBytes_ += first.size_bytes();
      run = end;
    }
  }
  for (std::uint32_t slot : dirty_) isDirty_[slot] = false;
  dirty_.clear();
}

// A frame whose index list is too long is drawn as one cluster that lists every light: the same
// shader, every fragment over every light, no light dropped.
void ClusteredLights::fallBackToOneCluster(int lightCount) {
  frame_.globalCount = 0;
  frame_.grid = ClusterGrid{};
  frame_.grid.tileSize = 1 << 30;
  frame_.clusters = {0, static_cast<std::uint32_t>(lightCount)};
  frame_.tileSlices = {glm::vec2(1, 0)};  // one slice: every depth is in it
  frame_.indices.resize(static_cast<std::size_t>(lightCount));
  std::iota(frame_.indices.begin(), frame_.indices.end(), 0u);
  if (!warnedOverflow_) {
    warnedOverflow_ = true;
    logWarning(fmt::format("clustered lights: the light index list needs more than {} entries; "
                           "looping over all {} lights for such frames instead (no light is dropped)",
                           assigner_->config().maxIndices, lightCount));
  }
}

void ClusteredLights::prepareFrame(const FrameView& view, glm::ivec2 viewport) { prepareFrame(view, viewport, {}); }

void ClusteredLights::prepareFrame(const FrameView& view, glm::ivec2 viewport, std::span<const glm::vec2> tileDepthBounds) {
  uploadLights();
  const int count = lightCount();
  viewMatrix_ = view.view;
  if (options_.bruteForce) return;
  ClusterConfig config = options_.clusters;
  // The index list may not outgrow what a texel table holds on this GL.
  if (config.maxIndices == 0 || config.maxIndices > maxTexels_) config.maxIndices = maxTexels_;
  if (!assigner_ || assigner_->config().maxIndices != config.maxIndices) assigner_.emplace(config);
  assigner_->assign(std::span(lights_).first(static_cast<std::size_t>(count)), view, viewport, options_.falloff,
                    tileDepthBounds, frame_);
  fellBack_ = frame_.overflowed;
  if (fellBack_) fallBackToOneCluster(count);
  uploadTables();
}

// The cluster tables (the ranges, then each tile's slicing as float bits), and a copy of the
// global lights' texels (a handful, typically).
void ClusteredLights::uploadTables() {
  rangesAndSlices_.assign(frame_.clusters.begin(), frame_.clusters.end());
  for (const glm::vec2 slicing : frame_.tileSlices) {
    rangesAndSlices_.push_back(floatBits(slicing.x));
    rangesAndSlices_.push_back(floatBits(slicing.y));
  }
  clusterRanges_.upload(std::as_bytes(std::span(rangesAndSlices_)));
  clusterLights_.upload(std::as_bytes(std::span(frame_.indices)));
  std::vector<PackedLight> globals;
  globals.reserve(static_cast<std::size_t>(frame_.globalCount));
  for (int g = 0; g < frame_.globalCount; ++g) globals.push_back(packed_[frame_.indices[static_cast<std::size_t>(g)]]);
  globalTexels_.upload(std::as_bytes(std::span(globals)));
}

void ClusteredLights::prepareFrame(const glm::mat4& view, const glm::mat4& projection, glm::ivec2 viewport) {
  prepareFrame(FrameView{view, projection, glm::vec3(glm::inverse(view)[3])}, viewport);
}

void ClusteredLights::bind(Program& program, int firstTextureUnit) const {
  program.setUniform("lp_lightTexels", firstTextureUnit);
  lightTexels_.bind(firstTextureUnit);
  if (options_.bruteForce) {
    program.setUniform("lp_lightTotal", lightCount());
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

std::vector<std::pair<std::string, std::string>> texelLayoutDefines(TexelLayout layout) {
  // The WebGL 2 header defines LP_TEXEL_TABLES_2D already (glslHeader): that target has no other.
  if (layout == TexelLayout::Rows2D && nativeGlslTarget() == GlslTarget::Desktop) return {{"LP_TEXEL_TABLES_2D", "1"}};
  return {};
}

void ClusteredLights::unbind(int firstTextureUnit) const {
  const TexelTable* tables[] = {&lightTexels_, &clusterRanges_, &clusterLights_, &globalTexels_};
  for (int i = 0; i < kTextureUnits; ++i) {
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + firstTextureUnit + i));
    glBindTexture(tables[i]->target(), 0);
  }
  glActiveTexture(GL_TEXTURE0);
}

std::vector<glm::vec2> readTileDepthBounds(const FrameView& view, glm::ivec2 viewport, int tileSize,
                                           bool onlyOpaqueDrawn) {
  // As unsigned integers (depth × (2³² − 1)): llvmpipe copies its 24-bit depth out that way at
  // about twice the speed of converting it to floats.
  std::vector<std::uint32_t> depth(static_cast<std::size_t>(viewport.x) * static_cast<std::size_t>(viewport.y));
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, viewport.x, viewport.y, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth.data());
  // Window depth grows with view depth, so each tile's extremes are found in window depth first.
  constexpr std::uint32_t kCleared = 0xffffffffu;
  const glm::ivec2 tiles = tileCountFor(viewport, tileSize);
  std::vector<glm::uvec2> window(static_cast<std::size_t>(tiles.x * tiles.y), glm::uvec2(kCleared, 0));
  std::vector<bool> uncovered(window.size(), false);
  for (int y = 0; y < viewport.y; ++y) {
    const std::uint32_t* row = depth.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(viewport.x);
    const std::size_t tileRow = static_cast<std::size_t>((y / tileSize) * tiles.x);
    for (int x0 = 0; x0 < viewport.x; x0 += tileSize) {
      glm::uvec2& w = window[tileRow + static_cast<std::size_t>(x0 / tileSize)];
      const int x1 = std::min(viewport.x, x0 + tileSize);
      std::uint32_t lo = w.x, hi = w.y;
      bool empty = false;
      for (int x = x0; x < x1; ++x) {
        empty |= row[x] == kCleared;
        lo = std::min(lo, row[x]);
        hi = std::max(hi, row[x] == kCleared ? 0u : row[x]);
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

std::vector<std::pair<std::string, std::string>> ClusteredLights::defines() const {
  auto defines = falloffDefines(options_.falloff);
  if (options_.bruteForce) defines.emplace_back("LP_BRUTE_FORCE", "1");
  for (auto& define : texelLayoutDefines(options_.layout)) defines.push_back(std::move(define));
  return defines;
}

}  // namespace lightpack::gl
