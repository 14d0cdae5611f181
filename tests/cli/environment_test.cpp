// The environment light as users get it (docs/environment.md): --environment and the scene's
// "environment" (through convert too), a glTF file with no lights under the neutral studio, the disk cache (a second
// run reads it, a corrupt entry is filtered again), and bad panoramas refused with their name.
#include "run_lightpack.hpp"

#include "lightpack/image_io.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace lightpack {
namespace {

using clitest::freshDir;
using clitest::kSource;
using clitest::lightpack;
using clitest::readBytes;
using clitest::RunResult;
namespace fs = std::filesystem;

// A 4 × 2 Radiance HDR, flat (uncompressed) scanlines of RGBE: the top row sky blue of 1, the
// bottom row a floor of 0.25 grey (RGBE: mantissas × 2^(E − 136)).
void writeTinyHdr(const fs::path& path) {
  std::ofstream out(path, std::ios::binary);
  out << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 4\n";
  for (int x = 0; x < 4; ++x) out << static_cast<char>(64) << static_cast<char>(96) << static_cast<char>(128) << static_cast<char>(129);
  for (int x = 0; x < 4; ++x) out << static_cast<char>(128) << static_cast<char>(128) << static_cast<char>(128) << static_cast<char>(127);
}

float meanOf(const Image& image) {
  double sum = 0;
  for (std::size_t p = 0; p < image.rgba.size(); p += 4) sum += image.rgba[p] + image.rgba[p + 1] + image.rgba[p + 2];
  return static_cast<float>(sum / static_cast<double>(image.rgba.size() / 4 * 3));
}

TEST(Environment, LightsAMetalThatTheAmbientLeavesDark) {
  const fs::path dir = freshDir("environment-metal");
  const RunResult dark = lightpack({"render", "examples/materials.json", "-o", (dir / "dark.pfm").string(), "--size", "160x90",
                                    "--environment", "none"});
  ASSERT_EQ(dark.exitCode, 0) << dark.output;
  const RunResult lit = lightpack({"render", "examples/materials.json", "-o", (dir / "lit.pfm").string(), "--size", "160x90",
                                   "--environment", "neutral"});
  ASSERT_EQ(lit.exitCode, 0) << lit.output;
  EXPECT_NE(lit.output.find("environment neutral"), std::string::npos) << lit.output;
  // The top-right sphere (metallic 1, roughness 0.05): its centre reflects the studio.
  const Image before = readPfm(dir / "dark.pfm"), after = readPfm(dir / "lit.pfm");
  const float* b = before.pixel(117, 12);
  const float* a = after.pixel(117, 12);
  EXPECT_GT(a[1], b[1] + 0.1f) << "before " << b[1] << ", after " << a[1];
}

TEST(Environment, ASecondRunReadsTheCacheAndACorruptEntryIsFilteredAgain) {
  const fs::path dir = freshDir("environment-cache");
  const std::string cache = "LIGHTPACK_CACHE_DIR=" + (dir / "cache").string();
  writeTinyHdr(dir / "tiny.hdr");
  std::vector<std::string> pictures;
  for (int run = 0; run < 3; ++run) {
    const fs::path out = dir / (std::to_string(run) + ".pfm");
    const RunResult r = lightpack({"render", "examples/four-lights.json", "-o", out.string(), "--size", "64x36",
                                   "--environment", (dir / "tiny.hdr").string()}, kSource, cache);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const char* expected = run == 1 ? "read from the cache" : "prefiltered in";
    EXPECT_NE(r.output.find(expected), std::string::npos) << "run " << run << ": " << r.output;
    pictures.push_back(readBytes(out));
    if (run == 1) {  // corrupt the entry: the next run must notice and filter again
      for (const auto& entry : fs::directory_iterator(dir / "cache" / "environments")) {
        fs::resize_file(entry.path(), fs::file_size(entry.path()) - 100);
      }
    }
  }
  EXPECT_TRUE(pictures[0] == pictures[1]) << "the cached maps draw another picture";
  EXPECT_TRUE(pictures[0] == pictures[2]);
}

TEST(Environment, AGltfFileWithNoLightsGetsTheNeutralStudio) {
  const fs::path dir = freshDir("environment-gltf");
  const RunResult r = lightpack({"render", "tests/gltf/published/TextureTransformTest/TextureTransformTest.gltf", "-o",
                                 (dir / "t.png").string(), "--size", "64x64"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("has no lights; lit by the neutral studio environment"), std::string::npos) << r.output;
  const RunResult dark = lightpack({"render", "tests/gltf/published/TextureTransformTest/TextureTransformTest.gltf", "-o",
                                    (dir / "d.pfm").string(), "--size", "64x64", "--no-default-lights"});
  ASSERT_EQ(dark.exitCode, 0) << dark.output;
  EXPECT_EQ(dark.output.find("environment neutral"), std::string::npos) << dark.output;
  EXPECT_EQ(meanOf(readPfm(dir / "d.pfm")), 0.0f);
}

// --background none leaves a PNG's empty pixels transparent, for compositing; the default
// (blurred) draws the environment there.
TEST(Environment, ABackgroundOfNoneIsTransparentInPng) {
  const fs::path dir = freshDir("environment-background");
  for (const char* background : {"none", "blurred"}) {
    const fs::path out = dir / (std::string(background) + ".png");
    const RunResult r = lightpack({"render", "examples/environment.json", "-o", out.string(), "--size", "96x54",
                                   "--background", background});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const Image image = readPng8(out);
    const float* corner = image.pixel(2, 2);  // above the floor: nothing but the background
    if (std::string(background) == "none") {
      EXPECT_EQ(corner[3], 0.0f);
      EXPECT_EQ(image.pixel(48, 30)[3], 1.0f) << "a sphere is opaque";
    } else {
      EXPECT_EQ(corner[3], 1.0f);
      EXPECT_GT(corner[1], 0.3f) << "the studio's grey";
    }
  }
}

TEST(Environment, BadPanoramasAndSettingsAreRefusedWithTheirName) {
  const fs::path dir = freshDir("environment-bad");
  std::ofstream(dir / "cut.hdr", std::ios::binary) << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 4\n\x40\x60";
  std::ofstream(dir / "sky.png") << "not a panorama";
  struct Case {
    std::vector<std::string> options;
    int exitCode;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"--environment", (dir / "cut.hdr").string()}, 1, "cut.hdr: corrupt or truncated Radiance HDR"},
      {{"--environment", (dir / "sky.png").string()}, 1, "sky.png: an environment is a .hdr or .exr panorama"},
      {{"--environment", (dir / "none.hdr").string()}, 1, "none.hdr: no such environment"},
      {{"--environment-intensity", "2"}, 2, "need an environment"},
      {{"--environment", "neutral", "--environment-intensity", "-1"}, 2, "--environment-intensity"},
      {{"--environment", "neutral", "--background", "fog"}, 2, "--background"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args{"render", "examples/four-lights.json", "-o", (dir / "x.png").string(), "--size", "32x18"};
    args.insert(args.end(), c.options.begin(), c.options.end());
    const RunResult r = lightpack(args);
    EXPECT_EQ(r.exitCode, c.exitCode) << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "x.png"));
  }
}

