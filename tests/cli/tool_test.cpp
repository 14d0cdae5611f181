// The windowed tools (explorers and viewer) driven with no person, under Xvfb on llvmpipe:
// screenshots, --set, --plot-csv against the CPU reference, and the viewer's save round trip.
#include "run_lightpack.hpp"

#include "lightpack/image_io.hpp"
#include "lightpack/packing.hpp"
#include "lightpack/shading.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <array>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace lightpack {
namespace {

using clitest::freshDir;
using clitest::kSource;
using clitest::readBytes;
using clitest::RunResult;
namespace fs = std::filesystem;
using Json = nlohmann::json;

RunResult tool(const std::vector<std::string>& args, const fs::path& cwd = kSource) {
  return clitest::lightpack(args, cwd, XVFB_RUN);  // tests/tools/with_xvfb.sh XVFB
}

// The JSON line --print-view wrote.
Json viewOf(const std::string& output) {
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("{\"view\"", 0) == 0) return Json::parse(line);
  }
  ADD_FAILURE() << "no --print-view line in:\n" << output;
  return {};
}

// The screenshot pixel (row 0 at the top) where `world` appears in the 3D view.
glm::ivec2 pixelOf(const Json& view, glm::vec3 world) {
  const auto v = [](const Json& j) { return glm::vec3(j[0].get<float>(), j[1].get<float>(), j[2].get<float>()); };
  const Json& c = view["camera"];
  const glm::ivec4 rect{view["view"][0].get<int>(), view["view"][1].get<int>(), view["view"][2].get<int>(),
                        view["view"][3].get<int>()};
  const int windowHeight = view["window"][1].get<int>();
  const glm::mat4 viewProj =
      glm::perspective(glm::radians(c["fovY"].get<float>()), float(rect.z) / float(rect.w), c["near"].get<float>(),
                       c["far"].get<float>()) *
      glm::lookAt(v(c["position"]), v(c["target"]), v(c["up"]));
  const glm::vec4 clip = viewProj * glm::vec4(world, 1);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  const float x = float(rect.x) + (ndc.x * 0.5f + 0.5f) * float(rect.z);
  const float yUp = float(rect.y) + (ndc.y * 0.5f + 0.5f) * float(rect.w);
  return {static_cast<int>(x), windowHeight - 1 - static_cast<int>(yUp)};
}

TEST(Tools, EachToolDrawsFramesAndWritesANonBlankScreenshot) {
  const fs::path dir = freshDir("tools-screenshots");
  const std::vector<std::vector<std::string>> tools = {
      {"explore", "attenuation"}, {"explore", "spotlight"}, {"view", "examples/four-lights.json"}};
  for (std::size_t t = 0; t < tools.size(); ++t) {
    const fs::path shot = dir / (std::to_string(t) + ".png");
    std::vector<std::string> args = tools[t];
    args.insert(args.end(), {"--frames", "3", "--screenshot", shot.string()});
    const RunResult run = tool(args);
    ASSERT_EQ(run.exitCode, 0) << testing::PrintToString(args) << "\n" << run.output;
    const Image image = readPng8(shot);
    EXPECT_EQ(image.width, 1280);
    EXPECT_EQ(image.height, 720);
    std::set<std::uint32_t> colours;
    for (std::size_t p = 0; p < image.rgba.size(); p += 4) {
      colours.insert(static_cast<std::uint32_t>(image.rgba[p] * 255) << 16 |
                     static_cast<std::uint32_t>(image.rgba[p + 1] * 255) << 8 | static_cast<std::uint32_t>(image.rgba[p + 2] * 255));
    }
    EXPECT_GT(colours.size(), 200u) << tools[t][0] << ": the screenshot looks blank";
  }
}

