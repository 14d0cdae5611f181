// Every rule of the scene reader (and of the assets it loads) on a file that breaks it: the
// problem is reported at its JSON path, without OpenGL or the built executable. The files are
// tests/bad_scenes/; tests/cli keeps a few of them end to end (exit code, nothing written).
#include "test_support.hpp"

#include "lightpack/file_io.hpp"
#include "lightpack/scene_assets.hpp"
#include "lightpack/scene_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace lightpack {
namespace {

namespace fs = std::filesystem;

using BadScene = test_support::FileAndMessage;

class BadSceneTest : public testing::TestWithParam<BadScene> {};

// Every problem of the file, one a line, as `lightpack validate` prints them.
std::string problemsOf(const std::string& file) {
  try {
    loadSceneFile(file);
  } catch (const SceneError& e) {
    std::string all;
    for (const std::string& problem : e.problems()) all += problem + "\n";
    return all;
  }
  return "(no problem)";
}

TEST_P(BadSceneTest, ItsProblemIsReportedAtItsPlace) {
  // Relative to the files' folder, as a user types the name (messages quote paths as given).
  fs::current_path(fs::path(LIGHTPACK_SOURCE_DIR) / "tests/bad_scenes");
  const std::string problems = problemsOf(GetParam().file);
  EXPECT_NE(problems.find(GetParam().message), std::string::npos) << problems;
}

// Every kind of problem in one pass, as `lightpack validate` reports them: a bad value, a missing
// mesh and texture file, a name that is not there, and the warnings, none waiting for another.
TEST(CheckSceneFile, ReportsEveryProblemAndWarningInOneRun) {
  fs::current_path(fs::path(LIGHTPACK_SOURCE_DIR) / "tests/bad_scenes");
  const SceneCheck check = checkSceneFile("every_kind.json");
  std::string problems, warnings;
  for (const std::string& p : check.problems) problems += p + "\n";
  for (const std::string& w : check.warnings) warnings += w + "\n";
  for (const char* expected : {"every_kind.json: lights[0].intensity -2 is negative",
                               "objects[0].mesh: assets/nothere.obj: no such mesh file",
                               "materials.m.texture: assets/nothere.png: no such texture file",
                               "objects[1].material \"nope\" is not in materials"}) {
    EXPECT_NE(problems.find(expected), std::string::npos) << expected << "\n" << problems;
  }
  EXPECT_NE(warnings.find("lights[1].outerAngle 0.5° is a very narrow cone"), std::string::npos) << warnings;
  EXPECT_NE(warnings.find("lights[2].color"), std::string::npos) << warnings;
  EXPECT_EQ(check.problems.size(), 4u) << problems;  // each said once
  EXPECT_FALSE(check.loaded.has_value());
  // A file that is fine loads as loadSceneFile loads it.
  const SceneCheck fine = checkSceneFile(fs::path(LIGHTPACK_SOURCE_DIR) / "examples/sun.json");
  EXPECT_TRUE(fine.problems.empty());
  ASSERT_TRUE(fine.loaded.has_value());
  EXPECT_EQ(fine.loaded->scene.lights.size(), 1u);
}

INSTANTIATE_TEST_SUITE_P(
    Files, BadSceneTest,
    testing::Values(
        BadScene{"syntax_missing_comma.json", "syntax_missing_comma.json:3:10: syntax error"},
        BadScene{"syntax_truncated.json", "syntax_truncated.json:4:1: syntax error"},
        BadScene{"version_newer.json", "version 2: the file is in a newer scene format than this lightpack reads (1)"},
        BadScene{"not_an_object.json", "not_an_object.json: the scene must be a JSON object"},
        BadScene{"unknown_top_key.json", "light is an unknown key; did you mean lights?"},
        BadScene{"unknown_light_key.json", "lights[0].outerAngel is an unknown key; did you mean outerAngle?"},
        BadScene{"wrong_type_color.json", "lights[0].color must be an array of 3 numbers, not a string"},
        BadScene{"wrong_length_position.json", "lights[0].position must be an array of 3 numbers, not 2 values"},
        BadScene{"light_without_type.json", "lights[0] has no type"},
        BadScene{"light_bad_type.json", "lights[0].type \"area\" must be"},
        BadScene{"point_without_position.json", "lights[0] (point light) has no position"},
        BadScene{"directional_zero_direction.json", "lights[0].direction has zero length"},
        BadScene{"negative_color.json", "lights[0].color (1, -1, 0) has a negative component"},
        BadScene{"negative_intensity.json", "lights[1].intensity -2 is negative"},
        BadScene{"negative_attenuation.json", "lights[0].attenuation (1, -0.5, 0) has a negative term"},
        BadScene{"zero_attenuation.json", "lights[0].attenuation (0, 0, 0) divides by zero"},
        BadScene{"attenuation_on_directional.json", "lights[0].attenuation is set on a directional light"},
        BadScene{"range_on_directional.json", "lights[0].range is set on a directional light"},
        BadScene{"outer_angle_too_wide.json", "lights[0].outerAngle 120° is outside (0°, 90°]"},
        BadScene{"inner_larger_than_outer.json", "lights[0].innerAngle 35° is larger than outerAngle 30°"},
        BadScene{"negative_range.json", "lights[0].range -3 must be greater than 0"},
        BadScene{"range_inside_clamp.json", "lights[0].range 1 ends the light where its attenuation is still 1"},
        BadScene{"number_too_large.json", "lights[0].intensity 1e+39 is not a finite 32-bit float"},
        BadScene{"point_with_cone.json", "lights[0].outerAngle is an unknown key (point lights have no direction"},
        BadScene{"point_misspelled_key.json", "lights[0].colour is an unknown key; did you mean color?"},
        BadScene{"point_unknown_key.json",
                 "lights[0].radius is an unknown key; a point light takes type, position, color, intensity, attenuation, range"},
        BadScene{"mesh_wrong_case.json", "objects[0].mesh \"Sphere\" is not a built-in mesh or a file; did you mean \"sphere\"?"},
        BadScene{"material_negative_base.json", "materials.m.baseColor (-0.5, 0.5, 0.5) has a negative component"},
        BadScene{"material_zero_shininess.json", "materials.m.shininess 0 must be greater than 0"},
        BadScene{"unknown_material.json", "objects[0].material \"gold\" is not in materials"},
        BadScene{"material_wrong_case.json", "objects[0].material \"Metal\" is not in materials; did you mean \"metal\"?"},
        BadScene{"mesh_misspelled.json", "objects[0].mesh \"spere\" is not a built-in mesh or a file; did you mean \"sphere\"?"},
        BadScene{"object_without_mesh.json", "objects[0] has no mesh"},
        BadScene{"matrix_and_position.json", "objects[0].matrix replaces position, rotation and scale"},
        BadScene{"zero_scale.json", "objects[0].scale makes the object flat"},
        BadScene{"scale_too_large.json", "objects[0].scale is too large: its 3x3 part's determinant overflows"},
        BadScene{"exposure_too_large.json", "exposure 1e+09 is outside [-64, 64]"},
        BadScene{"camera_fov_180.json", "camera.fovY 180° is outside (0°, 180°)"},
        BadScene{"camera_far_before_near.json", "camera.far 0.05 must be greater than near (0.1)"},
        BadScene{"camera_target_is_position.json", "camera.target equals position"},
        BadScene{"camera_up_parallel.json", "camera.up is zero or parallel to the view direction"},
        BadScene{"camera_ortho_with_fov.json", "camera.fovY is an unknown key (orthographic cameras take height"},
        BadScene{"mesh_escapes_folder.json", "objects[0].mesh \"../outside.obj\" leaves the scene's folder"},
        BadScene{"texture_absolute_path.json", "materials.m.texture \"/etc/passwd\" is absolute"},
        BadScene{"texture_uri.json", "materials.m.texture \"http://example.com/a.png\" is a URI"},
        BadScene{"missing_mesh_file.json", "objects[0].mesh: assets/nothere.obj: no such mesh file"},
        BadScene{"missing_texture_file.json", "materials.m.texture: assets/nothere.png: no such texture file"},
        BadScene{"corrupt_png.json", "materials.m.texture: assets/corrupt.png: corrupt PNG"},
        BadScene{"text_named_png.json", "assets/not_an_image.png: not a PNG, JPEG or WebP file"},
        BadScene{"absurd_png_size.json", "assets/huge.png: 100000x100000 is larger than 8192 on a side"},
        BadScene{"truncated_obj.json", "assets/truncated.obj: face 3 refers to vertex 5 but the file has 4"}),
    [](const testing::TestParamInfo<BadScene>& p) { return test_support::testNameOfFile(p.param.file); });

// A texture file that cannot be read is named for every slot that uses it (the files are read
// together, after the slots are known).
TEST(BadScenes, AMissingTextureIsNamedForEverySlotThatUsesIt) {
  const fs::path dir = fs::temp_directory_path() / "lightpack-two-slots";
  fs::create_directories(dir);
  writeText(dir / "scene.json", R"({"lights": [{"type": "point", "position": [0, 2, 0]}],
    "materials": {"m": {"model": "pbr", "texture": "gone.png", "emissiveTexture": "gone.png"}},
    "objects": [{"mesh": "cube", "material": "m"}]})");
  const SceneCheck check = checkSceneFile(dir / "scene.json");
  fs::remove_all(dir);
  std::string problems;
  for (const std::string& p : check.problems) problems += p + "\n";
  EXPECT_EQ(check.problems.size(), 2u) << problems;
  EXPECT_NE(problems.find("materials.m.texture: " + (dir / "gone.png").string() + ": no such texture file"), std::string::npos) << problems;
  EXPECT_NE(problems.find("materials.m.emissiveTexture: " + (dir / "gone.png").string() + ": no such texture file"), std::string::npos) << problems;
}

}  // namespace
}  // namespace lightpack
