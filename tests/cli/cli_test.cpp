// The `lightpack` command line, run as a user runs it: exit codes, messages, no partial files,
// golden images, determinism, and a check of the rendered floats that trusts no golden.
#include "test_support.hpp"
#include "run_lightpack.hpp"

#include "lightpack/image_io.hpp"
#include "lightpack/packing.hpp"
#include "lightpack/pbr.hpp"
#include "lightpack/shading.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tinyexr.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>

namespace lightpack {
namespace {

using clitest::freshDir;
using clitest::kSource;
using clitest::lightpack;
using clitest::readBytes;
using clitest::RunResult;
namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Bad input: exit 1 within 5 s, a message naming the problem and the place, no output file.

using BadScene = test_support::FileAndMessage;

class BadSceneTest : public testing::TestWithParam<BadScene> {};

TEST_P(BadSceneTest, RenderExitsOneWithItsMessageAndWritesNothing) {
  const fs::path dir = freshDir(std::string("bad-") + GetParam().file);
  const fs::path out = dir / "out.png";
  const RunResult run = lightpack({"render", GetParam().file, "-o", out.string()}, kSource / "tests/bad_scenes");
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(run.output.find(GetParam().message), std::string::npos) << run.output;
  EXPECT_LT(run.seconds, 5.0);
  EXPECT_TRUE(fs::is_empty(dir)) << "render left a file behind";

  const RunResult check = lightpack({"validate", GetParam().file}, kSource / "tests/bad_scenes");
  EXPECT_EQ(check.exitCode, 1) << check.output;
  EXPECT_NE(check.output.find(GetParam().message), std::string::npos) << check.output;
}

TEST(Cli, ForwardRendererRefusesMoreLightsThanTheUniformBudget) {
  // 1,100 lights need 4,400 vec4 of uniforms; llvmpipe allows 4,096 (GL 3.3 hardware: 256).
  const fs::path dir = freshDir("too-many-lights");
  const RunResult run = lightpack({"render", "too_many_lights.json", "-o", (dir / "out.png").string(), "--renderer",
                                   "forward", "--size", "64x64"}, kSource / "tests/bad_scenes");
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(run.output.find("too_many_lights.json: 1100 lights need"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("GL_MAX_FRAGMENT_UNIFORM_VECTORS"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("clustered renderer"), std::string::npos) << run.output;
  EXPECT_TRUE(fs::is_empty(dir));
  // The same scene renders with the default renderer (auto: clustered above 8 lights).
  const RunResult clustered = lightpack({"render", "too_many_lights.json", "-o", (dir / "out.png").string(),
                                         "--size", "64x64"}, kSource / "tests/bad_scenes");
  EXPECT_EQ(clustered.exitCode, 0) << clustered.output;
  EXPECT_NE(clustered.output.find("clustered renderer"), std::string::npos) << clustered.output;
}

// The end-to-end cases: every rule of the scene reader is tested without the tool in
// tests/unit/bad_scene_test.cpp; these check that the tool exits 1, writes nothing and says it.
INSTANTIATE_TEST_SUITE_P(
    Files, BadSceneTest,
    testing::Values(
        BadScene{"syntax_missing_comma.json", "syntax_missing_comma.json:3:10: syntax error"},
        BadScene{"unknown_light_key.json", "lights[0].outerAngel is an unknown key; did you mean outerAngle?"},
        BadScene{"inner_larger_than_outer.json", "lights[0].innerAngle 35° is larger than outerAngle 30°"},
        BadScene{"camera_target_is_position.json", "camera.target equals position"},
        BadScene{"missing_mesh_file.json", "objects[0].mesh: assets/nothere.obj: no such mesh file"},
        BadScene{"corrupt_png.json", "materials.m.texture: assets/corrupt.png: corrupt PNG"},
        BadScene{"truncated_obj.json", "assets/truncated.obj: face 3 refers to vertex 5 but the file has 4"}),
    [](const testing::TestParamInfo<BadScene>& p) { return test_support::testNameOfFile(p.param.file); });

// One run, every kind: values, missing files and warnings together (not in rounds).
TEST(Cli, ValidateReportsEveryKindOfProblemInOneRun) {
  const RunResult run = lightpack({"validate", "every_kind.json"}, kSource / "tests/bad_scenes");
  EXPECT_EQ(run.exitCode, 1) << run.output;
  for (const char* expected : {"lights[0].intensity -2 is negative", "assets/nothere.obj: no such mesh file",
                               "assets/nothere.png: no such texture file", "warning: every_kind.json: lights[1].outerAngle"}) {
    EXPECT_NE(run.output.find(expected), std::string::npos) << expected << "\n" << run.output;
  }
}

// The explorers' --set: the closest control for a misspelt one, true/false for a switch, and a
// vector as JSON writes it (all checked before a window opens).
TEST(Cli, ExplorerSetNamesTheClosestControlAndTakesJsonValues) {
  const RunResult typo = lightpack({"explore", "spotlight", "--set", "hardEdg=1", "--frames", "1"});
  EXPECT_EQ(typo.exitCode, 2) << typo.output;
  EXPECT_NE(typo.output.find("--set hardEdg: unknown control; did you mean hardEdge?"), std::string::npos) << typo.output;
  // The first two parse; the error is the third's.
  const RunResult values = lightpack({"explore", "spotlight", "--set", "hardEdge=true", "--set", "position=[1, 3, 0]",
                                      "--set", "zzz=1", "--frames", "1"});
  EXPECT_EQ(values.exitCode, 2) << values.output;
  EXPECT_NE(values.output.find("--set zzz: unknown control (design, outerAngle, innerAngle, hardEdge"), std::string::npos) << values.output;
  const RunResult help = lightpack({"explore", "--help"});
  EXPECT_NE(help.output.find("--set controls, attenuation: design, A0, A1, A2"), std::string::npos) << help.output;
}

// --exposure has the scene file's rule: finite, within ±64 EV.
// --timings: every phase of the load and the first frame, whatever the numbers (not checked:
// CI tests do not depend on timing).
TEST(Cli, RenderTimingsNameEveryPhase) {
  const fs::path out = freshDir("timings") / "t.png";
  const RunResult run = lightpack({"render", "examples/showcase.glb", "-o", out.string(), "--size", "64x36", "--timings"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  for (const char* phase : {"read and parse", "decode textures", "import", "build texture arrays", "OpenGL context",
                            "renderer (upload, mipmaps)", "environment", "compile and link programs",
                            "first frame (draw, read back)", "write", "sum"}) {
    EXPECT_NE(run.output.find(std::string("  ") + phase + " "), std::string::npos) << phase << "\n" << run.output;
  }
  const RunResult json = lightpack({"render", "examples/four-lights.json", "-o", out.string(), "--size", "64x36", "--timings"});
  ASSERT_EQ(json.exitCode, 0) << json.output;
  EXPECT_NE(json.output.find("  meshes "), std::string::npos) << json.output;
  EXPECT_NE(json.output.find("textures decoded on"), std::string::npos) << json.output;
}

TEST(Cli, BenchLoadRepeatsThePipeline) {
  const RunResult run = lightpack({"bench", "--load", "examples/showcase.glb", "--frames", "2", "--size", "32x32", "--json"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const nlohmann::json result = nlohmann::json::parse(run.output.substr(run.output.find('{')));
  EXPECT_EQ(result["repeats"], 2);
  for (const char* phase : {"read and parse", "decode textures", "import", "build texture arrays", "renderer (upload, mipmaps)",
                            "compile and link programs", "first frame (draw, read back)"}) {
    EXPECT_TRUE(result["phases"].contains(phase)) << phase << "\n" << run.output;
  }
  EXPECT_EQ(lightpack({"bench", "--load", "no/such.glb", "--frames", "1"}).exitCode, 1);
}

// KHR_materials_variants from the command line: info lists them, render and convert take one,
// an unknown name is a usage error that names the closest.
TEST(Cli, MaterialVariantsAreListedAndSelected) {
  const std::string file = "tests/gltf/corpus/materials-variants.gltf";
  const RunResult info = lightpack({"info", file});
  ASSERT_EQ(info.exitCode, 0) << info.output;
  EXPECT_NE(info.output.find("material variants (--variant NAME): blue, white"), std::string::npos) << info.output;
  EXPECT_NE(lightpack({"info", "examples/showcase.glb"}).output.find("material variants: none"), std::string::npos);
  const fs::path dir = freshDir("variants");
  const RunResult render = lightpack({"render", file, "-o", (dir / "blue.png").string(), "--size", "200x100", "--variant", "blue"});
  ASSERT_EQ(render.exitCode, 0) << render.output;
  const Image blue = readPng8(dir / "blue.png");
  EXPECT_GT(blue.pixel(50, 50)[2], 0.5f);  // the left quad
  EXPECT_LT(blue.pixel(50, 50)[0], 0.1f);
  const RunResult wrong = lightpack({"render", file, "-o", (dir / "x.png").string(), "--variant", "blu"});
  EXPECT_EQ(wrong.exitCode, 2) << wrong.output;
  EXPECT_NE(wrong.output.find("--variant blu: no such variant; did you mean blue? (the scene's: blue, white)"), std::string::npos)
      << wrong.output;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
  // convert --variant: "white" becomes the default, and both variants stay in the file.
  const RunResult convert = lightpack({"convert", file, (dir / "white.glb").string(), "--variant", "white"});
  ASSERT_EQ(convert.exitCode, 0) << convert.output;
  EXPECT_NE(lightpack({"info", (dir / "white.glb").string()}).output.find("blue, white"), std::string::npos);
  ASSERT_EQ(lightpack({"render", (dir / "white.glb").string(), "-o", (dir / "white.png").string(), "--size", "200x100"}).exitCode, 0);
  const Image white = readPng8(dir / "white.png");
  EXPECT_NEAR(white.pixel(50, 50)[0], white.pixel(50, 50)[2], 2.0f / 255);
  EXPECT_GT(white.pixel(50, 50)[0], 0.3f);
}

// Several scenes in one process: an output pattern, a bad file that fails alone, resuming.
TEST(Cli, RenderBatchGoesOnPastABadFileAndResumes) {
  const fs::path dir = freshDir("batch");
  const std::string pattern = (dir / "{name}.png").string();
  const std::vector<std::string> scenes{"examples/four-lights.json", "tests/bad_scenes/negative_color.json", "examples/sun.json"};
  std::vector<std::string> args{"render"};
  args.insert(args.end(), scenes.begin(), scenes.end());
  for (const char* more : {"-o", "", "--size", "64x36"}) args.emplace_back(more);
  args[scenes.size() + 2] = pattern;
  const RunResult run = lightpack(args);
  EXPECT_EQ(run.exitCode, 1) << "one bad file fails the batch\n" << run.output;
  EXPECT_TRUE(fs::exists(dir / "four-lights.png") && fs::exists(dir / "sun.png")) << run.output;
  EXPECT_FALSE(fs::exists(dir / "negative_color.png"));
  EXPECT_NE(run.output.find("negative_color.json: lights[0].color (1, -1, 0) has a negative component"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("rendered 2 of 3 scenes"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("; 1 failed"), std::string::npos) << run.output;
  // Again with --skip-existing: the two written are left out, the bad one fails again.
  args.emplace_back("--skip-existing");
  const RunResult again = lightpack(args);
  EXPECT_NE(again.output.find("rendered 0 of 3 scenes"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("2 left out (their output exists)"), std::string::npos) << again.output;
  // {index}, and the usage errors.
  const RunResult indexed = lightpack({"render", "examples/sun.json", "examples/sun.json", "-o", (dir / "sun-{index}.png").string(),
                                       "--size", "32x18"});
  EXPECT_EQ(indexed.exitCode, 0) << indexed.output;
  EXPECT_TRUE(fs::exists(dir / "sun-0.png") && fs::exists(dir / "sun-1.png"));
  const RunResult noPattern = lightpack({"render", "examples/sun.json", "examples/four-lights.json", "-o", (dir / "x.png").string()});
  EXPECT_EQ(noPattern.exitCode, 2) << noPattern.output;
  EXPECT_NE(noPattern.output.find("with 2 scenes the output needs {name} or {index}"), std::string::npos) << noPattern.output;
  // An option one scene cannot take fails that scene alone.
  const RunResult variant = lightpack({"render", "tests/gltf/corpus/materials-variants.gltf", "examples/sun.json", "-o", pattern,
                                       "--size", "32x18", "--variant", "blue"});
  EXPECT_EQ(variant.exitCode, 1) << variant.output;
  EXPECT_TRUE(fs::exists(dir / "materials-variants.png")) << variant.output;
  EXPECT_NE(variant.output.find("--variant blue: the scene has no material variants"), std::string::npos) << variant.output;
  EXPECT_NE(variant.output.find("rendered 1 of 2 scenes"), std::string::npos) << variant.output;
  const RunResult clash = lightpack({"render", "examples/sun.json", "examples/sun.json", "-o", pattern});
  EXPECT_EQ(clash.exitCode, 2) << clash.output;
  EXPECT_NE(clash.output.find("would both write"), std::string::npos) << clash.output;
}

TEST(Cli, ExposureFlagIsCheckedLikeTheSceneFilesExposure) {
  const fs::path dir = freshDir("exposure-flag");
  for (const char* bad : {"nan", "-inf", "1e9"}) {
    const RunResult run = lightpack({"render", "examples/sun.json", "-o", (dir / "a.png").string(), "--exposure", bad});
    EXPECT_EQ(run.exitCode, 2) << bad << "\n" << run.output;
    EXPECT_NE(run.output.find("--exposure "), std::string::npos) << run.output;
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

// The published TextureTransformTest asset checks itself: the rotated quad's arrow must end on
// the green "correct" marker below it, not at the red "error" marker on its right (where the
// extension's sample GLSL, read column by column, puts it).
TEST(Cli, TextureTransformTestArrowsLandOnTheGreenMarkers) {
  const fs::path dir = freshDir("texture-transform-test");
  const RunResult run = lightpack({"render", "tests/gltf/published/TextureTransformTest/TextureTransformTest.gltf", "-o",
                                   (dir / "t.png").string(), "--size", "640x480"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const Image png = readPng8(dir / "t.png");
  // The rotation quad is the lower-left one: its markers are the green and red pixels there.
  auto boxOf = [&](auto&& is) {
    glm::ivec4 box{png.width, png.height, -1, -1};  // x0, y0, x1, y1
    for (int y = png.height / 2; y < png.height; ++y) {
      for (int x = 0; x < png.width * 2 / 5; ++x) {
        if (is(png.pixel(x, y))) box = {std::min(box.x, x), std::min(box.y, y), std::max(box.z, x), std::max(box.w, y)};
      }
    }
    return box;
  };
  const glm::ivec4 green = boxOf([](const float* p) { return p[1] > 0.4f && p[0] < 0.25f && p[2] < 0.25f; });
  const glm::ivec4 red = boxOf([](const float* p) { return p[0] > 0.5f && p[1] < 0.2f && p[2] < 0.2f; });
  ASSERT_GE(green.z, green.x) << "no green marker found";
  ASSERT_GE(red.z, red.x) << "no red marker found";
  auto darkIn = [&](int x0, int y0, int x1, int y1) {
    int dark = 0;
    for (int y = std::max(y0, 0); y <= std::min(y1, png.height - 1); ++y) {
      for (int x = std::max(x0, 0); x <= std::min(x1, png.width - 1); ++x) {
        const float* p = png.pixel(x, y);
        dark += p[0] < 0.12f && p[1] < 0.12f && p[2] < 0.12f;
      }
    }
    return dark;
  };
  EXPECT_GT(darkIn(green.x - 12, green.y - 16, green.z + 12, green.y - 1), 5) << "the arrow does not reach the green marker";
  EXPECT_EQ(darkIn(red.x - 16, red.y, red.x - 1, red.w), 0) << "the arrow points at the red marker";
}

// --version is the project's version as CMakeLists.txt declares it.
TEST(Cli, VersionIsTheProjectsVersion) {
  std::ifstream cmake(kSource / "CMakeLists.txt");
  const std::string text((std::istreambuf_iterator<char>(cmake)), std::istreambuf_iterator<char>());
  const std::string marker = "project(lightpack VERSION ";
  const auto at = text.find(marker);
  ASSERT_NE(at, std::string::npos);
  const std::string version = text.substr(at + marker.size(), text.find(' ', at + marker.size()) - at - marker.size());
  const RunResult run = lightpack({"--version"});
  EXPECT_EQ(run.exitCode, 0);
  EXPECT_NE(run.output.find("lightpack " + version), std::string::npos) << run.output;
}

TEST(Cli, ValidatePrintsEveryProblem) {
  const RunResult run = lightpack({"validate", "three_problems.json"}, kSource / "tests/bad_scenes");
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.output.find("lights[0].color (-1, 0, 0) has a negative component"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("lights[1].innerAngle 40° is larger than outerAngle 30°"), std::string::npos);
  EXPECT_NE(run.output.find("objects[0].material \"nope\" is not in materials"), std::string::npos);
}

TEST(Cli, ValidateAcceptsEveryExample) {
  for (const char* scene : {"four-lights.json", "sun.json", "spotlights.json", "stage.json"}) {
    const RunResult run = lightpack({"validate", std::string("examples/") + scene});
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find(": OK"), std::string::npos) << run.output;
  }
}

TEST(Cli, MissingSceneIsBadInput) {
  const RunResult run = lightpack({"render", "no/such/scene.json", "-o", (clitest::kWork / "x.png").string()});
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.output.find("no/such/scene.json: no such scene file"), std::string::npos) << run.output;
}

TEST(Cli, UsageErrorsExitTwo) {
  const fs::path dir = freshDir("usage");
  const std::string out = (dir / "out.png").string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"render", "examples/sun.json", "-o", out, "--size", "0x10"}, "must be 1 to 32768 on a side"},
      {{"render", "examples/sun.json", "-o", out, "--size", "32769x10"}, "must be 1 to 32768 on a side"},
      {{"render", "examples/sun.json", "-o", out, "--size", "big"}, "must look like 1280x720"},
      {{"bench", "--size", "5000x100"}, "bench draws one framebuffer, at most 4096 on a side"},
      {{"bench", "--loop", "sideways"}, "--loop \"sideways\" must be branchless or early-out"},
      {{"bench", "--shadows", "17"}, "--shadows \"17\" must be 0 to 16 (a frame's budget of shadowed spot lights)"},
      {{"bench", "--compare", "--filament", "256"}, "--filament \"256\" must look like 256=99.9 (lights=ms)"},
      {{"render", "examples/sun.json", "-o", out, "--legend"}, "--legend goes with --debug light-count and a .png"},
      {{"render", "examples/sun.json", "-o", (dir / "out.pfm").string(), "--debug", "light-count", "--legend"},
       "--legend goes with --debug light-count and a .png"},
      {{"render", "examples/sun.json", "-o", out, "--debug", "light-count", "--legend", "--size", "200x60"},
       "--legend needs an image of at least 284x80 (this one is 200x60)"},
      {{"render", "examples/sun.json", "-o", out, "--size", "-5x10"}, "must look like 1280x720"},
      {{"render", "examples/sun.json", "-o", (dir / "out.bmp").string()}, "unknown image format \".bmp\""},
      {{"render", "examples/sun.json"}, "--output is required"},
      {{"render", "examples/sun.json", "-o", out, "--renderer", "raytracer"}, "raytracer"},
      {{"render", "examples/sun.json", "-o", out, "--frobnicate"}, "frobnicate"},
      {{}, "A subcommand is required"},
      {{"explode"}, "explode"}};
  for (const auto& [args, message] : cases) {
    const RunResult run = lightpack(args);
    EXPECT_EQ(run.exitCode, 2) << testing::PrintToString(args) << "\n" << run.output;
    EXPECT_NE(run.output.find(message), std::string::npos) << testing::PrintToString(args) << "\n" << run.output;
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

// The lines of `output` that are JSON objects (bench --json).
std::vector<nlohmann::json> jsonLines(const std::string& output) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] == '{') lines.push_back(nlohmann::json::parse(line));
  }
  return lines;
}

// Both loops in one run, one JSON line each, in the order asked, over the same pairs (the
// loop changes the cost of a pair, never which pairs are evaluated).
TEST(Cli, BenchTimesBothLoopsInOneRun) {
  const RunResult run = lightpack({"bench", "--size", "64x36", "--lights", "8", "--renderers", "clustered", "--frames",
                                   "1", "--loop", "branchless,early-out", "--json"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const std::vector<nlohmann::json> lines = jsonLines(run.output);
  ASSERT_EQ(lines.size(), 2u) << run.output;
  EXPECT_EQ(lines[0]["loop"], "branchless");
  EXPECT_EQ(lines[1]["loop"], "early-out");
  EXPECT_GT(lines[0]["pairs_evaluated"].get<double>(), 0);
  EXPECT_EQ(lines[0]["pairs_evaluated"], lines[1]["pairs_evaluated"]);
  const double pairs = lines[0]["pairs_evaluated"].get<double>();
  const double ns = lines[0]["ms_median"].get<double>() * 1e6 / pairs;
  // ms_median is printed to 0.001 ms, ns_per_pair to 0.001 ns.
  EXPECT_NEAR(lines[0]["ns_per_pair"].get<double>(), ns, 0.0005 * 1e6 / pairs + 1e-3);
}

// --texel-layout: both layouts of the light tables for the clustered renderer, the forward
// renderer (no tables) once; the same pairs evaluated; an unknown layout is a usage error.
TEST(Cli, BenchTimesBothTexelLayoutsInOneRun) {
  const RunResult run = lightpack({"bench", "--size", "64x36", "--lights", "8", "--renderers", "forward,clustered",
                                   "--frames", "1", "--texel-layout", "buffer,rows2d", "--json"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const std::vector<nlohmann::json> lines = jsonLines(run.output);
  ASSERT_EQ(lines.size(), 3u) << run.output;
  EXPECT_EQ(lines[0]["renderer"], "forward");
  EXPECT_EQ(lines[1]["texel_layout"], "buffer");
  EXPECT_EQ(lines[2]["texel_layout"], "rows2d");
  EXPECT_EQ(lines[1]["pairs_evaluated"], lines[2]["pairs_evaluated"]);
  const RunResult bad = lightpack({"bench", "--lights", "8", "--texel-layout", "rows3d"});
  EXPECT_EQ(bad.exitCode, 2) << bad.output;
  EXPECT_NE(bad.output.find("--texel-layout \"rows3d\" must be buffer, rows2d or native"), std::string::npos) << bad.output;
}

// --shadows: one run per count, the passes timed only where there are maps.
TEST(Cli, BenchTimesEachShadowCount) {
  const RunResult run = lightpack({"bench", "--size", "64x36", "--lights", "8", "--renderers", "clustered", "--frames",
                                   "1", "--shadows", "0,2", "--json"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const std::vector<nlohmann::json> lines = jsonLines(run.output);
  ASSERT_EQ(lines.size(), 2u) << run.output;
  EXPECT_EQ(lines[0]["shadows"], 0);
  EXPECT_EQ(lines[1]["shadows"], 2);
  EXPECT_EQ(lines[0]["shadow_pass_ms_median"].get<double>(), 0.0);
  EXPECT_GT(lines[1]["shadow_pass_ms_median"].get<double>(), 0.0);
}

// --clearcoat: the grid's PBR material with each coat, one line each, over the same pairs (the coat
// changes a pair's cost only); a coat on the Blinn-Phong grid, or one outside [0, 1], is a usage error.
TEST(Cli, BenchTimesEachClearcoat) {
  const RunResult run = lightpack({"bench", "--size", "64x36", "--lights", "8", "--renderers", "forward", "--frames", "1",
                                   "--shading", "pbr", "--clearcoat", "0,1", "--json"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const std::vector<nlohmann::json> lines = jsonLines(run.output);
  ASSERT_EQ(lines.size(), 2u) << run.output;
  EXPECT_EQ(lines[0]["clearcoat"], 0);
  EXPECT_EQ(lines[1]["clearcoat"], 1);
  EXPECT_EQ(lines[0]["pairs_evaluated"], lines[1]["pairs_evaluated"]);
  for (const auto& [args, message] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"bench", "--clearcoat", "1"}, "--clearcoat above 0 needs --shading pbr"},
           {{"bench", "--shading", "pbr", "--clearcoat", "0,2"}, "--clearcoat: 2 is not a number in [0, 1]"}}) {
    const RunResult bad = lightpack(args);
    EXPECT_EQ(bad.exitCode, 2) << bad.output;
    EXPECT_NE(bad.output.find(message), std::string::npos) << bad.output;
  }
}

// --prefilter-faces: one row per panorama and face size, the frames not run; "none" has no row.
TEST(Cli, BenchTimesThePrefilterAtEachFaceSize) {
  const RunResult run = lightpack({"bench", "--environment", "none,neutral", "--prefilter-faces", "16,32"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("| neutral | 16² | 5 | 1024 |"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("| neutral | 32² | 5 | 1024 |"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("| none |"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("ms median"), std::string::npos) << "no frame table: " << run.output;
  const RunResult bad = lightpack({"bench", "--environment", "neutral", "--prefilter-faces", "0"});
  EXPECT_EQ(bad.exitCode, 2) << bad.output;
  const RunResult nothing = lightpack({"bench", "--prefilter-faces", "16"});  // --environment none: nothing to time
  EXPECT_EQ(nothing.exitCode, 2) << nothing.output;
  EXPECT_NE(nothing.output.find("--prefilter-faces needs --environment"), std::string::npos) << nothing.output;
}

// --compare: each goal's ratio from the run's own frames, and whether it holds.
TEST(Cli, BenchCompareStatesEachGoalFromTheRun) {
  const RunResult run = lightpack({"bench", "--size", "64x36", "--lights", "8", "--renderers", "forward,clustered",
                                   "--frames", "1", "--json", "--compare", "--filament", "8=100000"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  std::map<std::string, double> ms;
  std::istringstream in(run.output);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] == '{') {
      const auto j = nlohmann::json::parse(line);
      ms[j["renderer"].get<std::string>()] = j["ms_median"].get<double>();
    }
  }
  ASSERT_EQ(ms.size(), 2u) << run.output;
  const std::string prefix = "clustered(8) / forward(8) = ";
  const std::size_t at = run.output.find(prefix);
  ASSERT_NE(at, std::string::npos) << run.output;
  double printed = 0;
  char verdict[16] = {};
  ASSERT_EQ(std::sscanf(run.output.c_str() + at + prefix.size(), "%lf (goal ≤ 1.10): %15s", &printed, verdict), 2);
  // The JSON's ms are rounded to 0.001 ms: the run's own ratio is within that of ours.
  const double ratio = ms["clustered"] / ms["forward"];
  EXPECT_NEAR(printed, ratio, 0.006 + ratio * 0.0005 * (1 / ms["clustered"] + 1 / ms["forward"]));
  if (std::abs(printed - 1.1) > 0.006) {
    EXPECT_STREQ(verdict, printed <= 1.1 ? "holds" : "misses");
  }
  EXPECT_NE(run.output.find("clustered(8) / Filament(8) = 0.00 (goal ≤ 0.30): holds"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("evaluated / affecting, clustered(8) = "), std::string::npos) << run.output;
}

TEST(Cli, UnwritableOutputIsBadInputAndLeavesNothing) {
  const fs::path dir = freshDir("unwritable");
  const RunResult run = lightpack({"render", "examples/sun.json", "-o", (dir / "missing-dir/out.png").string(),
                             "--size", "32x32"});
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(run.output.find("missing-dir/out.png: could not write: the folder"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("does not exist"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("partial"), std::string::npos) << "names the temporary: " << run.output;
  EXPECT_EQ(run.output.find("wrote"), std::string::npos) << "rendered before checking: " << run.output;
  EXPECT_TRUE(fs::is_empty(dir));
}

// --debug shadow-maps: a row per shadowed light, a cell per layer at its resolution; a scene
// without a shadowed light is bad input, with nothing written.
TEST(Cli, RenderWritesTheShadowMapsOrSaysWhyNot) {
  const fs::path dir = freshDir("shadow-maps");
  const std::string out = (dir / "maps.png").string();
  const RunResult run = lightpack({"render", "examples/shadows.json", "--debug", "shadow-maps", "-o", out, "--size", "320x180"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("shadow maps: 3, 11 layers of 1024²"), std::string::npos) << run.output;
  const Image maps = readPng8(out);
  // A contact sheet (docs/command-line.md): cells of 256 px, 4 px apart, each under two 18 px
  // label lines (its light's, its layer's) 4 px apart: the point light's six faces across, three lights down.
  constexpr int kCell = 256, kBorder = 4, kLabel = 2 * 18 + 3 * 4;
  EXPECT_EQ(maps.width, 6 * (kCell + kBorder) + kBorder);
  EXPECT_EQ(maps.height, 3 * (kLabel + kCell) + kBorder);
  // The spot's row (the most important light at the camera) has one layer; the rest is the
  // sheet's dark grey (sRGB 0.12 = 97/255), and so are the borders.
  const auto grey = [&](int x, int y) { return std::lround(maps.pixel(x, y)[0] * 255); };
  EXPECT_EQ(grey(2 * (kCell + kBorder) + 100, kLabel + 100), 97);
  EXPECT_EQ(grey(kBorder + kCell + 1, kLabel + 100), 97);
  EXPECT_GT(grey(kBorder + 128, kLabel + 128), 0);
  // Each cell has its label: white text in the strip above the first cell.
  int white = 0;
  for (int x = kBorder; x < kBorder + kCell; ++x) {
    for (int y = kBorder; y < kBorder + 18; ++y) white += grey(x, y) == 255;
  }
  EXPECT_GT(white, 20) << "no label over the first cell";
  const RunResult none = lightpack({"render", "examples/sun.json", "--debug", "shadow-maps", "-o", (dir / "no.png").string()});
  EXPECT_EQ(none.exitCode, 1) << none.output;
  EXPECT_NE(none.output.find("examples/sun.json: no light casts a shadow"), std::string::npos) << none.output;
  EXPECT_FALSE(fs::exists(dir / "no.png"));
}

// The light-count view with the default renderer shows what a pixel evaluates (the clustered
// renderer's lists), not the forward renderer's one flat count; naming forward still shows that.
TEST(Cli, LightCountViewIsClusteredUnlessARendererIsNamed) {
  const fs::path dir = freshDir("light-count-default");
  // Four lights of short range over a floor: few enough for the forward renderer under auto.
  std::ofstream(dir / "four.json") << R"({ "camera": { "position": [0, 9, 6] },
    "lights": [ { "type": "point", "position": [-3, 0.5, -2], "range": 1.5, "attenuation": [1, 0, 1] },
                { "type": "point", "position": [3, 0.5, -2], "range": 1.5, "attenuation": [1, 0, 1] },
                { "type": "point", "position": [-3, 0.5, 2], "range": 1.5, "attenuation": [1, 0, 1] },
                { "type": "point", "position": [3, 0.5, 2], "range": 1.5, "attenuation": [1, 0, 1] } ],
    "objects": [ { "mesh": "plane", "scale": [12, 1, 12] } ] })";
  auto colours = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {"render", (dir / "four.json").string(), "-o", (dir / "c.png").string(), "--size",
                                     "160x90", "--debug", "light-count"};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult run = lightpack(args);
    EXPECT_EQ(run.exitCode, 0) << run.output;
    const Image png = readPng8(dir / "c.png");
    std::set<std::array<long, 3>> seen;
    for (int y = 0; y < png.height; ++y) {
      for (int x = 0; x < png.width; ++x) {
        const float* p = png.pixel(x, y);
        seen.insert({std::lround(p[0] * 255), std::lround(p[1] * 255), std::lround(p[2] * 255)});
      }
    }
    return seen.size();
  };
  EXPECT_GT(colours({}), 2u);                            // counts that differ from pixel to pixel
  EXPECT_LE(colours({"--renderer", "forward"}), 2u);     // the background and one count
}

// The legend's layout (docs/command-line.md#light-count-legend): box 8 px in from the bottom-left,
// 6 px padding, an 18 px title line, 4 px, the 256 x 12 bar, 4 px, an 18 px label line.
TEST(Cli, LightCountLegendShowsTheHeatMapsRampAndItsCounts) {
  const fs::path dir = freshDir("legend");
  const glm::ivec2 size{400, 240};
  const int boxTop = size.y - 8 - (2 * 6 + 18 + 4 + 12 + 4 + 18), barTop = boxTop + 6 + 18 + 4, barLeft = 8 + 6;
  for (bool legend : {true, false}) {
    std::vector<std::string> args = {"render", "examples/stage.json", "-o", (dir / "a.png").string(), "--size",
                                     "400x240", "--debug", "light-count"};
    if (legend) args.emplace_back("--legend");
    const RunResult run = lightpack(args);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const Image png = readPng8(dir / "a.png");
    const auto rgb = [&](int x, int y) {
      const float* p = png.pixel(x, y);
      return glm::ivec3(std::lround(p[0] * 255), std::lround(p[1] * 255), std::lround(p[2] * 255));
    };
    const glm::ivec3 start = rgb(barLeft, barTop + 6), middle = rgb(barLeft + 128, barTop + 6),
                     end = rgb(barLeft + 255, barTop + 6);
    if (!legend) {
      EXPECT_FALSE(middle.g > 200 && middle.r < 40) << "the plain heat map has the bar's green there";
      continue;
    }
    // The ramp's stops (shaders/lightpack/heat_map.glsl), sRGB-encoded: 0 lights black; half
    // way (0, 0.8, 0.1) = (0, 231, 89); the largest count (1, 0, 0) = (255, 0, 0).
    EXPECT_EQ(start.r, 0);
    EXPECT_LT(start.b, 40);
    EXPECT_NEAR(middle.g, 231, 3);
    EXPECT_LT(middle.r, 40);
    EXPECT_NEAR(middle.b, 89, 6);
    EXPECT_EQ(end.r, 255);
    EXPECT_LT(end.g, 30);
    EXPECT_EQ(end.b, 0);
    // White text: the title above the bar, "0" under its left end, the largest count (5) under its right.
    const auto anyWhite = [&](int x0, int x1, int y0, int y1) {
      for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) if (rgb(x, y) == glm::ivec3(255)) return true;
      }
      return false;
    };
    EXPECT_TRUE(anyWhite(barLeft, barLeft + 200, boxTop + 6, boxTop + 24)) << "no title";
    EXPECT_TRUE(anyWhite(barLeft, barLeft + 14, barTop + 16, barTop + 34)) << "no 0";
    EXPECT_TRUE(anyWhite(barLeft + 240, barLeft + 256, barTop + 16, barTop + 34)) << "no largest count";
    EXPECT_NE(run.output.find("at most 5 lights"), std::string::npos) << run.output;
  }
}

TEST(Cli, SizesBeyondTheMemoryCapOrWhatPngHoldsAreRefusedBeforeRendering) {
  struct Case {
    const char* output;
    const char* size;
    const char* message;
  };
  for (const Case& c : {Case{"big.pfm", "32768x32768", "needs 16.9 GiB, more than lightpack render's cap of 16 GiB"},
                        Case{"big.exr", "23000x23000", "needs 24.5 GiB, more than lightpack render's cap of 16 GiB"},
                        Case{"big.png", "24000x24000", "PNG would hold 2.15 GiB of pixels; lightpack writes PNGs up to 1.5 GiB (use .exr or .pfm)"},
                        Case{"big.png", "40000x10", "must be 1 to 32768 on a side"}}) {
    const fs::path dir = freshDir("too-big");
    const RunResult run = lightpack({"render", "examples/sun.json", "-o", (dir / c.output).string(), "--size", c.size});
    EXPECT_EQ(run.exitCode, 2) << run.output;
    EXPECT_NE(run.output.find(c.message), std::string::npos) << run.output;
    EXPECT_LT(run.seconds, 5.0) << c.size;
    EXPECT_TRUE(fs::is_empty(dir));
  }
}

TEST(Cli, NoUsableOpenGLExitsThree) {
  // Mesa caps the context at 3.1 when told to; lightpack needs 3.3 core (docs/architecture.md#opengl-baseline).
  const fs::path dir = freshDir("no-gl");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"info"}, {"render", "examples/sun.json", "-o", (dir / "a.png").string()}}) {
    const RunResult run = lightpack(args, kSource, "MESA_GL_VERSION_OVERRIDE=3.1");
    EXPECT_EQ(run.exitCode, 3) << run.output;
    EXPECT_NE(run.output.find("no usable OpenGL"), std::string::npos) << run.output;
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(Cli, RendersAndValidatesGltfFiles) {
  const fs::path dir = freshDir("gltf");
  for (const char* file : {"tests/gltf/good/lights.gltf", "tests/gltf/good/lights-embedded.gltf", "tests/gltf/good/lights.glb"}) {
    const RunResult run = lightpack({"render", file, "-o", (dir / "out.png").string(), "--size", "96x54"});
    EXPECT_EQ(run.exitCode, 0) << file << "\n" << run.output;
    EXPECT_EQ(lightpack({"validate", file}).exitCode, 0) << file;
  }
  const RunResult hostile = lightpack({"render", "tests/gltf/hostile/uri-escapes.gltf", "-o", (dir / "bad.png").string()});
  EXPECT_EQ(hostile.exitCode, 1) << hostile.output;
  EXPECT_NE(hostile.output.find("leaves the scene's folder"), std::string::npos) << hostile.output;
  EXPECT_FALSE(fs::exists(dir / "bad.png"));
  // convert writes glTF; a bad output extension is a usage error.
  const RunResult convert = lightpack({"convert", "examples/sun.json", (dir / "sun.glb").string()});
  EXPECT_EQ(convert.exitCode, 0) << convert.output;
  EXPECT_EQ(lightpack({"render", (dir / "sun.glb").string(), "-o", (dir / "sun.png").string(), "--size", "64x36"}).exitCode, 0);
  EXPECT_EQ(lightpack({"convert", "examples/sun.json", (dir / "sun.obj").string()}).exitCode, 2);
}

// Every example and every corpus file survives convert: JSON (or glTF) → glb renders, and that
// glb → glb again keeps its lights and objects and renders too.
TEST(Cli, EveryExampleAndCorpusFileRoundTripsThroughConvert) {
  const fs::path dir = freshDir("round-trip");
  std::vector<fs::path> inputs;
  for (const char* folder : {"examples", "tests/gltf/corpus"}) {
    for (const auto& entry : fs::directory_iterator(kSource / folder)) {
      const std::string ext = entry.path().extension().string();
      if (ext == ".json" || ext == ".gltf") inputs.push_back(entry.path());
    }
  }
  std::sort(inputs.begin(), inputs.end());
  ASSERT_GE(inputs.size(), 15u);
  for (const fs::path& input : inputs) {
    SCOPED_TRACE(input.string());
    const fs::path once = dir / (input.stem().string() + ".glb"), twice = dir / (input.stem().string() + "-again.glb");
    const RunResult first = lightpack({"convert", input.string(), once.string()});
    ASSERT_EQ(first.exitCode, 0) << first.output;
    const RunResult second = lightpack({"convert", once.string(), twice.string()});
    ASSERT_EQ(second.exitCode, 0) << second.output;
    // "wrote FILE (N lights, M objects)": the same counts both times.
    const auto counts = [](const std::string& out) { return out.substr(out.find(" (", out.find("wrote "))); };
    EXPECT_EQ(counts(second.output).substr(0, counts(second.output).find(')')),
              counts(first.output).substr(0, counts(first.output).find(')')));
    for (const fs::path& glb : {once, twice}) {
      const RunResult render = lightpack({"render", glb.string(), "-o", (dir / "out.png").string(), "--size", "48x27"});
      EXPECT_EQ(render.exitCode, 0) << glb << "\n" << render.output;
      // A program sets only the uniforms it has: the extensions' are compiled in where a material uses them.
      EXPECT_EQ(render.output.find("is declared but not used"), std::string::npos) << glb << "\n" << render.output;
    }
  }
}

float brightestChannel(const fs::path& png) {
  const Image image = readPng8(png);
  float brightest = 0;
  for (std::size_t i = 0; i < image.rgba.size(); ++i) brightest = std::max(brightest, i % 4 == 3 ? 0 : image.rgba[i]);
  return brightest;
}

TEST(Cli, GltfLightsOfAnyRangeRenderAndLightlessFilesAreLit) {
  const fs::path dir = freshDir("gltf-lights");
  // A KHR_lights_punctual point light with range 0.5 (inside what the lecture's clamp allows).
  std::ofstream(dir / "small.json") << R"({ "lightFalloff": "gltf", "camera": { "position": [0, 2, 0.01] },
    "lights": [ { "type": "point", "position": [0, 0.3, 0], "intensity": 0.2, "range": 0.5 } ],
    "materials": { "m": { "model": "pbr", "baseColor": [1, 1, 1] } },
    "objects": [ { "mesh": "plane", "material": "m", "scale": [2, 1, 2] } ] })";
  ASSERT_EQ(lightpack({"convert", (dir / "small.json").string(), (dir / "small.glb").string()}).exitCode, 0);
  const RunResult small = lightpack({"render", (dir / "small.glb").string(), "-o", (dir / "small.png").string(), "--size", "64x64"});
  EXPECT_EQ(small.exitCode, 0) << small.output;
  EXPECT_GT(brightestChannel(dir / "small.png"), 0.2f);
  // A glTF file with no light at all, as most are: lit by the neutral studio environment, as
  // glTF viewers light it, and said so.
  std::ofstream(dir / "none.json") << R"({ "materials": { "m": { "model": "pbr", "baseColor": [0.8, 0.5, 0.3] } },
    "objects": [ { "mesh": "sphere", "material": "m" } ] })";
  ASSERT_EQ(lightpack({"convert", (dir / "none.json").string(), (dir / "none.glb").string()}).exitCode, 0);
  const RunResult none = lightpack({"render", (dir / "none.glb").string(), "-o", (dir / "none.png").string(), "--size", "64x64"});
  EXPECT_EQ(none.exitCode, 0) << none.output;
  EXPECT_NE(none.output.find("none.glb has no lights; lit by the neutral studio environment"), std::string::npos) << none.output;
  EXPECT_GT(brightestChannel(dir / "none.png"), 0.2f);
}

TEST(Cli, LikelyMistakesAreWarningsAndStrictMakesThemErrors) {
  const fs::path dir = freshDir("likely-mistakes");
  std::ofstream(dir / "odd.json") << R"({ "lights": [
      { "type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "outerAngle": 0.4 },
      { "type": "point", "position": [1, 1, 0], "color": [255, 25, 25] } ],
    "objects": [ { "mesh": "plane" } ] })";
  const RunResult lax = lightpack({"validate", (dir / "odd.json").string()});
  EXPECT_EQ(lax.exitCode, 0) << lax.output;
  EXPECT_NE(lax.output.find("lights[0].outerAngle 0.4° is a very narrow cone; angles are degrees (radians? 0.4 rad = 22.9°)"),
            std::string::npos) << lax.output;
  EXPECT_NE(lax.output.find("lights[1].color (255, 25, 25) has components above 1; colours are 0-1 (0-255?"),
            std::string::npos) << lax.output;
  EXPECT_NE(lax.output.find("OK (2 lights, 0 materials, 1 object)"), std::string::npos) << lax.output;
  const RunResult strict = lightpack({"validate", (dir / "odd.json").string(), "--strict"});
  EXPECT_EQ(strict.exitCode, 1) << strict.output;
  EXPECT_NE(strict.output.find("2 warnings, and --strict makes them errors"), std::string::npos) << strict.output;
}

TEST(Cli, UnlitScenesGetTheDefaultRigAndSaySo) {
  const fs::path dir = freshDir("black");
  std::ofstream(dir / "dark.json") << R"({ "objects": [ { "mesh": "cube" } ] })";
  const RunResult lit = lightpack({"render", (dir / "dark.json").string(), "-o", (dir / "lit.png").string(), "--size", "32x32"});
  EXPECT_EQ(lit.exitCode, 0) << lit.output;
  EXPECT_NE(lit.output.find("has no lights; lit by the default rig"), std::string::npos) << lit.output;
  EXPECT_GT(brightestChannel(dir / "lit.png"), 0.3f);
  const RunResult dark = lightpack({"render", (dir / "dark.json").string(), "-o", (dir / "dark.png").string(), "--size",
                                    "32x32", "--no-default-lights"});
  EXPECT_EQ(dark.exitCode, 0) << dark.output;
  EXPECT_NE(dark.output.find("no lights and no ambient light: the image will be black"), std::string::npos) << dark.output;
  EXPECT_EQ(brightestChannel(dir / "dark.png"), 0.0f);
}

TEST(Cli, InfoReportsTheContext) {
  const RunResult run = lightpack({"info"});
  EXPECT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("OpenGL:"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("MAX_LIGHTS 8"), std::string::npos) << run.output;
}

// ---------------------------------------------------------------------------------------------
// Golden images (Filament's render-diff rule) and determinism.

constexpr const char* kExamples[] = {"four-lights", "sun", "spotlights", "stage", "materials", "showcase", "shadows", "environment"};

struct GoldenCase {
  std::string scene;   // from the source root
  std::string golden;  // from the source root
  std::string size = "640x360";
};

std::vector<GoldenCase> goldenCases() {
  std::vector<GoldenCase> cases;
  for (const char* name : kExamples) cases.push_back({"examples/" + std::string(name) + ".json", "tests/golden/" + std::string(name) + ".png"});
  // The glTF written from showcase.json (tests/golden/update.sh) renders as the scene it came from.
  cases.push_back({"examples/showcase.glb", "tests/golden/showcase.png"});
  // The glTF material corpus (tests/gltf/make_corpus.py), at its camera's 2:1.
  for (const auto& entry : fs::directory_iterator(kSource / "tests/gltf/corpus")) {
    const std::string stem = entry.path().stem().string();
    cases.push_back({"tests/gltf/corpus/" + stem + ".gltf", "tests/golden/corpus/" + stem + ".png", "200x100"});
  }
  return cases;
}

// Renders each case (with `extra` arguments) and holds it to its golden: Filament's rule, a pixel
// fails when a channel differs by more than 5/255, and at most 0.1 % of pixels may fail
// (llvmpipe renders these bit-exactly from run to run; the slack is for other Mesa versions and
// drivers). A failing case leaves a diff image in `dir`.
void expectGoldens(const std::vector<GoldenCase>& cases, const fs::path& dir, const std::vector<std::string>& extra = {}) {
  for (const GoldenCase& example : cases) {
    const std::string name = fs::path(example.scene).filename().string();
    const fs::path out = dir / (name + ".png");
    std::vector<std::string> args{"render", example.scene, "-o", out.string(), "--size", example.size};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult run = lightpack(args);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const Image actual = readPng8(out);
    const Image golden = readPng8(kSource / example.golden);
    ASSERT_EQ(actual.width, golden.width);
    ASSERT_EQ(actual.height, golden.height);
    Image diff{actual.width, actual.height, std::vector<float>(actual.rgba.size(), 1.0f)};
    long failing = 0;
    for (std::size_t p = 0; p < actual.rgba.size(); p += 4) {
      bool fails = false;
      for (int c = 0; c < 3; ++c) fails |= std::abs(actual.rgba[p + c] - golden.rgba[p + c]) > 5.5f / 255.0f;
      failing += fails;
      for (int c = 0; c < 3; ++c) diff.rgba[p + c] = fails ? (c == 0 ? 1.0f : 0.0f) : golden.rgba[p + c] * 0.1f;
    }
    const long allowed = static_cast<long>(actual.width) * actual.height / 1000;
    if (failing > allowed) writeImage(dir / (name + "-diff.png"), diff);
    EXPECT_LE(failing, allowed) << name << ": " << failing << " pixels differ; diff image in " << dir;
  }
}

TEST(Golden, ExamplesMatchTheirGoldenImages) { expectGoldens(goldenCases(), freshDir("golden")); }

// The tutorial's pictures (scripts/tutorial update) are its scenes' renders.
TEST(Golden, TutorialPicturesMatch) {
  std::vector<GoldenCase> cases;
  for (const auto& entry : fs::directory_iterator(kSource / "examples/tutorial")) {
    if (entry.path().extension() != ".json") continue;
    const std::string stem = entry.path().stem().string();
    cases.push_back({"examples/tutorial/" + stem + ".json", "docs/tutorial/images/" + stem + ".png", "480x270"});
  }
  ASSERT_EQ(cases.size(), 14u) << "one scene per chapter";
  expectGoldens(cases, freshDir("golden-tutorial"));
}

// tests/golden/single-sample holds two goldens as they were before anti-aliasing (the default
// became 4 samples): --samples 1 still draws them.
TEST(Golden, OneSamplePerPixelDrawsThePicturesOfBeforeAntiAliasing) {
  expectGoldens({{"examples/shadows.json", "tests/golden/single-sample/shadows.png"},
                 {"examples/four-lights.json", "tests/golden/single-sample/four-lights.png"}},
                freshDir("golden-single-sample"), {"--samples", "1"});
}

TEST(Golden, RendersAreDeterministic) {
  const fs::path dir = freshDir("determinism");
  for (const char* ext : {".png", ".pfm", ".exr"}) {
    std::string first;
    for (int i = 0; i < 2; ++i) {
      const fs::path out = dir / (std::to_string(i) + ext);
      const RunResult run = lightpack({"render", "examples/four-lights.json", "-o", out.string(), "--size", "320x180"});
      ASSERT_EQ(run.exitCode, 0) << run.output;
      if (i == 0) first = readBytes(out);
      else EXPECT_TRUE(first == readBytes(out)) << ext << " renders differ";
    }
  }
}

// One sample per pixel: with several, a PNG pixel is the mean of its clamped samples and a float
// one the mean of the samples as they are (tests/cli/anti_aliasing_test.cpp checks that).
TEST(Golden, ExrAndPfmHoldTheSameLinearFloats) {
  const fs::path dir = freshDir("formats");
  for (const char* name : {"a.pfm", "a.exr", "a.png"}) {
    const RunResult run = lightpack({"render", "examples/stage.json", "-o", (dir / name).string(), "--size", "64x36", "--samples", "1"});
    ASSERT_EQ(run.exitCode, 0) << run.output;
  }
  const Image pfm = readPfm(dir / "a.pfm");
  float* rgba = nullptr;
  int w = 0, h = 0;
  const char* err = nullptr;
  ASSERT_EQ(LoadEXR(&rgba, &w, &h, (dir / "a.exr").c_str(), &err), TINYEXR_SUCCESS);
  ASSERT_EQ(w, 64);
  ASSERT_EQ(h, 36);
  const Image png = readPng8(dir / "a.png");
  float maxValue = 0;
  for (std::size_t i = 0; i < pfm.rgba.size(); i += 4) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(pfm.rgba[i + c], rgba[i + c]);  // both top row first after reading
      maxValue = std::max(maxValue, pfm.rgba[i + c]);
      EXPECT_NEAR(png.rgba[i + c] * 255.0f, linearToSrgb8(pfm.rgba[i + c]), 0.51f);  // PNG = sRGB(float)
    }
  }
  free(rgba);
  EXPECT_GT(maxValue, 0.1f) << "the image is black";
}

// ---------------------------------------------------------------------------------------------
// The check that trusts no golden: an orthographic camera straight down at a tilted plane; the
// .pfm value at every pixel equals the CPU reference at that pixel's surface point.

// The orthographic camera of the reference scenes: at (0, 10, 0) looking down -Y, up = -Z, so
// image right = +X and image up = -Z; the plane through the origin with `normal`. Compares every
// pixel of `image` with `reference(point)`; returns the largest relative error.
template <class Reference>
double compareOrthographicPlane(const Image& image, float viewHeight, glm::vec3 normal, Reference reference) {
  double worst = 0;
  const float fw = float(image.width), fh = float(image.height);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const float wx = ((float(x) + 0.5f) / fw - 0.5f) * viewHeight * fw / fh;  // pixel centres
      const float wz = ((float(y) + 0.5f) / fh - 0.5f) * viewHeight;           // image row 0 is the top (-Z)
      // Ray (wx, ·, wz) going -Y hits the plane dot(n, p) = 0 at y = -(n.x wx + n.z wz) / n.y.
      const glm::vec3 p{wx, -(normal.x * wx + normal.z * wz) / normal.y, wz};
      const glm::vec3 expected = reference(p);
      const float* actual = image.pixel(x, y);
      for (int c = 0; c < 3; ++c) {
        const double error = std::abs(double(actual[c]) - expected[c]) / std::max(1.0, std::abs(double(expected[c])));
        worst = std::max(worst, error);
        EXPECT_LE(error, 1e-4) << "pixel (" << x << ", " << y << ") channel " << c << ": rendered " << actual[c]
                               << ", reference " << expected[c];
        if (error > 1e-4) return worst;
      }
    }
  }
  return worst;
}

// World = Rz(-12°) Rx(20°): the tilted plane's normal.
glm::vec3 tiltedPlaneNormal() {
  const glm::mat4 world = glm::rotate(glm::rotate(glm::mat4(1), glm::radians(-12.0f), {0, 0, 1}),
                                      glm::radians(20.0f), {1, 0, 0});
  return glm::normalize(glm::vec3(world * glm::vec4(0, 1, 0, 0)));
}

Image renderPfm(const fs::path& dir, const std::string& json, int W, int H) {
  std::ofstream(dir / "plane.json") << json;
  const RunResult run = lightpack({"render", (dir / "plane.json").string(), "-o", (dir / "plane.pfm").string(), "--size",
                                   std::to_string(W) + "x" + std::to_string(H)});
  EXPECT_EQ(run.exitCode, 0) << run.output;
  return readPfm(dir / "plane.pfm");
}

TEST(Reference, OrthographicTiltedPlaneEqualsCpuReferenceAtEveryPixel) {
  const fs::path dir = freshDir("reference");
  const Image image = renderPfm(dir, R"({
    "camera": { "type": "orthographic", "position": [0, 10, 0], "target": [0, 0, 0], "up": [0, 0, -1],
                "height": 6, "near": 1, "far": 20 },
    "ambient": [0.05, 0.04, 0.03],
    "lights": [
      { "type": "directional", "direction": [-0.3, -1, 0.2], "color": [0.5, 0.45, 0.4] },
      { "type": "point", "position": [1.5, 1.2, 0.5], "color": [1, 0.2, 0.1], "intensity": 2, "attenuation": [1, 0.3, 0.6] },
      { "type": "point", "position": [-1, 0.8, -1], "color": [0.1, 0.9, 0.3], "attenuation": [0.5, 0, 1], "range": 3 },
      { "type": "spot", "position": [0, 3, 1], "direction": [0.2, -1, -0.3], "color": [0.3, 0.4, 1], "intensity": 3,
        "attenuation": [1, 0, 0.1], "outerAngle": 35, "innerAngle": 15 }
    ],
    "materials": { "m": { "baseColor": [0.8, 0.7, 0.6], "specular": [0.5, 0.5, 0.5], "shininess": 24 } },
    "objects": [ { "mesh": "plane", "material": "m", "rotation": [20, 0, -12], "scale": [12, 1, 12] } ]
  })", 160, 120);
  // The same scene, built here by hand (no scene loader involved).
  const std::vector<PackedLight> lights = pack(std::vector<Light>{
      Light::directional({-0.3f, -1, 0.2f}).withColor({0.5f, 0.45f, 0.4f}),
      Light::point({1.5f, 1.2f, 0.5f}).withColor({1, 0.2f, 0.1f}).withIntensity(2).withAttenuation(1, 0.3f, 0.6f),
      Light::point({-1, 0.8f, -1}).withColor({0.1f, 0.9f, 0.3f}).withAttenuation(0.5f, 0, 1).withRange(3),
      Light::spot({0, 3, 1}, {0.2f, -1, -0.3f}).withColor({0.3f, 0.4f, 1}).withIntensity(3)
          .withAttenuation(1, 0, 0.1f).withOuterAngle(35).withInnerAngle(15)});
  const Material material = blinnPhong({0.8f, 0.7f, 0.6f}, {0.5f, 0.5f, 0.5f}, 24);
  const glm::vec3 normal = tiltedPlaneNormal();
  const double worst = compareOrthographicPlane(image, 6, normal, [&](glm::vec3 p) {
    return shade({p, normal, {1, 1, 1}}, {0, 10, 0}, material, {0.05f, 0.04f, 0.03f}, lights);
  });
  std::printf("orthographic plane: %d pixels, max relative error %.3g\n", image.width * image.height, worst);
}

TEST(Reference, OrthographicPbrPlaneWithTheGltfFalloffEqualsCpuReference) {
  const fs::path dir = freshDir("reference-pbr");
  const Image image = renderPfm(dir, R"({
    "camera": { "type": "orthographic", "position": [0, 10, 0], "target": [0, 0, 0], "up": [0, 0, -1],
                "height": 6, "near": 1, "far": 20 },
    "ambient": [0.05, 0.04, 0.03],
    "lightFalloff": "gltf",
    "lights": [
      { "type": "directional", "direction": [-0.3, -1, 0.2], "color": [0.5, 0.45, 0.4], "intensity": 2 },
      { "type": "point", "position": [1.5, 1.2, 0.5], "color": [1, 0.2, 0.1], "intensity": 4 },
      { "type": "point", "position": [-1, 0.8, -1], "color": [0.1, 0.9, 0.3], "intensity": 3, "range": 2.5 },
      { "type": "spot", "position": [0, 3, 1], "direction": [0.2, -1, -0.3], "color": [0.3, 0.4, 1], "intensity": 20,
        "outerAngle": 35, "innerAngle": 15 }
    ],
    "materials": { "m": { "model": "pbr", "baseColor": [0.8, 0.7, 0.6], "metallic": 0.4, "roughness": 0.45,
                          "emissive": [0.01, 0.02, 0.03] } },
    "objects": [ { "mesh": "plane", "material": "m", "rotation": [20, 0, -12], "scale": [12, 1, 12] } ]
  })", 160, 120);
  const LightFalloff gltf = LightFalloff::Gltf;
  const std::vector<PackedLight> lights = pack(std::vector<Light>{
      Light::directional({-0.3f, -1, 0.2f}).withColor({0.5f, 0.45f, 0.4f}).withIntensity(2),
      Light::point({1.5f, 1.2f, 0.5f}).withColor({1, 0.2f, 0.1f}).withIntensity(4),
      Light::point({-1, 0.8f, -1}).withColor({0.1f, 0.9f, 0.3f}).withIntensity(3).withRange(2.5f),
      Light::spot({0, 3, 1}, {0.2f, -1, -0.3f}).withColor({0.3f, 0.4f, 1}).withIntensity(20).withOuterAngle(35)
          .withInnerAngle(15)}, gltf);
  const PbrSurface surface{{0.8f, 0.7f, 0.6f}, 0.4f, 0.45f, 1.0f, {0.01f, 0.02f, 0.03f}};
  const glm::vec3 normal = tiltedPlaneNormal();
  const double worst = compareOrthographicPlane(image, 6, normal, [&](glm::vec3 p) {
    return shadePbr(p, normal, {0, 10, 0}, surface, {0.05f, 0.04f, 0.03f}, lights, gltf);
  });
  std::printf("orthographic PBR plane: %d pixels, max relative error %.3g\n", image.width * image.height, worst);
}

}  // namespace
}  // namespace lightpack