// The spotlight explorer's floor at angle θ from the spot's axis: the spot sits at (0, 4, 0)
// pointing down, so the point (4 tan θ, 0, 0). Its expected colour comes from the CPU reference
// with the explorer's documented scene values.
glm::vec3 expectedFloor(float outerAngle, float innerAngle, float thetaDegrees) {
  const glm::vec3 p{4 * std::tan(glm::radians(thetaDegrees)), 0, 0};
  const PackedLight light = pack(Light::spot({0, 4, 0}, {0, -1, 0}).withColor({1, 0.95f, 0.85f})
                                     .withOuterAngle(outerAngle).withInnerAngle(innerAngle));
  return shade({p, {0, 1, 0}, {1, 1, 1}}, {0, 8, 9}, blinnPhong(glm::vec3(0.85f), glm::vec3(0.2f), 32),
               glm::vec3(0.02f), {&light, 1});
}

// view --variant shows a glTF file's material variant (the corpus file: left quad blue under
// "blue", the right one green throughout); an unknown one is a usage error.
TEST(Tools, ViewerShowsAMaterialVariant) {
  const fs::path shot = freshDir("tools-variant") / "blue.png";
  const RunResult run = tool({"view", "tests/gltf/corpus/materials-variants.gltf", "--variant", "blue", "--frames", "2",
                              "--screenshot", shot.string(), "--print-view"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const Json view = viewOf(run.output);
  const Image image = readPng8(shot);
  // The view's left and right quarters, halfway up (the file's orthographic camera shows x in [-2, 2]).
  const int x = view["view"][0].get<int>(), w = view["view"][2].get<int>(), y = view["window"][1].get<int>() / 2;
  const glm::ivec2 left{x + w / 4, y}, right{x + 3 * w / 4, y};
  EXPECT_GT(image.pixel(left.x, left.y)[2], 0.5f) << "blue";
  EXPECT_LT(image.pixel(left.x, left.y)[0], 0.1f);
  EXPECT_GT(image.pixel(right.x, right.y)[1], 0.5f) << "green";
  const RunResult wrong = tool({"view", "tests/gltf/corpus/materials-variants.gltf", "--variant", "red", "--frames", "1"});
  EXPECT_EQ(wrong.exitCode, 2) << wrong.output;
  EXPECT_NE(wrong.output.find("--variant red: no such variant"), std::string::npos) << wrong.output;
}

TEST(Tools, SetChangesWhatTheSpotlightExplorerDraws) {
  const fs::path dir = freshDir("tools-set");
  for (const float outer : {25.0f, 40.0f}) {
    const fs::path shot = dir / ("outer" + std::to_string(int(outer)) + ".png");
    const RunResult run = tool({"explore", "spotlight", "--frames", "2", "--screenshot", shot.string(), "--print-view",
                                "--set", "outerAngle=" + std::to_string(outer), "--set", "innerAngle=10"});
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const Json view = viewOf(run.output);
    const Image image = readPng8(shot);
    for (const float theta : {15.0f, 32.0f}) {  // inside both cones; inside only the 40° one
      const glm::ivec2 px = pixelOf(view, {4 * std::tan(glm::radians(theta)), 0, 0});
      const glm::vec3 expected = expectedFloor(outer, 10, theta);
      const bool lit = expected.x > 0.1f;
      EXPECT_EQ(lit, theta < outer) << "the reference itself disagrees with the cone";
      for (int c = 0; c < 3; ++c) {
        const float shown = image.pixel(px.x, px.y)[c] * 255;
        EXPECT_NEAR(shown, linearToSrgb8(expected[c]), 4.0f)
            << "outer " << outer << ", " << theta << "° from the axis, pixel (" << px.x << ", " << px.y << ")";
      }
    }
  }
}

std::vector<std::vector<std::string>> readCsv(const fs::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(readBytes(path));
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

TEST(Tools, AttenuationPlotEqualsTheCpuReferenceAtEverySample) {
  const fs::path csv = freshDir("tools-csv") / "attenuation.csv";
  const RunResult run = tool({"explore", "attenuation", "--frames", "1", "--plot-csv", csv.string(), "--set", "A0=0.5",
                              "--set", "A1=0.2", "--set", "A2=0.05", "--set", "range=20", "--set", "maxDistance=40"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto rows = readCsv(csv);
  ASSERT_EQ(rows.size(), 258u);  // header + 257 samples
  EXPECT_EQ(rows[0], (std::vector<std::string>{"distance", "f", "unclamped", "rebased", "gltf"}));
  const Light light = Light::point({0, 1, 0}).withAttenuation(0.5f, 0.2f, 0.05f).withRange(20);
  const PackedLight packed = pack(light);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const float d = std::stof(rows[i][0]);
    EXPECT_FLOAT_EQ(d, 40.0f * float(i - 1) / 256.0f);
    // By hand: the clamp and Horner's polynomial, and the rebase with fr = f(20) = 1 / 24.5.
    const double unclamped = 1.0 / (0.05 * d * d + 0.2 * d + 0.5);
    const double f = std::min(1.0, unclamped);
    const double fr = 1.0 / 24.5;
    EXPECT_NEAR(std::stod(rows[i][1]), f, 1e-6 * f + 1e-9) << "d = " << d;
    EXPECT_NEAR(std::stod(rows[i][2]), unclamped, 1e-6 * unclamped) << "d = " << d;
    EXPECT_NEAR(std::stod(rows[i][3]), std::max(0.0, (f - fr) / (1 - fr)), 1e-6) << "d = " << d;
    EXPECT_EQ(std::stof(rows[i][3]), distanceFactor(packed, d)) << "the shader's own function, exactly";
    // glTF's falloff of the same range, by hand: max(d², 1e-4)⁻¹ · clamp(1 − (d / 20)⁴, 0, 1).
    const double gltf = std::clamp(1 - std::pow(d / 20.0, 4), 0.0, 1.0) / std::max(double(d) * d, 1e-4);
    EXPECT_NEAR(std::stod(rows[i][4]), gltf, 1e-5 * gltf + 1e-7) << "d = " << d;
  }
}

TEST(Tools, AttenuationPresetsRescaleThePlotToTheirRange) {
  const fs::path csv = freshDir("tools-csv-preset") / "preset.csv";
  const RunResult run = tool({"explore", "attenuation", "--frames", "1", "--plot-csv", csv.string(), "--set", "preset=7"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto rows = readCsv(csv);
  EXPECT_FLOAT_EQ(std::stof(rows.back()[0]), 7.0f) << "the plot ends at the preset's range";
  EXPECT_NEAR(std::stod(rows.back()[1]), 1.0 / (1.8 * 49 + 0.7 * 7 + 1), 1e-6);  // (1, 0.7, 1.8) at d = 7
}

TEST(Tools, SpotlightPlotEqualsTheCpuReferenceAtEverySample) {
  const fs::path csv = freshDir("tools-csv-spot") / "spot.csv";
  const RunResult run = tool({"explore", "spotlight", "--frames", "1", "--plot-csv", csv.string(), "--set",
                              "outerAngle=40", "--set", "innerAngle=10"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto rows = readCsv(csv);
  ASSERT_EQ(rows.size(), 362u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"angle", "spotF", "gltf"}));
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double angle = std::stod(rows[i][0]);
    EXPECT_NEAR(angle, 0.25 * double(i - 1), 1e-5);
    const double c = std::cos(angle * M_PI / 180), cosOuter = std::cos(40 * M_PI / 180), cosInner = std::cos(10 * M_PI / 180);
    const double expected = std::clamp((c - cosOuter) / (cosInner - cosOuter), 0.0, 1.0);
    EXPECT_NEAR(std::stod(rows[i][1]), expected, 2e-5) << angle << "°";
    EXPECT_NEAR(std::stod(rows[i][2]), expected * expected, 4e-5) << angle << "° (glTF's squared ramp)";
  }
}

// Design by distance through --set: the plotted curves meet the goal (checked on the samples
// that fall on d1, d2, d3), and a goal no terms can meet is a usage error naming the reason.
TEST(Tools, AttenuationDesignByDistance) {
  const fs::path csv = freshDir("tools-csv-design") / "design.csv";
  const RunResult run = tool({"explore", "attenuation", "--frames", "1", "--plot-csv", csv.string(), "--set",
                              "design=2,5,100", "--set", "maxDistance=128"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto rows = readCsv(csv);  // a sample every 0.5: d = 2, 5, 100 are rows 5, 11, 201
  ASSERT_EQ(rows[0][3], "rebased") << "d3 sets the range";
  EXPECT_EQ(std::stof(rows[5][0]), 2.0f);
  EXPECT_NEAR(std::stod(rows[5][3]), 1, 1e-6) << "full until d1";
  EXPECT_LT(std::stod(rows[6][3]), 1) << "and no further";
  EXPECT_NEAR(std::stod(rows[11][3]), 0.5, 1e-6) << "half at d2, after the range's rebase";
  EXPECT_NEAR(std::stod(rows[201][1]), 1.0 / 256, 1e-8) << "f = 1/256 at d3";
  EXPECT_EQ(std::stod(rows[201][3]), 0) << "where the range ends the light";

  const RunResult tooSoon = tool({"explore", "attenuation", "--frames", "1", "--set", "design=2,2.5"});
  EXPECT_EQ(tooSoon.exitCode, 2) << tooSoon.output;
  EXPECT_NE(tooSoon.output.find("--set design=2,2.5: attenuation design: half at 2.5 comes too soon after full until 2"),
            std::string::npos) << tooSoon.output;
  const RunResult darkTooSoon = tool({"explore", "attenuation", "--frames", "1", "--set", "design=2,5,40"});
  EXPECT_EQ(darkTooSoon.exitCode, 2) << darkTooSoon.output;
  EXPECT_NE(darkTooSoon.output.find("f reaches 1/256 between 73.49 (A1 = 0) and 773"), std::string::npos) << darkTooSoon.output;
}

TEST(Tools, SpotlightDesignByAngle) {
  const fs::path csv = freshDir("tools-csv-spot-design") / "design.csv";
  const RunResult run = tool({"explore", "spotlight", "--frames", "1", "--plot-csv", csv.string(), "--set", "design=25,30"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const auto rows = readCsv(csv);  // a sample every quarter degree: 25° and 30° are rows 101 and 121
  EXPECT_NEAR(std::stod(rows[101][1]), 0.5, 1e-5) << "half at 25°";
  EXPECT_NEAR(std::stod(rows[121][1]), 0, 1e-5) << "dark beyond 30°";
  EXPECT_GT(std::stod(rows[120][1]), 0);
  const RunResult narrow = tool({"explore", "spotlight", "--frames", "1", "--set", "design=20,30"});
  EXPECT_EQ(narrow.exitCode, 2) << narrow.output;
  EXPECT_NE(narrow.output.find("half at 20° is too close to the axis for dark beyond 30°"), std::string::npos) << narrow.output;
}

fs::path copyFourLights(const std::string& name) {
  const fs::path dir = freshDir(name);
  fs::copy(kSource / "examples/four-lights.json", dir / "scene.json");
  fs::copy(kSource / "examples/textures", dir / "textures");
  fs::copy(kSource / "examples/models", dir / "models");
  return dir;
}

Json readJson(const fs::path& path) { return Json::parse(readBytes(path)); }

TEST(Tools, ViewerSavesExactlyTheEditAndNothingElse) {
  const fs::path dir = copyFourLights("viewer-save");
  const Json before = readJson(dir / "scene.json");
  const RunResult run = tool({"view", "scene.json", "--frames", "2", "--set", "lights[1].intensity=5", "--set",
                              "lights[2].color=0,0,1", "--save"}, dir);
  ASSERT_EQ(run.exitCode, 0) << run.output;
  Json expected = before;
  expected["lights"][1]["intensity"] = 5;
  expected["lights"][2]["color"] = Json::array({0, 0, 1});
  EXPECT_EQ(readJson(dir / "scene.json"), expected);
  const RunResult check = clitest::lightpack({"validate", "scene.json"}, dir);
  EXPECT_EQ(check.exitCode, 0) << check.output;
}

// The viewer's shadow toggle is the light's `shadow` (saved as the scene format writes it), and
// its debug view shows the maps: grey layers where the scene was.
TEST(Tools, ViewerTogglesShadowsAndShowsTheirMaps) {
  const fs::path dir = copyFourLights("viewer-shadows");
  const RunResult toggled = tool({"view", "scene.json", "--frames", "2", "--set", "lights[1].shadow=true", "--save"}, dir);
  ASSERT_EQ(toggled.exitCode, 0) << toggled.output;
  EXPECT_EQ(readJson(dir / "scene.json")["lights"][1]["shadow"], true);
  std::array<Image, 2> shots;
  for (int maps = 0; maps < 2; ++maps) {
    const fs::path shot = dir / (maps ? "maps.png" : "scene.png");
    std::vector<std::string> args = {"view", "scene.json", "--frames", "2", "--screenshot", shot.string()};
    if (maps) args.push_back("--shadow-maps");
    const RunResult run = tool(args, dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    shots[static_cast<std::size_t>(maps)] = readPng8(shot);
  }
  // The spot's one layer fills the 3D view's top-left 256 pixels: greys (r = g = b) of many
  // values, where the scene view shows colour.
  const Json view = viewOf(tool({"view", "scene.json", "--frames", "1", "--print-view"}, dir).output);
  const int left = view["view"][0].get<int>();
  std::set<int> greys;
  int coloured = 0;
  for (int y = 8; y < 248; y += 4) {
    for (int x = left + 8; x < left + 248; x += 4) {
      const float* m = shots[1].pixel(x, y);
      if (m[0] == m[1] && m[1] == m[2]) greys.insert(static_cast<int>(m[0] * 255));
      const float* s = shots[0].pixel(x, y);
      coloured += !(s[0] == s[1] && s[1] == s[2]);
    }
  }
  EXPECT_GT(greys.size(), 20u) << "the shadow-map view shows no depth layer";
  EXPECT_GT(coloured, 100) << "the scene view there should be the coloured scene";
}

// The viewer anti-aliases its 3D view as render does (4 samples by default): against --samples 1
// only edge pixels change, and some do; a count the GL does not offer is a usage error.
TEST(Tools, ViewerAntiAliasesItsViewWithTheSamplesAsked) {
  const fs::path dir = freshDir("viewer-samples");
  std::array<Image, 2> shots;
  for (int i = 0; i < 2; ++i) {
    const fs::path shot = dir / (i ? "four.png" : "one.png");
    const RunResult run = tool({"view", "examples/shadows.json", "--frames", "2", "--samples", i ? "4" : "1",
                                "--screenshot", shot.string()});
    ASSERT_EQ(run.exitCode, 0) << run.output;
    shots[static_cast<std::size_t>(i)] = readPng8(shot);
  }
  const Json view = viewOf(tool({"view", "examples/shadows.json", "--frames", "1", "--print-view"}).output);
  const int left = view["view"][0].get<int>(), width = view["view"][2].get<int>(), height = view["view"][3].get<int>();
  long changed = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = left; x < left + width; ++x) {
      const float* a = shots[0].pixel(x, y);
      const float* b = shots[1].pixel(x, y);
      changed += a[0] != b[0] || a[1] != b[1] || a[2] != b[2];
    }
  }
  const long pixels = static_cast<long>(width) * height;
  EXPECT_GT(changed, pixels / 1000) << "4 samples drew what 1 sample did";
  EXPECT_LT(changed, pixels / 20) << "more than the edges changed";
  const RunResult refused = tool({"view", "examples/shadows.json", "--frames", "1", "--samples", "3"});
  EXPECT_EQ(refused.exitCode, 2) << refused.output;
  EXPECT_NE(refused.output.find("--samples: this GL offers 1"), std::string::npos) << refused.output;
}

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The viewer edits the environment as every setting (--set drives what its panel does) and saves
// only that: the rotation turns the picture, the file keeps every other line.
TEST(Tools, ViewerEditsTheEnvironmentAndSavesOnlyTheEdit) {
  const fs::path dir = freshDir("viewer-environment");
  fs::copy(kSource / "examples/environment.json", dir / "scene.json");
  const std::string before = readBytes(dir / "scene.json");
  std::array<Image, 2> shots;
  for (int turned = 0; turned < 2; ++turned) {
    const fs::path shot = dir / (turned ? "turned.png" : "plain.png");
    std::vector<std::string> args{"view", "scene.json", "--frames", "2", "--screenshot", shot.string()};
    if (turned) args.insert(args.end(), {"--set", "environment.rotation=150", "--save"});
    const RunResult run = tool(args, dir);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    shots[static_cast<std::size_t>(turned)] = readPng8(shot);
  }
  EXPECT_NE(shots[0].rgba, shots[1].rgba) << "turning the environment changed nothing";
  const Json saved = readJson(dir / "scene.json");
  EXPECT_EQ(saved["environment"]["rotation"], 150);
  const std::vector<std::string> a = linesOf(before), b = linesOf(readBytes(dir / "scene.json"));
  ASSERT_EQ(a.size(), b.size());
  int changed = 0;
  for (std::size_t i = 0; i < a.size(); ++i) changed += a[i] != b[i];
  EXPECT_EQ(changed, 1) << readBytes(dir / "scene.json");
}


// The README's promise, "only what changed": stage.json's one-line-per-light layout survives an
// edit; every line but the edited one is byte-identical, and so is the camera's once --set moves it.
TEST(Tools, ViewerSaveChangesOnlyTheEditedLines) {
  const fs::path dir = freshDir("viewer-bytes");
  fs::copy(kSource / "examples/stage.json", dir / "scene.json");
  fs::copy(kSource / "examples/textures", dir / "textures");
  fs::copy(kSource / "examples/models", dir / "models");
  const std::vector<std::string> before = linesOf(readBytes(dir / "scene.json"));
  const RunResult run = tool({"view", "scene.json", "--frames", "2", "--set", "lights[1].intensity=6", "--set",
                              "camera.position=0,9,18", "--save"}, dir);
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const std::vector<std::string> after = linesOf(readBytes(dir / "scene.json"));
  ASSERT_EQ(after.size(), before.size()) << readBytes(dir / "scene.json");
  std::vector<std::size_t> changed;
  for (std::size_t i = 0; i < before.size(); ++i) {
    if (after[i] != before[i]) changed.push_back(i);
  }
  // Line 2 holds the camera's position; line 8 the second light's intensity.
  ASSERT_EQ(changed, (std::vector<std::size_t>{1, 8})) << readBytes(dir / "scene.json");
  EXPECT_NE(after[1].find("\"position\": [0, 9, 18]"), std::string::npos) << after[1];
  EXPECT_NE(after[8].find("\"intensity\": 6,"), std::string::npos) << after[8];
  const Json saved = readJson(dir / "scene.json");
  EXPECT_EQ(saved["camera"]["position"], Json::array({0, 9, 18}));
  EXPECT_EQ(saved["lights"][1]["intensity"], 6);
}

// --save-as into another folder rewrites the relative asset paths so they still find the files
// (the saved scene validates from where it is); a folder the paths would have to climb out of
// (scene paths stay inside their folder) is refused with a message, and nothing is written.
TEST(Tools, ViewerSaveAsRebasesRelativePathsOrRefuses) {
  const fs::path dir = copyFourLights("viewer-rebase/project");
  fs::remove(dir / "../copy.json");  // from an earlier run
  const RunResult up = tool({"view", "scene.json", "--frames", "1", "--set", "lights[0].intensity=2", "--save-as",
                             "../copy.json"}, dir);
  ASSERT_EQ(up.exitCode, 0) << up.output;
  const std::string saved = readBytes(dir / "../copy.json");
  EXPECT_NE(saved.find("\"project/textures/bricks.png\""), std::string::npos) << saved;
  EXPECT_NE(saved.find("\"project/models/torus.obj\""), std::string::npos) << saved;
  const RunResult check = clitest::lightpack({"validate", "copy.json"}, dir / "..");
  EXPECT_EQ(check.exitCode, 0) << check.output;
  EXPECT_EQ(readJson(dir / "../copy.json")["lights"][0]["intensity"], 2);

  fs::create_directories(dir / "deeper");
  const RunResult down = tool({"view", "scene.json", "--frames", "1", "--set", "lights[0].intensity=2", "--save-as",
                               "deeper/copy.json"}, dir);
  EXPECT_EQ(down.exitCode, 1) << down.output;
  EXPECT_NE(down.output.find("lightpack view: not saved: materials.brick.texture \"textures/bricks.png\" would have "
                             "to leave the folder deeper"), std::string::npos) << down.output;
  EXPECT_TRUE(fs::is_empty(dir / "deeper"));
}

TEST(Tools, ViewerRefusesAnInvalidEditWithItsMessage) {
  const fs::path dir = copyFourLights("viewer-invalid");
  const std::string before = readBytes(dir / "scene.json");
  const RunResult run = tool({"view", "scene.json", "--frames", "1", "--set", "lights[0].intensity=-1", "--save"}, dir);
  EXPECT_EQ(run.exitCode, 1) << run.output;  // a value that breaks a rule: bad input
  EXPECT_NE(run.output.find("lightpack view: --set lights[0].intensity=-1: lights[0].intensity -1 is negative"),
            std::string::npos) << run.output;
  EXPECT_EQ(readBytes(dir / "scene.json"), before);
  // A name the scene does not have: a usage error, as the explorers' unknown controls are.
  const RunResult unknown = tool({"view", "scene.json", "--frames", "1", "--set", "lights[9].intensity=1"}, dir);
  EXPECT_EQ(unknown.exitCode, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("lightpack view: --set lights[9].intensity: lights has no element 9"), std::string::npos)
      << unknown.output;
  const RunResult bogus = tool({"view", "scene.json", "--frames", "1", "--set", "bogus=1"}, dir);
  EXPECT_EQ(bogus.exitCode, 2) << bogus.output;
  EXPECT_NE(bogus.output.find("lightpack view: --set bogus: bogus is an unknown key; a scene takes camera"),
            std::string::npos) << bogus.output;
}

TEST(Tools, ViewerNeverLosesChangesSilently) {
  const fs::path dir = copyFourLights("viewer-unsaved");
  const std::string before = readBytes(dir / "scene.json");
  const RunResult run = tool({"view", "scene.json", "--frames", "1", "--set", "lights[0].intensity=2"}, dir);
  EXPECT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("has changes that were not saved"), std::string::npos) << run.output;
  EXPECT_EQ(readBytes(dir / "scene.json"), before);
  // --save-as leaves the original alone and writes the edit elsewhere.
  const RunResult saveAs = tool({"view", "scene.json", "--frames", "1", "--set", "ambient=0.1,0.1,0.1", "--save-as",
                                 "copy.json"}, dir);
  EXPECT_EQ(saveAs.exitCode, 0) << saveAs.output;
  EXPECT_EQ(readBytes(dir / "scene.json"), before);
  EXPECT_EQ(readJson(dir / "copy.json")["ambient"], Json::array({0.1, 0.1, 0.1}));
}

TEST(Tools, ExplorersRejectBadSettings) {
  const RunResult inner = tool({"explore", "spotlight", "--frames", "1", "--set", "innerAngle=50"});
  EXPECT_EQ(inner.exitCode, 1) << inner.output;
  EXPECT_NE(inner.output.find("light 0: innerAngle 50° is larger than outerAngle 30°"), std::string::npos) << inner.output;
  const RunResult unknown = tool({"explore", "attenuation", "--frames", "1", "--set", "A3=1"});
  EXPECT_EQ(unknown.exitCode, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("--set A3: unknown control"), std::string::npos) << unknown.output;
  const RunResult malformed = tool({"explore", "attenuation", "--frames", "1", "--set", "A0"});
  EXPECT_EQ(malformed.exitCode, 2) << malformed.output;
  // Screenshots are PNG data: a name promising another format is refused before the window opens.
  const fs::path dir = clitest::freshDir("screenshot-jpg");
  const RunResult jpg = tool({"explore", "spotlight", "--frames", "1", "--screenshot", (dir / "x.jpg").string()});
  EXPECT_EQ(jpg.exitCode, 2) << jpg.output;
  EXPECT_NE(jpg.output.find("lightpack explore: --screenshot " + (dir / "x.jpg").string() +
                            ": screenshots are PNG files; name it .png"), std::string::npos) << jpg.output;
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace lightpack