TEST(Environment, TheSceneKeyIsReadValidatedAndWrittenBack) {
  const fs::path dir = freshDir("environment-scene");
  writeTinyHdr(dir / "sky.hdr");
  std::ofstream(dir / "scene.json") << R"({"environment": {"file": "sky.hdr", "intensity": 2, "rotation": 90},
    "lights": [], "objects": [{"mesh": "sphere"}]})";
  const RunResult ok = lightpack({"validate", "scene.json"}, dir);
  EXPECT_EQ(ok.exitCode, 0) << ok.output;
  const RunResult render = lightpack({"render", "scene.json", "-o", "s.png", "--size", "32x18"}, dir);
  EXPECT_EQ(render.exitCode, 0) << render.output;
  EXPECT_EQ(render.output.find("default rig"), std::string::npos) << "an environment lights the scene: " << render.output;
  // convert keeps it in extras.lightpack, says what other viewers do, and lightpack reads it back.
  const RunResult converted = lightpack({"convert", "scene.json", "scene.glb"}, dir);
  EXPECT_EQ(converted.exitCode, 0) << converted.output;
  EXPECT_NE(converted.output.find("the environment \"sky.hdr\" is a viewer setting"), std::string::npos) << converted.output;
  const RunResult glb = lightpack({"render", "scene.glb", "-o", "g.png", "--size", "32x18"}, dir);
  EXPECT_EQ(glb.exitCode, 0) << glb.output;
  EXPECT_NE(glb.output.find("environment sky.hdr"), std::string::npos) << glb.output;
  std::ofstream(dir / "bad.json") << R"({"environment": {"file": "gone.hdr", "intensity": -1, "rotaton": 3}})";
  const RunResult bad = lightpack({"validate", "bad.json"}, dir);
  EXPECT_EQ(bad.exitCode, 1) << bad.output;
  EXPECT_NE(bad.output.find("environment.rotaton is an unknown key"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("environment.intensity -1 must be a finite number ≥ 0"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("environment.file \"gone.hdr\" is not a file"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace lightpack
