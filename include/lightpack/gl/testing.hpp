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

/// Tests feed positions and normals to shaders under test through gl::FloatTexture2D.
using FloatTexture2D = gl::FloatTexture2D;

}  // namespace lightpack::gl::testing
