// Hooks for tests, and only for tests: what lightpack's own suite (and a careful user's) checks
// that the public API does not need to expose. Nothing in the library depends on them.
#pragma once

#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/program.hpp"

#include <glm/vec2.hpp>

#include <span>

namespace lightpack::gl::testing {

/// GL objects lightpack created and has not yet deleted, every kind summed (leak checks).
int liveObjectCount();

/// glUniform* calls `program.updateUniforms()` made over its life (deferred-upload checks).
long uploadCalls(const Program& program);

/// Caps the side of the tiles Renderer::render draws large images in (0 = the default,
/// kMaxTileSide or the GL's limit), so that tiling is tested at small sizes.
void setMaxTileSide(int side);

/// A 2D RGBA32F texture of float data, nearest filtering: feeds positions and normals to a
/// shader under test. `rgba` is width × height × 4 floats, row 0 at the bottom (GL order).
class FloatTexture2D {
 public:
  FloatTexture2D(glm::ivec2 size, std::span<const float> rgba);
  GLuint id() const { return name_.id(); }
  void bind(int unit) const;

 private:
  detail::Name<detail::TextureTraits> name_;
};

}  // namespace lightpack::gl::testing
