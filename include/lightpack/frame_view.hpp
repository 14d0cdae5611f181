// What one frame is seen through: a camera's matrices for an image of some size, or for one
// tile of a larger image (an off-centre projection of the same camera), so that pictures larger
// than a GPU's framebuffer are drawn in tiles and stitched.
#pragma once

#include "lightpack/scene.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace lightpack {

struct FrameView {
  glm::mat4 view{1};
  glm::mat4 projection{1};
  glm::vec3 eye{0, 0, 0};  ///< the camera's position: V = normalize(eye − P), orthographic cameras too

  /// `camera` for an image of `size` pixels (aspect = width / height).
  static FrameView of(const Camera& camera, glm::ivec2 size);

  /// The pixels [origin, origin + size) of an image `full` pixels large (origin bottom-left, as
  /// GL's window coordinates) as a view of their own: the same camera, its projection narrowed
  /// to that rectangle, so that drawing every tile and stitching gives the full image.
  FrameView tile(glm::ivec2 full, glm::ivec2 origin, glm::ivec2 size) const;

  /// The view whose pixel centres see what this view's pixels see at their centre + `offset`
  /// (pixels, x right, y up) in an image of `size` pixels: one sample position of a pattern,
  /// drawn as a pass of its own (the web pages' anti-aliasing, docs/anti-aliasing.md#web).
  FrameView shifted(glm::vec2 offset, glm::ivec2 size) const;

  /// The near and far planes' view-space distances, read back from the projection (perspective
  /// or orthographic).
  float nearPlane() const { return depthAt(-1); }
  float farPlane() const { return depthAt(1); }
  /// The view-space distance (positive) of NDC depth `ndcZ` (window depth w: 2 w − 1), from the
  /// projection's z and w rows (perspective, off-centre or orthographic: neither depends on x, y).
  float depthAt(float ndcZ) const;
};

}  // namespace lightpack
