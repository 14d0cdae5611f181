// Images drawn in tiles (each through its part of the camera's frustum) equal the image drawn
// whole, but for a few silhouette pixels: forward and clustered, perspective and orthographic,
// colour, light counts and the heat map.
#include "gl_test.hpp"

#include "lightpack/gl/renderer.hpp"
#include "lightpack/gl/testing.hpp"
#include "lightpack/scene_assets.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace lightpack::testing {
namespace {

// Pixels where `a` and `b` differ by more than `tolerance` in any channel. The narrowed
// projection is the full one up to float rounding, so a silhouette pixel whose centre lies on
// an edge can fall on the other side of it: a few such pixels are expected, nothing more.
int pixelsDiffering(const Image& a, const Image& b, float tolerance) {
  int differing = 0;
  for (std::size_t p = 0; p + 3 < a.rgba.size(); p += 4) {
    bool same = true;
    for (std::size_t c = 0; c < 4; ++c) same = same && std::abs(a.rgba[p + c] - b.rgba[p + c]) <= tolerance;
    differing += same ? 0 : 1;
  }
  return differing;
}

// Sizes that are not a multiple of the tile side, so the last column and row are partial tiles.
constexpr glm::ivec2 kSize{203, 131};
constexpr int kTileSide = 64;
constexpr int kEdgePixelsAllowed = 4;  // of 26,593

struct TileSideGuard {
  explicit TileSideGuard(int side) { gl::testing::setMaxTileSide(side); }
  ~TileSideGuard() { gl::testing::setMaxTileSide(0); }
};

TEST_F(GLTest, TiledRendersEqualWholeRenders) {
  for (const char* name : {"four-lights", "stage", "showcase"}) {
    const std::string path = std::string(LIGHTPACK_SOURCE_DIR) + "/examples/" + name + ".json";
    LoadedScene loaded = loadSceneFile(path);
    for (bool ortho : {false, true}) {
      Scene& scene = loaded.scene;
      if (ortho) scene.camera.type = Camera::Type::Orthographic;
      for (gl::RendererKind kind : {gl::RendererKind::Forward, gl::RendererKind::Clustered}) {
        const auto renderer = gl::makeRenderer(kind, scene, loaded.assets);
        const Image whole = renderer->render(scene.camera, kSize);
        const TileSideGuard tiles(kTileSide);
        const Image tiled = renderer->render(scene.camera, kSize);
        ASSERT_EQ(tiled.width, whole.width);
        ASSERT_EQ(tiled.height, whole.height);
        EXPECT_LE(pixelsDiffering(tiled, whole, 1.0f / 1024), kEdgePixelsAllowed)
            << name << (ortho ? " orthographic " : " perspective ") << gl::toString(kind);
      }
    }
  }
}

// The forward renderer evaluates every light at every pixel, so its counts do not depend on how
// the image is cut; the heat map's scale (the largest count) is the whole image's.
TEST_F(GLTest, TiledLightCountsAndHeatMapsEqualWholeOnes) {
  const std::string path = std::string(LIGHTPACK_SOURCE_DIR) + "/examples/stage.json";
  LoadedScene loaded = loadSceneFile(path);
  const auto renderer = gl::makeRenderer(gl::RendererKind::Forward, loaded.scene, loaded.assets);
  const Image counts = renderer->renderLightCounts(loaded.scene.camera, kSize);
  const Image heat = renderer->renderHeatMap(loaded.scene.camera, kSize, 0);
  const TileSideGuard tiles(kTileSide);
  EXPECT_LE(pixelsDiffering(renderer->renderLightCounts(loaded.scene.camera, kSize), counts, 0), kEdgePixelsAllowed);
  EXPECT_LE(pixelsDiffering(renderer->renderHeatMap(loaded.scene.camera, kSize, 0), heat, 1e-6f), kEdgePixelsAllowed);
}

}  // namespace
}  // namespace lightpack::testing
