// Editing a scene file without the tool: updateSceneJson (json_patch.cpp) keeps every byte it
// does not change, and applySetting (--set NAME=VALUE) goes through the scene reader. Expected
// texts are written by hand here, not made by the code under test.
#include "lightpack/error.hpp"
#include "lightpack/scene_io.hpp"

#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

#include <cmath>

#include <string>

namespace lightpack {
namespace {

// A file as a person writes one: odd spacing, keys in their own order, a number written 1.50.
const std::string kAuthored = R"({
  "ambient":[0.1, 0.1,0.1],
  "lights": [
    { "intensity": 1.50, "type": "point", "position": [0, 2, 0] },
    {"type":"directional","direction":[0,-1,0]}
  ],
  "objects": [ { "mesh": "sphere" } ]
}
)";

Scene parsed(const std::string& text) { return parseScene(text, ".", "test.json"); }

TEST(UpdateSceneJson, AnUnchangedSceneKeepsEveryByte) {
  const Scene scene = parsed(kAuthored);
  EXPECT_EQ(updateSceneJson(kAuthored, scene, scene), kAuthored);
}

TEST(UpdateSceneJson, AChangedValueTouchesOnlyItsBytes) {
  const Scene before = parsed(kAuthored);
  Scene after = before;
  after.lights[0].intensity = 3;
  std::string expected = kAuthored;
  expected.replace(expected.find("1.50"), 4, "3");
  const std::string updated = updateSceneJson(kAuthored, before, after);
  EXPECT_EQ(updated, expected);
  EXPECT_EQ(parsed(updated).lights[0].intensity, 3);
}

TEST(UpdateSceneJson, ARemovedLightTakesOnlyItsEntry) {
  const Scene before = parsed(kAuthored);
  Scene after = before;
  after.lights.erase(after.lights.begin() + 1);
  const std::string updated = updateSceneJson(kAuthored, before, after);
  EXPECT_EQ(updated.find("directional"), std::string::npos) << updated;
  EXPECT_NE(updated.find(R"({ "intensity": 1.50, "type": "point", "position": [0, 2, 0] })"), std::string::npos) << updated;
  EXPECT_NE(updated.find(R"("ambient":[0.1, 0.1,0.1],)"), std::string::npos) << updated;
  EXPECT_EQ(parsed(updated).lights.size(), 1u);
}

TEST(UpdateSceneJson, AnAddedLightIsAppendedAndTheRestKept) {
  const Scene before = parsed(kAuthored);
  Scene after = before;
  after.lights.push_back(Light::spot({1, 3, 0}, {0, -1, 0}));
  const std::string updated = updateSceneJson(kAuthored, before, after);
  const std::string upToTheLastLight = kAuthored.substr(0, kAuthored.find("[0,-1,0]}") + 9);
  EXPECT_TRUE(updated.starts_with(upToTheLastLight)) << updated;
  const Scene back = parsed(updated);
  ASSERT_EQ(back.lights.size(), 3u);
  EXPECT_EQ(back.lights[2].type, LightType::Spot);
  EXPECT_EQ(back.lights[2].position, glm::vec3(1, 3, 0));
  EXPECT_NE(updated.find(R"("objects": [ { "mesh": "sphere" } ])"), std::string::npos) << updated;
}

// "version": 1 is today's format, written or not; a newer one is refused, and its other keys are
// not read (an area light there is no error of its own).
TEST(SceneFormatVersion, OneIsTodaysAndNewerIsRefusedAlone) {
  EXPECT_EQ(parsed(R"({"version": 1, "ambient": [0.5, 0.5, 0.5]})").ambient, glm::vec3(0.5f));
  const SceneReading newer = readSceneLeniently(R"({"version": 3, "lights": [{"type": "area"}]})", ".", "new.json");
  ASSERT_EQ(newer.problems.size(), 1u);
  EXPECT_NE(newer.problems[0].find("new.json: version 3: the file is in a newer scene format"), std::string::npos);
  const SceneReading half = readSceneLeniently(R"({"version": 1.5})", ".", "half.json");
  ASSERT_EQ(half.problems.size(), 1u);
  EXPECT_NE(half.problems[0].find("version 1.5 must be a whole number"), std::string::npos) << half.problems[0];
}

// KHR_texture_transform's rotation as the Khronos sample renderer applies it and the
// TextureTransformTest asset's markers require (issue 26; not this code's own derivation):
// u' = cos r u + sin r v, v' = −sin r u + cos r v in glTF's UV space, after the scale and before
// the offset.
TEST(TextureMapping, RotationTurnsAsTheKhronosRendererDoes) {
  TextureMapping m;
  m.rotation = 90;
  const glm::vec3 turned = m.matrix() * glm::vec3(1, 0, 1);
  EXPECT_NEAR(turned.x, 0, 1e-6f);
  EXPECT_NEAR(turned.y, -1, 1e-6f);
  m.rotation = 30;
  m.scale = {2, 1};
  m.offset = {0.25f, 0.5f};
  const float c = std::cos(glm::radians(30.0f)), s = std::sin(glm::radians(30.0f));
  const glm::vec2 uv{0.3f, 0.7f}, scaled{0.6f, 0.7f};
  const glm::vec3 out = m.matrix() * glm::vec3(uv, 1);
  EXPECT_NEAR(out.x, c * scaled.x + s * scaled.y + 0.25f, 1e-6f);
  EXPECT_NEAR(out.y, -s * scaled.x + c * scaled.y + 0.5f, 1e-6f);
}

TEST(ApplySetting, TakesJsonNumbersListsAndBareWords) {
  const Scene scene = parsed(kAuthored);
  EXPECT_EQ(applySetting(scene, "lights[0].intensity", "2").lights[0].intensity, 2);
  EXPECT_EQ(applySetting(scene, "ambient", "0.5,0.25,0").ambient, glm::vec3(0.5f, 0.25f, 0));
  EXPECT_EQ(applySetting(scene, "ambient", "[1, 0, 0]").ambient, glm::vec3(1, 0, 0));
  EXPECT_EQ(applySetting(scene, "lightFalloff", "gltf").lightFalloff, LightFalloff::Gltf);  // a bare word
  EXPECT_EQ(scene.lightFalloff, LightFalloff::ConstantLinearQuadratic) << "the input scene is not changed";
  // A bare word for a type reaches the reader like any value: a spot needs what a point lacks.
  try {
    applySetting(scene, "lights[0].type", "spot");
    FAIL() << "a point became a spot with no direction";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("lights[0].type=spot: lights[0] (spot light) has no direction"), std::string::npos)
        << e.what();
  }
}

TEST(ApplySetting, AnInvalidValueGetsTheReadersMessageAndAnUnknownNameItsOwn) {
  const Scene scene = parsed(kAuthored);
  try {
    applySetting(scene, "lights[0].intensity", "-1");
    FAIL() << "a negative intensity was accepted";
  } catch (const SceneError& e) {
    ASSERT_FALSE(e.problems().empty());
    EXPECT_EQ(e.problems()[0].rfind("lights[0].intensity=-1: ", 0), 0u) << e.problems()[0];
    EXPECT_NE(e.problems()[0].find("is negative"), std::string::npos) << e.problems()[0];
  }
  try {
    applySetting(scene, "lights[7].intensity", "1");
    FAIL() << "a light that is not there was set";
  } catch (const UnknownSettingError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("lights[7].intensity: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace lightpack
