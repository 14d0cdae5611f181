// FrameView: a tile's projection maps each point to the pixel the full image's projection does,
// shifted by the tile's origin; the near and far planes read back from either kind of camera.
#include "lightpack/frame_view.hpp"

#include <glm/mat4x4.hpp>
#include <gtest/gtest.h>

namespace lightpack {
namespace {

// Window coordinates (pixels, origin bottom-left) of world point `p` in an image of `size`.
glm::vec2 pixelOf(const FrameView& v, glm::vec3 p, glm::ivec2 size) {
  const glm::vec4 clip = v.projection * v.view * glm::vec4(p, 1);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return (ndc * 0.5f + 0.5f) * glm::vec2(size);
}

Camera perspectiveCamera() {
  Camera camera;
  camera.position = {3, 4, 9};
  camera.target = {0, 0.5f, 0};
  camera.fovY = 50;
  camera.near = 0.25f;
  camera.far = 80;
  return camera;
}

TEST(FrameView, ATileSeesEachPointWhereTheFullImageDoesShiftedByItsOrigin) {
  for (bool ortho : {false, true}) {
    Camera camera = perspectiveCamera();
    if (ortho) camera.type = Camera::Type::Orthographic;
    const glm::ivec2 full{1000, 600}, origin{640, 256}, size{360, 256};
    const FrameView whole = FrameView::of(camera, full);
    const FrameView part = whole.tile(full, origin, size);
    for (glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(1.5f, 2, -1), glm::vec3(-2, 0.3f, 2)}) {
      const glm::vec2 inFull = pixelOf(whole, p, full);
      const glm::vec2 inTile = pixelOf(part, p, size) + glm::vec2(origin);
      EXPECT_NEAR(inTile.x, inFull.x, 1e-3) << (ortho ? "ortho " : "perspective ") << p.x;
      EXPECT_NEAR(inTile.y, inFull.y, 1e-3) << (ortho ? "ortho " : "perspective ") << p.x;
    }
    // The planes are those of the camera, whole or tiled.
    EXPECT_NEAR(part.nearPlane(), 0.25f, 1e-4);
    EXPECT_NEAR(part.farPlane(), 80.0f, 1e-2);
  }
}

TEST(FrameView, TheWholeImageAsOneTileIsTheSameView) {
  const FrameView whole = FrameView::of(perspectiveCamera(), {64, 48});
  const FrameView same = whole.tile({64, 48}, {0, 0}, {64, 48});
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) EXPECT_FLOAT_EQ(same.projection[c][r], whole.projection[c][r]);
  }
}

}  // namespace
}  // namespace lightpack
