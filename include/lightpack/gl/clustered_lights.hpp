// Thousands of lights in your own renderer: a LightTable and its texel tables (the light texels
// and cluster tables) as one GL type, for any Program that includes
// "lightpack/clustered_lights.glsl" (docs/clustered.md). No Scene, no Renderer: your meshes, your
// materials, your shaders. To share one table between layouts or programs, use LightTable and
// gl::TexelTableLights (texel_table_lights.hpp) directly; this type is the two together.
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
// The built-in clustered renderer draws through TexelTableLights and this include: there is one path.
#pragma once

#include "lightpack/clustering.hpp"
#include "lightpack/frame_view.hpp"
#include "lightpack/gl/program.hpp"
#include "lightpack/gl/texel_table_lights.hpp"
#include "lightpack/light_table.hpp"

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
  LightFalloff falloff = LightFalloff::ConstantLinearQuadratic;  ///< the program must be built with defines()
  ClusterConfig clusters{};
  /// Every fragment loops over every light, no tables (a reference for tests and benchmarks);
  /// defines() then adds LP_BRUTE_FORCE.
  bool bruteForce = false;
  /// Where the tables live (the program must be built with defines()).
  TexelLayout layout = nativeTexelLayout();
};


class ClusteredLights {
 public:
  /// Texture units bind() uses, from its first (TexelTableLights::kTextureUnits).
  static constexpr int kTextureUnits = TexelTableLights::kTextureUnits;

  /// Needs a current context (it reads GL_MAX_TEXTURE_SIZE, which bounds the light count:
  /// TexelTableLights::maxLights()).
  explicit ClusteredLights(const ClusteredLightsOptions& options = {});

  // --- The lights, with LightTable's handles ---------------------------------------------------
  /// Validates `light` (lightpack::Error names it: "light 17: …") and puts it in the lowest free
  /// slot. Throws when this GL's texel tables cannot hold another light.
  LightHandle add(const Light& light);
  /// Replaces the light behind `handle`: its 64 bytes are uploaded by the next prepareFrame().
  void update(LightHandle handle, const Light& light);
  void remove(LightHandle handle);
  bool contains(LightHandle handle) const { return table_.contains(handle); }
  const Light& get(LightHandle handle) const;
  /// Lights held.
  int size() const { return table_.size(); }
  /// Replaces every light: light i goes to slot i; handles from add() become stale. Only the
  /// slots whose packed values changed are uploaded.
  void setLights(std::span<const Light> lights);
  /// The table the lights live in (another reader, a gl::UniformArrayLights say, may read it too).
  const LightTable& table() const { return table_; }

  // --- Once a frame -----------------------------------------------------------------------------
  /// Assigns the lights to the clusters of this view (screen tiles of `viewport` pixels ×
  /// depth slices between the projection's near and far planes) and uploads what changed: the
  /// changed lights' texels, and the tables. Call it before drawing, after the last light edit.
  void prepareFrame(const FrameView& view, glm::ivec2 viewport) { texels_.prepareFrame(table_, view, viewport); }
  /// The same with each tile's depth bounds (readTileDepthBounds() after a depth pre-pass):
  /// each tile is sliced between its own bounds, and lights reach only the clusters near what
  /// the tile shows (docs/clustered.md#depth-bounds). Empty: the grid's slices.
  void prepareFrame(const FrameView& view, glm::ivec2 viewport, std::span<const glm::vec2> tileDepthBounds) {
    texels_.prepareFrame(table_, view, viewport, tileDepthBounds);
  }
  void prepareFrame(const glm::mat4& view, const glm::mat4& projection, glm::ivec2 viewport);
  /// The tiles' count for `viewport` (what tileDepthBounds must hold: x × y).
  glm::ivec2 tilesFor(glm::ivec2 viewport) const { return texels_.tilesFor(viewport); }

  /// Binds the four texel tables to units firstTextureUnit … +3 and sets the lp_ uniforms of
  /// clustered_lights.glsl on `program` (deferred: program.updateUniforms() uploads them).
  void bind(Program& program, int firstTextureUnit) const { texels_.bind(program, firstTextureUnit); }
  /// Unbinds them again (units firstTextureUnit … +3), e.g. before the units are used otherwise.
  void unbind(int firstTextureUnit) const { texels_.unbind(firstTextureUnit); }

  /// The `#define`s a program including "lightpack/clustered_lights.glsl" needs: the falloff
  /// (LP_FALLOFF_GLTF), LP_BRUTE_FORCE for bruteForce, and the texel layout's.
  std::vector<std::pair<std::string, std::string>> defines() const { return texels_.defines(table_.falloff()); }

  /// The last frame's tables (which lights each cluster lists).
  const ClusterFrame& frame() const { return texels_.frame(); }
  /// True when the last frame's index list outgrew ClusterConfig::maxIndices (or what a texel
  /// table holds): it was drawn as one cluster listing every light (nothing dropped).
  bool fellBack() const { return texels_.fellBack(); }
  LightFalloff falloff() const { return table_.falloff(); }
  /// Bytes of light texels the last prepareFrame() uploaded: 64 per changed light (all of the
  /// table when it had to grow, or when most lights changed).
  std::size_t lightBytesUploaded() const { return texels_.lightBytesUploaded(); }

 private:
  LightTable table_;
  TexelTableLights texels_;
};

}  // namespace lightpack::gl
