// lightpack render's views and batches as a user runs them: a glTF file's cameras (--camera),
// turntables, manifests and shards (docs/command-line.md#views, #manifests, #shards).
#include "run_lightpack.hpp"

#include "lightpack/gltf.hpp"
#include "lightpack/image_io.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>

namespace lightpack {
namespace {

using clitest::freshDir;
using clitest::lightpack;
using clitest::readBytes;
using clitest::RunResult;
namespace fs = std::filesystem;

const char* kCameras = "tests/gltf/good/cameras.gltf";  // "front" (perspective) and "corner" (orthographic)

double meanDifference(const Image& a, const Image& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) sum += std::abs(a.rgba[i] - b.rgba[i]);
  return sum / static_cast<double>(a.rgba.size());
}

TEST(RenderViews, AGltfFilesCamerasAreImportedInNodeOrder) {
  const LoadedScene loaded = loadGltf(std::string(LIGHTPACK_SOURCE_DIR) + "/" + kCameras);
  ASSERT_EQ(loaded.scene.cameras.size(), 2u);
  EXPECT_EQ(loaded.scene.cameras[0].name, "front");
  EXPECT_EQ(loaded.scene.cameras[1].name, "corner");
  EXPECT_EQ(loaded.scene.cameras[1].type, Camera::Type::Orthographic);
  EXPECT_FLOAT_EQ(loaded.scene.cameras[1].height, 6);  // 2 × ymag
  EXPECT_EQ(loaded.scene.camera, loaded.scene.cameras[0]);  // the scene's camera is the first
}

TEST(RenderViews, CameraAllWritesOnePicturePerCameraAndPicksByIndexOrName) {
  const fs::path dir = freshDir("views-cameras");
  const RunResult all = lightpack({"render", kCameras, "-o", (dir / "{name}-{camera}-{view}.png").string(), "--camera", "all",
                                   "--size", "64x48"});
  ASSERT_EQ(all.exitCode, 0) << all.output;
  EXPECT_TRUE(fs::exists(dir / "cameras-front-0.png") && fs::exists(dir / "cameras-corner-1.png")) << all.output;
  EXPECT_NE(all.output.find("wrote " + (dir / "cameras-corner-1.png").string() + " (64x48"), std::string::npos) << all.output;
  const RunResult batch = lightpack({"render", kCameras, "examples/sun.json", "-o", (dir / "{name}-{view}.png").string(), "--camera",
                                     "all", "--size", "32x24"});
  EXPECT_NE(batch.output.find("rendered 2 of 2 scenes (3 images)"), std::string::npos) << batch.output;
  const RunResult byName = lightpack({"render", kCameras, "-o", (dir / "named.png").string(), "--camera", "corner", "--size", "64x48"});
  const RunResult byIndex = lightpack({"render", kCameras, "-o", (dir / "indexed.png").string(), "--camera", "1", "--size", "64x48"});
  const RunResult plain = lightpack({"render", kCameras, "-o", (dir / "plain.png").string(), "--size", "64x48"});
  ASSERT_EQ(byName.exitCode + byIndex.exitCode + plain.exitCode, 0) << byName.output << byIndex.output << plain.output;
  EXPECT_EQ(readBytes(dir / "named.png"), readBytes(dir / "cameras-corner-1.png"));
  EXPECT_EQ(readBytes(dir / "indexed.png"), readBytes(dir / "cameras-corner-1.png"));
  EXPECT_EQ(readBytes(dir / "plain.png"), readBytes(dir / "cameras-front-0.png"));
  EXPECT_GT(meanDifference(readPng8(dir / "named.png"), readPng8(dir / "plain.png")), 0.01);  // another view indeed
  // What is not there names what is.
  const RunResult three = lightpack({"render", kCameras, "-o", (dir / "x.png").string(), "--camera", "3"});
  EXPECT_EQ(three.exitCode, 1) << three.output;
  EXPECT_NE(three.output.find("--camera 3: the scene has 2 cameras: 0 \"front\", 1 \"corner\""), std::string::npos) << three.output;
  const RunResult typo = lightpack({"render", kCameras, "-o", (dir / "x.png").string(), "--camera", "cornr"});
  EXPECT_NE(typo.output.find("no camera has that name (did you mean \"corner\"?)"), std::string::npos) << typo.output;
  const RunResult unnamed = lightpack({"render", kCameras, "-o", (dir / "x.png").string(), "--camera", "all"});
  EXPECT_EQ(unnamed.exitCode, 2) << unnamed.output;
  EXPECT_NE(unnamed.output.find("several views of a scene need {view} or {camera}"), std::string::npos) << unnamed.output;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
  const RunResult info = lightpack({"info", kCameras});
  EXPECT_NE(info.output.find("cameras (--camera N|NAME|all): 0 \"front\", 1 \"corner\""), std::string::npos) << info.output;
}

TEST(RenderViews, ATurntableTurnsTheCameraAboutItsTarget) {
  const fs::path dir = freshDir("views-turntable");
  const RunResult run = lightpack({"render", "examples/four-lights.json", "-o", (dir / "t-{view}.png").string(), "--turntable", "4",
                                   "--size", "64x36"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const RunResult plain = lightpack({"render", "examples/four-lights.json", "-o", (dir / "plain.png").string(), "--size", "64x36"});
  ASSERT_EQ(plain.exitCode, 0) << plain.output;
  EXPECT_EQ(readBytes(dir / "t-0.png"), readBytes(dir / "plain.png"));  // view 0 is the camera itself
  const Image quarter = readPng8(dir / "t-1.png"), half = readPng8(dir / "t-2.png");
  EXPECT_GT(meanDifference(quarter, readPng8(dir / "plain.png")), 0.01);
  // Half a turn about the vertical through the target mirrors the symmetric floor's checker but
  // not the coloured lights: red (back left) seen from behind is on the right, in front.
  const auto redness = [](const Image& image, int x0, int x1) {
    double sum = 0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = x0; x < x1; ++x) sum += image.pixel(x, y)[0] - image.pixel(x, y)[2];
    }
    return sum;
  };
  const Image front = readPng8(dir / "plain.png");
  EXPECT_GT(redness(front, 0, 32), redness(front, 32, 64));
  EXPECT_GT(redness(half, 32, 64), redness(half, 0, 32));
  // Resuming skips the views already written, one by one.
  fs::remove(dir / "t-3.png");
  const RunResult again = lightpack({"render", "examples/four-lights.json", "-o", (dir / "t-{view}.png").string(), "--turntable",
                                     "4", "--size", "64x36", "--skip-existing"});
  EXPECT_NE(again.output.find("rendered 1 of 1 scenes in"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("wrote " + (dir / "t-3.png").string()), std::string::npos) << again.output;
  EXPECT_EQ(again.output.find("t-1.png"), std::string::npos) << again.output;
}

// A quarter turn is counter-clockwise seen from above: four-lights' camera at (0, 5.5, 9) looking
// at (0, 0.4, 0) goes to (9, 5.5, 0), as a copy of the scene with its camera put there draws it.
TEST(RenderViews, AQuarterTurnIsCounterClockwiseSeenFromAbove) {
  const fs::path dir = freshDir("views-quarter");
  for (const char* item : {"textures", "models"}) fs::copy(fs::path(LIGHTPACK_SOURCE_DIR) / "examples" / item, dir / item, fs::copy_options::recursive);
  std::string scene = readBytes(fs::path(LIGHTPACK_SOURCE_DIR) / "examples/four-lights.json");
  const std::string from = "\"position\": [0, 5.5, 9]";
  ASSERT_NE(scene.find(from), std::string::npos);
  scene.replace(scene.find(from), from.size(), "\"position\": [9, 5.5, 0]");
  std::ofstream(dir / "east.json") << scene;
  const RunResult turned = lightpack({"render", "examples/four-lights.json", "-o", (dir / "t{view}.png").string(), "--turntable", "4",
                                      "--size", "64x36"});
  const RunResult east = lightpack({"render", (dir / "east.json").string(), "-o", (dir / "east.png").string(), "--size", "64x36"});
  ASSERT_EQ(turned.exitCode + east.exitCode, 0) << turned.output << east.output;
  EXPECT_LT(meanDifference(readPng8(dir / "t1.png"), readPng8(dir / "east.png")), 0.5 / 255);  // the same view (but rounding)
  EXPECT_GT(meanDifference(readPng8(dir / "t3.png"), readPng8(dir / "east.png")), 0.01);      // not the other way round
}

TEST(RenderViews, ViewsThatWouldShareAFileFailAndResumingSkipsEachViewThatExists) {
  const fs::path dir = freshDir("views-clash");
  const RunResult clash = lightpack({"render", kCameras, "-o", (dir / "{camera}.png").string(), "--turntable", "3", "--size", "32x24"});
  EXPECT_EQ(clash.exitCode, 1) << clash.output;
  EXPECT_NE(clash.output.find("two of its views would both write " + (dir / "front.png").string()), std::string::npos) << clash.output;
  EXPECT_TRUE(fs::is_empty(dir));
  const std::vector<std::string> single{"render", "examples/sun.json", "-o", (dir / "s-{view}.png").string(), "--size", "32x18",
                                        "--skip-existing"};
  ASSERT_EQ(lightpack(single).exitCode, 0);
  const RunResult again = lightpack(single);
  EXPECT_EQ(again.exitCode, 0) << again.output;
  EXPECT_EQ(again.output.find("wrote"), std::string::npos) << "its one view exists: left out\n" << again.output;
}

// Only the first camera must be valid: a later one with a problem is left out with a warning.
TEST(RenderViews, AnInvalidLaterCameraIsLeftOutNotFatal) {
  const fs::path dir = freshDir("views-bad-camera");
  std::string gltf = readBytes(fs::path(LIGHTPACK_SOURCE_DIR) / kCameras);
  const std::string ymag = "\"ymag\": 3";
  ASSERT_NE(gltf.find(ymag), std::string::npos);
  gltf.replace(gltf.find(ymag), ymag.size(), "\"ymag\": 0");
  std::ofstream(dir / "bad.gltf") << gltf;
  const RunResult run = lightpack({"render", (dir / "bad.gltf").string(), "-o", (dir / "a.png").string(), "--size", "32x24"});
  EXPECT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("cameras[1] height 0 must be greater than 0 (left out: only the first camera must be valid)"), std::string::npos)
      << run.output;
  const RunResult corner = lightpack({"render", (dir / "bad.gltf").string(), "-o", (dir / "b.png").string(), "--camera", "corner"});
  EXPECT_NE(corner.output.find("the scene has 1 camera: 0 \"front\""), std::string::npos) << corner.output;
}

// A manifest of `lines` in `dir`.
fs::path manifest(const fs::path& dir, const std::vector<std::string>& lines, const std::string& name = "jobs.jsonl") {
  const fs::path path = dir / name;
  std::ofstream out(path);
  for (const std::string& line : lines) out << line << "\n";
  return path;
}

TEST(RenderViews, AManifestRendersALineEachWithItsOwnViewSizeAndOptions) {
  const fs::path dir = freshDir("views-manifest");
  const std::string source = LIGHTPACK_SOURCE_DIR;
  const fs::path jobs = manifest(dir, {
      R"({"scene": ")" + source + R"(/examples/four-lights.json", "output": "a.png", "size": "64x36"})",
      "",
      R"({"scene": ")" + source + R"(/examples/four-lights.json", "output": "b.png", "size": "64x36", "turntable": [2, 4]})",
      R"({"scene": ")" + source + "/" + kCameras + R"(", "output": "c.png", "size": "48x32", "camera": "corner", "exposure": 1})",
  });
  const RunResult run = lightpack({"render", "--manifest", jobs.string()});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("rendered 3 of 3 scenes"), std::string::npos) << run.output;
  // Each line is what the same options on the command line draw; outputs are relative to the manifest.
  const RunResult turned = lightpack({"render", "examples/four-lights.json", "-o", (dir / "t{view}.png").string(), "--turntable", "4",
                                      "--size", "64x36"});
  const RunResult corner = lightpack({"render", kCameras, "-o", (dir / "corner.png").string(), "--camera", "corner", "--size", "48x32",
                                      "--exposure", "1"});
  ASSERT_EQ(turned.exitCode + corner.exitCode, 0) << turned.output << corner.output;
  EXPECT_EQ(readBytes(dir / "a.png"), readBytes(dir / "t0.png"));
  EXPECT_EQ(readBytes(dir / "b.png"), readBytes(dir / "t2.png"));
  EXPECT_EQ(readBytes(dir / "c.png"), readBytes(dir / "corner.png"));
}

