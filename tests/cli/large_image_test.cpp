// A render beyond the GL's framebuffer limit (llvmpipe's RGBA32F targets stop at about 11,000²):
// 16384² is drawn in 4096² tiles and stitched. The sphere is placed so that its centre is the
// corner four tiles share; its lit disc must be round and where the camera puts it. Release
// builds only (label "large": 7 GB and most of a minute; under ASan it would take far longer).
#include "run_lightpack.hpp"

#include <gtest/gtest.h>
#include <stb_image.h>

#include <cmath>
#include <fstream>
#include <memory>

namespace lightpack {
namespace {

using clitest::freshDir;
using clitest::lightpack;
using clitest::RunResult;
namespace fs = std::filesystem;

constexpr int kSide = 16384;

// An orthographic camera 10 units high over [-5, 5]²; a sphere of radius 1 at (2.5, 2.5) lit
// head-on, so its centre is pixel (12288, 4096) from the top left: a corner of four tiles.
constexpr const char* kScene = R"({
  "camera": { "type": "orthographic", "position": [0, 0, 10], "target": [0, 0, 0], "height": 10 },
  "lights": [ { "type": "directional", "direction": [0, 0, -1], "color": [1, 1, 1], "intensity": 1 } ],
  "materials": { "white": { "baseColor": [1, 1, 1], "specular": [0, 0, 0] } },
  "objects": [ { "mesh": "sphere", "material": "white", "position": [2.5, 2.5, 0], "scale": [2, 2, 2] } ]
})";

TEST(LargeImage, Renders16384SquaredInTilesWithTheSphereWhereTheCameraPutsIt) {
  const fs::path dir = freshDir("large-image");
  std::ofstream(dir / "sphere.json") << kScene;
  const RunResult run = lightpack({"render", "sphere.json", "-o", "big.png", "--size", "16384x16384"}, dir);
  ASSERT_EQ(run.exitCode, 0) << run.output;

  int w = 0, h = 0, n = 0;
  std::unique_ptr<stbi_uc, void (*)(void*)> png(stbi_load((dir / "big.png").c_str(), &w, &h, &n, 1), stbi_image_free);
  ASSERT_TRUE(png) << stbi_failure_reason();
  ASSERT_EQ(w, kSide);
  ASSERT_EQ(h, kSide);
  const auto grey = [&](int x, int y) { return static_cast<int>(png.get()[static_cast<std::size_t>(y) * w + x]); };

  // Lit head-on at the centre (N·L = 1: white), on both sides of both tile seams.
  for (int dx : {-1, 0}) {
    for (int dy : {-1, 0}) EXPECT_GE(grey(12288 + dx, 4096 + dy), 250) << dx << "," << dy;
  }
  // The disc's edge, radius 1 = 1638.4 px, along the row and the column through the centre.
  const auto edge = [&](int step, bool alongRow) {
    int at = 0;
    while (at < 2000 && grey(12288 + (alongRow ? at * step : 0), 4096 + (alongRow ? 0 : at * step)) > 0) ++at;
    return at;
  };
  for (int step : {-1, 1}) {
    EXPECT_NEAR(edge(step, true), 1638.4, 2.0) << "row, step " << step;
    EXPECT_NEAR(edge(step, false), 1638.4, 2.0) << "column, step " << step;
  }
  // Nothing elsewhere: the other three quadrants' tiles are black.
  EXPECT_EQ(grey(4096, 12288), 0);
  EXPECT_EQ(grey(100, 100), 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lightpack
