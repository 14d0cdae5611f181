// Anti-aliasing as users get it (docs/anti-aliasing.md): render --samples and --supersample on a
// hard-edged quad, against each pixel's covered area integrated on the CPU.
#include "run_lightpack.hpp"

#include "lightpack/image_io.hpp"

#include <glm/trigonometric.hpp>
#include <glm/vec2.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

namespace lightpack {
namespace {

using clitest::freshDir;
using clitest::lightpack;
using clitest::RunResult;
namespace fs = std::filesystem;

// Seen from straight above by an orthographic camera 10 units high over 100 pixels, a plane of
// 8 × 6 units turned 17° about +Y, glowing `emissive` over black (no light, no ambient): each
// pixel's value is `emissive` times the share of it the quad covers.
constexpr int kWidth = 200, kHeight = 100;
constexpr float kTurnDegrees = 17, kHalfX = 4, kHalfZ = 3;

fs::path writeQuadScene(const fs::path& dir, float emissive) {
  const fs::path path = dir / "quad.json";
  std::ofstream(path) << R"({"camera": {"type": "orthographic", "position": [0, 10, 0], "target": [0, 0, 0], "up": [0, 0, -1],)"
                      << R"("height": 10, "near": 1, "far": 20}, "ambient": [0, 0, 0], "lights": [],)"
                      << R"("materials": {"glow": {"model": "pbr", "baseColor": [0, 0, 0], "emissive": [)" << emissive
                      << ", " << emissive << ", " << emissive << R"(]}},)"
                      << R"("objects": [{"mesh": "plane", "material": "glow", "rotation": [0, )" << kTurnDegrees
                      << R"(, 0], "scale": [8, 1, 6]}]})";
  return path;
}

// The share of pixel (x, y) (row 0 at the top) the turned quad covers, by 64 × 64 point samples.
float coverage(int x, int y) {
  // Pixel centre to world: x from -10 at the left edge, screen up is world -z (z = -5 at the top).
  const float c = std::cos(glm::radians(kTurnDegrees)), s = std::sin(glm::radians(kTurnDegrees));
  int inside = 0;
  constexpr int n = 64;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const float wx = -10 + 0.1f * (static_cast<float>(x) + (static_cast<float>(i) + 0.5f) / n);
      const float wz = -5 + 0.1f * (static_cast<float>(y) + (static_cast<float>(j) + 0.5f) / n);
      // Into the quad's frame: R_y(θ) turns (x, z) into (c x + s z, -s x + c z); undo it.
      const float qx = c * wx - s * wz, qz = s * wx + c * wz;
      inside += std::abs(qx) <= kHalfX && std::abs(qz) <= kHalfZ;
    }
  }
  return static_cast<float>(inside) / (n * n);
}

struct EdgeError {
  double mean = 0;
  int pixels = 0;
};

// The mean |value − coverage| over the pixels an edge crosses (coverage strictly between 0 and 1),
// `value` read from channel R as `decode` turns it into a coverage.
template <class Decode>
EdgeError edgeError(const Image& image, Decode decode) {
  EdgeError e;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const float covered = coverage(x, y);
      if (covered <= 0.01f || covered >= 0.99f) continue;
      e.mean += std::abs(decode(image.pixel(x, y)[0]) - covered);
      ++e.pixels;
    }
  }
  if (e.pixels > 0) e.mean /= e.pixels;
  return e;
}

EdgeError linearEdgeError(const fs::path& dir, const std::vector<std::string>& options) {
  const fs::path out = dir / "quad.pfm";
  std::vector<std::string> args{"render", writeQuadScene(dir, 1).string(), "-o", out.string(), "--size", "200x100"};
  args.insert(args.end(), options.begin(), options.end());
  const RunResult run = lightpack(args);
  EXPECT_EQ(run.exitCode, 0) << run.output;
  return edgeError(readPfm(out), [](float v) { return v; });
}

float srgbDecode(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }

// The bounds have room for another GL's sample pattern (the test prints llvmpipe's errors); one
// sample must fail the 4-sample bound by far, or the check shows nothing.
TEST(AntiAliasing, EdgePixelsAreTheShareOfThePixelTheQuadCovers) {
  const fs::path dir = freshDir("aa-coverage");
  const EdgeError one = linearEdgeError(dir, {"--samples", "1"});
  const EdgeError four = linearEdgeError(dir, {"--samples", "4"});
  const EdgeError super = linearEdgeError(dir, {"--samples", "4", "--supersample", "2"});
  std::printf("mean error per edge pixel (%d pixels): 1 sample %.4f, 4 samples %.4f, 4 samples --supersample 2 %.4f\n",
              four.pixels, one.mean, four.mean, super.mean);
  ASSERT_GT(four.pixels, 200);  // the quad's four edges cross the picture
  EXPECT_LT(four.mean, 0.11) << "4 samples";
  EXPECT_LT(super.mean, 0.045) << "4 samples, --supersample 2";
  EXPECT_GT(one.mean, 0.15) << "1 sample: no anti-aliasing at all";
}

// A highlight 50 times above white on black, written as a PNG: each sample is tone-mapped (here
// clamped) before the samples are averaged, so an edge pixel is the share the quad covers. A
// resolve of the linear values before the clamp would make almost every edge pixel white.
TEST(AntiAliasing, ABrightEdgeOnDarkIsAveragedAfterTheToneMap) {
  const fs::path dir = freshDir("aa-bright");
  const fs::path out = dir / "quad.png";
  const RunResult run = lightpack({"render", writeQuadScene(dir, 50).string(), "-o", out.string(), "--size", "200x100"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const EdgeError e = edgeError(readPng8(out), srgbDecode);
  std::printf("mean error per edge pixel of the bright quad: %.4f (%d pixels)\n", e.mean, e.pixels);
  EXPECT_LT(e.mean, 0.11) << e.pixels << " edge pixels";
}

TEST(AntiAliasing, ACountTheGlDoesNotOfferIsRefusedNamingThoseItDoes) {
  const fs::path dir = freshDir("aa-counts");
  const RunResult run = lightpack({"render", "examples/four-lights.json", "-o", (dir / "x.png").string(), "--samples", "3"});
  EXPECT_EQ(run.exitCode, 2) << run.output;
  EXPECT_NE(run.output.find("lightpack render: --samples: this GL offers 1"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("samples per pixel, not 3"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
  const RunResult big = lightpack({"render", "examples/four-lights.json", "-o", (dir / "x.png").string(), "--supersample", "9"});
  EXPECT_EQ(big.exitCode, 2) << big.output;
  EXPECT_NE(big.output.find("--supersample"), std::string::npos) << big.output;
}

}  // namespace
}  // namespace lightpack