TEST(RenderViews, AManifestsProblemsAreListedWithTheirLinesBeforeAnythingRenders) {
  const fs::path dir = freshDir("views-manifest-bad");
  const std::string sun = R"("scene": ")" + std::string(LIGHTPACK_SOURCE_DIR) + R"(/examples/sun.json", )";
  const fs::path jobs = manifest(dir, {
      "{" + sun + R"("output": "a.png"})",  // good: it must not render while others are bad
      "{" + sun + R"("output": "b.png", "exposur": 1})",
      "{" + sun.substr(0, sun.size() - 2) + "}",
      "{" + sun + R"("output": "./a.png"})",
      "{" + sun + R"("output": "d.png", "turntable": [4, 4]})",
      "{" + sun + R"("output": "e.png",)",
      "{" + sun + R"("output": "f.png", "toneMap": "bogus"})",
      "{" + sun + R"("output": "g.png", "size": "0x0"})",
      "{" + sun + R"("output": "h.gif"})",
      "{" + sun + R"("output": "i.png", "camera": 4294967296})",
      "{" + sun + R"("output": "j.png", "turntable": [3, 4294967297]})",
  });
  const RunResult run = lightpack({"render", "--manifest", jobs.string()});
  EXPECT_EQ(run.exitCode, 1) << run.output;
  const std::string at = jobs.string() + ":";
  EXPECT_NE(run.output.find(at + "2: unknown key \"exposur\" (did you mean \"exposure\"?)"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find(at + "3: \"output\" is missing"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find(at + "4: \"output\" " + (dir / "./a.png").string() + " is written by an earlier line too"), std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find(at + "5: \"turntable\"'s K must be a whole number from 0 to 3"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find(at + "6: not a JSON object"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find(at + "7: \"toneMap\" \"bogus\" must be"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find(at + "8: \"size\" \"0x0\" must be WxH"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find(at + "9: " + (dir / "h.gif").string() + ": unknown image format"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find(at + "10: \"camera\" (an index) must be a whole number"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find(at + "11: \"turntable\"'s N must be a whole number from 2 to 3600"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir / "a.png"));
  // What only the scene can tell fails its line, named, and the others render.
  const fs::path late = manifest(dir, {"{" + sun + R"("output": "ok.png", "size": "16x9"})", "{" + sun + R"("output": "v.png", "variant": "blue"})"},
                                 "late.jsonl");
  const RunResult lateRun = lightpack({"render", "--manifest", late.string()});
  EXPECT_EQ(lateRun.exitCode, 1) << lateRun.output;
  EXPECT_NE(lateRun.output.find(late.string() + ":2: this line failed:"), std::string::npos) << lateRun.output;
  EXPECT_NE(lateRun.output.find("--variant blue: the scene has no material variants"), std::string::npos) << lateRun.output;
  EXPECT_TRUE(fs::exists(dir / "ok.png"));
  const RunResult both = lightpack({"render", "examples/sun.json", "--manifest", jobs.string()});
  EXPECT_EQ(both.exitCode, 2) << both.output;
}

TEST(RenderViews, ShardsOfABatchPartitionIt) {
  const fs::path dir = freshDir("views-shards");
  std::vector<std::string> lines;
  for (int i = 0; i < 7; ++i) {
    lines.push_back(R"({"scene": ")" + std::string(LIGHTPACK_SOURCE_DIR) + R"(/examples/sun.json", "output": "out-)" +
                    std::to_string(i) + R"(.png", "size": "16x9"})");
  }
  const fs::path jobs = manifest(dir, lines);
  std::set<std::string> seen;
  const auto written = [&](const std::string& shard) {  // the files a shard says it wrote
    const RunResult run = lightpack({"render", "--manifest", jobs.string(), "--shard", shard});
    EXPECT_EQ(run.exitCode, 0) << run.output;
    std::vector<std::string> files;
    for (std::size_t at = run.output.find("wrote "); at != std::string::npos; at = run.output.find("wrote ", at + 1)) {
      files.push_back(fs::path(run.output.substr(at + 6, run.output.find(' ', at + 6) - at - 6)).filename().string());
    }
    return files;
  };
  for (int shard = 0; shard < 3; ++shard) {
    for (const std::string& file : written(std::to_string(shard) + "/3")) EXPECT_TRUE(seen.insert(file).second) << file << " written twice";
  }
  EXPECT_EQ(seen, (std::set<std::string>{"out-0.png", "out-1.png", "out-2.png", "out-3.png", "out-4.png", "out-5.png", "out-6.png"}));
  // A shard count beyond the lines: the I-th line alone, however large N is.
  EXPECT_EQ(written("5/18446744073709551615"), std::vector<std::string>{"out-5.png"});
  for (const char* bad : {"3/3", "1", "-1/3", "1/0", "a/b", "1/3x"}) {
    const RunResult run = lightpack({"render", "--manifest", jobs.string(), "--shard", bad});
    EXPECT_EQ(run.exitCode, 2) << bad << "\n" << run.output;
    EXPECT_NE(run.output.find("must be I/N with 0 <= I < N"), std::string::npos) << run.output;
  }
}

}  // namespace
}  // namespace lightpack
