// The shadow plan (include/lightpack/shadows.hpp, docs/shadows.md): the budget and its order,
// the cube faces' matrices against cubeFaceOf (which shaders/lightpack/shadows.glsl mirrors),
// cascades that cover the view and keep their texel grid, and the scene file's `shadow`.
#include "lightpack/gltf.hpp"
#include "lightpack/scene_assets.hpp"
#include "lightpack/scene_io.hpp"
#include "lightpack/shadows.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <random>

namespace lightpack {
namespace {

Bounds box(glm::vec3 lo, glm::vec3 hi) {
  Bounds b;
  b.add(lo);
  b.add(hi);
  return b;
}

FrameView viewOf(glm::vec3 eye, glm::vec3 target) {
  Camera camera;
  camera.position = eye;
  camera.target = target;
  camera.far = 60;
  return FrameView::of(camera, {640, 360});
}

TEST(ShadowPlan, CubeFaceOfGivesHandComputedFaces) {
  const CubeFaceHit x = cubeFaceOf({2, 1, 0});  // +X: sc = -z = 0, tc = -y = -1, over |x| = 2
  EXPECT_EQ(x.face, 0);
  EXPECT_FLOAT_EQ(x.uv.x, 0.5f);
  EXPECT_FLOAT_EQ(x.uv.y, 0.25f);
  EXPECT_FLOAT_EQ(x.depth, 2);
  const CubeFaceHit y = cubeFaceOf({0.5f, -4, 1});  // −Y: sc = x, tc = -z
  EXPECT_EQ(y.face, 3);
  EXPECT_FLOAT_EQ(y.uv.x, (0.5f / 4 + 1) / 2);
  EXPECT_FLOAT_EQ(y.uv.y, (-1.0f / 4 + 1) / 2);
  EXPECT_EQ(cubeFaceOf({0, 0, -3}).face, 5);
  // The depth a face stores: glm::perspective's, 0 at near and 1 at far.
  EXPECT_NEAR(cubeWindowDepth(0.1f, 0.1f, 10), 0, 1e-6);
  EXPECT_NEAR(cubeWindowDepth(10, 0.1f, 10), 1, 1e-6);
}

TEST(ShadowPlan, EachCubeFaceDrawsEveryDirectionWhereCubeFaceOfReadsIt) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1, 1);
  const glm::vec3 light{1, 2, -3};
  const float near = 0.05f, far = 30, tangent = cubeFaceTangent(1024);
  for (int i = 0; i < 2000; ++i) {
    const glm::vec3 v = glm::vec3(u(rng), u(rng), u(rng)) * 10.0f;
    if (glm::length(v) < 0.5f) continue;
    const CubeFaceHit hit = cubeFaceOf(v);
    const glm::vec4 clip = cubeFaceViewProjection(light, hit.face, near, far, tangent) * glm::vec4(light + v, 1);
    const glm::vec3 window = glm::vec3(clip) / clip.w * 0.5f + 0.5f;
    // The shader's lookup: the face's uv, scaled about the middle by 1 / tangent (the border).
    const glm::vec2 expected = 0.5f + (hit.uv - 0.5f) / tangent;
    EXPECT_NEAR(window.x, expected.x, 1e-5) << i;
    EXPECT_NEAR(window.y, expected.y, 1e-5) << i;
    EXPECT_NEAR(window.z, cubeWindowDepth(hit.depth, near, far), 1e-5) << i;
  }
}

TEST(ShadowPlan, TheBudgetTakesTheMostImportantLights) {
  std::vector<Light> lights;
  for (int i = 0; i < 20; ++i) {  // intensity rises with the index, except that 0 and 1 tie
    lights.push_back(Light::spot({static_cast<float>(i), 4, 0}, {0, -1, 0}).withIntensity(i < 2 ? 1.0f : static_cast<float>(i)).withShadow());
  }
  lights.push_back(Light::directional({0, -1, 0}).withIntensity(1).withShadow());
  lights.push_back(Light::directional({1, -1, 0}).withIntensity(3).withShadow());
  lights.push_back(Light::point({0, 2, 0}));  // asks for none
  const ShadowPlan plan = planShadows(lights, LightFalloff::ConstantLinearQuadratic, viewOf({0, 5, 10}, {0, 0, 0}),
                                      box({-10, 0, -10}, {10, 2, 10}));
  ASSERT_EQ(plan.maps.size(), static_cast<std::size_t>(kMaxShadowedLights + 1));
  // By importance (the lecture's falloff is 1 at the eye for all: no attenuation): spots 19 … 4
  // in slots 0 … 15, then the brighter directional light (21, intensity 3; spot 3 ties with it
  // and goes first, over the budget).
  for (int s = 0; s < kMaxShadowedLights; ++s) {
    EXPECT_EQ(plan.maps[static_cast<std::size_t>(s)].light, 19 - s);
    EXPECT_EQ(plan.maps[static_cast<std::size_t>(s)].slot, s);
    EXPECT_EQ(plan.maps[static_cast<std::size_t>(s)].firstLayer, s);
  }
  const ShadowMap& sun = plan.maps.back();
  EXPECT_EQ(sun.light, 21);
  EXPECT_EQ(sun.kind, ShadowKind::Cascades);
  EXPECT_EQ(sun.slot, kMaxShadowedLights);  // the 17th map: slots follow the plan
  EXPECT_EQ(sun.firstLayer, kMaxShadowedLights);
  EXPECT_EQ(plan.refused, (std::vector<int>{0, 1, 2, 3, 20}));
  EXPECT_EQ(plan.layers, kShadowCascades + kMaxShadowedLights);
  EXPECT_EQ(plan.layerSize, 1024);
}

TEST(ShadowPlan, TiesGoToTheLowerIndexAndImportanceIsBrightnessTimesFalloff) {
  const Light a = Light::point({3, 0, 0}).withColor({1, 0.5f, 0}).withIntensity(2).withAttenuation(1, 0, 1);
  EXPECT_FLOAT_EQ(shadowImportance(a, LightFalloff::ConstantLinearQuadratic, {0, 0, 0}), 2.0f / 10);  // 2 × 1 / (1 + 3²)
  std::vector<Light> lights(kMaxShadowedLights + 1, Light::point({0, 1, 0}).withShadow());
  const ShadowPlan plan = planShadows(lights, LightFalloff::ConstantLinearQuadratic, viewOf({0, 5, 10}, {0, 0, 0}), box({-1, 0, -1}, {1, 1, 1}));
  EXPECT_EQ(plan.refused, std::vector<int>{kMaxShadowedLights});
  EXPECT_EQ(plan.layers, kMaxShadowedLights * kCubeFaces);
}

TEST(ShadowPlan, KindsLayersAndResolutions) {
  const std::vector<Light> lights = {
      Light::spot({0, 4, 0}, {0, -1, 0}).withOuterAngle(30).withShadow({.resolution = 512}),
      Light::spot({0, 4, 0}, {0, -1, 0}).withOuterAngle(70).withShadow(),  // wider than 60°: six faces
      Light::point({1, 1, 1}).withShadow({.resolution = 2048})};
  const ShadowPlan plan = planShadows(lights, LightFalloff::ConstantLinearQuadratic, viewOf({0, 5, 10}, {0, 0, 0}), box({-5, 0, -5}, {5, 1, 5}));
  ASSERT_EQ(plan.maps.size(), 3u);
  EXPECT_EQ(plan.maps[0].kind, ShadowKind::Perspective);
  EXPECT_EQ(plan.maps[1].kind, ShadowKind::Cube);
  EXPECT_EQ(plan.maps[2].kind, ShadowKind::Cube);
  EXPECT_EQ(plan.maps[0].firstLayer, 0);
  EXPECT_EQ(plan.maps[1].firstLayer, 1);
  EXPECT_EQ(plan.maps[2].firstLayer, 7);
  EXPECT_EQ(plan.layers, 13);
  EXPECT_EQ(plan.layerSize, 2048);
  // A 30° spot's map: 2 tan(1.05 × 30° + 1°) / 512 world units a texel per unit of depth.
  EXPECT_NEAR(plan.maps[0].texelPerDepth, 2 * std::tan(32.5 * M_PI / 180) / 512, 1e-7);
  // Nothing to cast or receive: no maps.
  EXPECT_TRUE(planShadows(lights, LightFalloff::ConstantLinearQuadratic, viewOf({0, 5, 10}, {0, 0, 0}), Bounds{}).maps.empty());
}

TEST(ShadowPlan, CascadesCoverTheViewOfTheScene) {
  const std::vector<Light> lights = {Light::directional({-0.5f, -1, -0.3f}).withShadow()};
  const FrameView view = viewOf({0, 6, 12}, {0, 0, 0});
  const Bounds scene = box({-20, 0, -20}, {20, 3, 20});
  const ShadowMap map = planShadows(lights, LightFalloff::ConstantLinearQuadratic, view, scene).maps.at(0);
  ASSERT_EQ(map.viewProjections.size(), static_cast<std::size_t>(kShadowCascades));
  for (int c = 1; c < kShadowCascades; ++c) EXPECT_GT(map.cascadeEnds[c], map.cascadeEnds[c - 1]);
  float farthest = 0;  // the farthest visible corner's view depth, within the far plane
  for (const glm::vec3& corner : scene.corners()) farthest = std::max(farthest, -(view.view * glm::vec4(corner, 1)).z);
  EXPECT_GE(map.cascadeEnds[kShadowCascades - 1], std::min(farthest, view.farPlane()));
  // Every point of the scene in view and in a cascade's slice is inside that cascade's box.
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 1);
  for (int i = 0; i < 5000; ++i) {
    const glm::vec3 p = glm::mix(scene.min, scene.max, glm::vec3(u(rng), u(rng), u(rng)));
    const glm::vec4 clip = view.projection * view.view * glm::vec4(p, 1);
    if (clip.w <= 0 || std::abs(clip.x) > clip.w || std::abs(clip.y) > clip.w) continue;
    const float depth = -(view.view * glm::vec4(p, 1)).z;
    int c = 0;
    while (c < kShadowCascades && depth > map.cascadeEnds[c]) ++c;
    if (c == kShadowCascades) continue;
    const glm::vec3 ndc = glm::vec3(map.viewProjections[static_cast<std::size_t>(c)] * glm::vec4(p, 1));
    EXPECT_LE(std::abs(ndc.x), 1.0f);
    EXPECT_LE(std::abs(ndc.y), 1.0f);
    EXPECT_LE(std::abs(ndc.z), 1.0f);
  }
}

TEST(ShadowPlan, CascadesKeepTheirTexelGridWhenTheCameraMoves) {
  const std::vector<Light> lights = {Light::directional({-0.5f, -1, -0.3f}).withShadow()};
  // Larger than the far plane reaches: the slices stay put (a smaller scene's reach moves in
  // steps of 1.25×, and between steps the same holds).
  const Bounds scene = box({-200, 0, -200}, {200, 3, 200});
  // Where a fixed world point falls in cascade 1, in texels: its fraction of a texel must not
  // change when the camera slides (snapped centres move by whole texels) or turns (the box's
  // size is that of a sphere).
  auto texelPhase = [&](glm::vec3 eye, glm::vec3 target) {
    const ShadowMap map = planShadows(lights, LightFalloff::ConstantLinearQuadratic, viewOf(eye, target), scene).maps.at(0);
    const glm::vec2 ndc = glm::vec2(map.viewProjections[1] * glm::vec4(1, 0.5f, -2, 1));
    const glm::vec2 texels = (ndc * 0.5f + 0.5f) * static_cast<float>(map.resolution);
    return texels - glm::floor(texels);
  };
  const glm::vec2 phase = texelPhase({0, 6, 12}, {0, 0, 0});
  for (const glm::vec3 slide : {glm::vec3(0.013f, 0, 0), glm::vec3(0.2f, 0.05f, -0.31f), glm::vec3(-1.7f, 0, 0.4f)}) {
    const glm::vec2 moved = texelPhase(glm::vec3(0, 6, 12) + slide, slide);
    for (int k = 0; k < 2; ++k) {
      const float d = std::abs(moved[k] - phase[k]);
      EXPECT_LT(std::min(d, 1 - d), 2e-2f) << "slide " << slide.x << " " << slide.y << " " << slide.z;
    }
  }
}

TEST(ShadowSettingsIo, ReadsWritesAndNamesBadValues) {
  const Scene scene = parseScene(R"({ "lights": [
      { "type": "point", "position": [0, 1, 0], "shadow": true },
      { "type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0], "outerAngle": 30,
        "shadow": { "resolution": 2048, "bias": 3 } },
      { "type": "directional", "direction": [0, -1, 0], "shadow": false } ] })", ".", "test.json");
  ASSERT_EQ(scene.lights.size(), 3u);
  EXPECT_EQ(scene.lights[0].shadow, ShadowSettings{});
  EXPECT_EQ(scene.lights[1].shadow, (ShadowSettings{.resolution = 2048, .normalOffset = 1.5f, .bias = 3}));
  EXPECT_FALSE(scene.lights[2].shadow);
  const std::string json = toJson(scene);
  EXPECT_NE(json.find(R"("shadow": true)"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("resolution": 2048)"), std::string::npos) << json;
  EXPECT_EQ(parseScene(json, ".", "again.json"), scene);

  std::string problems;
  try {
    parseScene(R"({ "lights": [
        { "type": "point", "position": [0, 1, 0], "shadow": { "resolution": 8, "bias": -1, "blur": 2 } },
        { "type": "point", "position": [0, 1, 0], "shadow": 1 },
        { "type": "point", "position": [0, 1, 0], "shadow": { "resolution": 100.5 } } ] })", ".", "bad.json");
  } catch (const SceneError& e) {
    problems = e.what();
  }
  for (const char* expected : {"lights[0].shadow.blur is an unknown key",
                               "lights[1].shadow must be true, false or an object of resolution, normalOffset and bias (not a number)",
                               "lights[2].shadow.resolution 100.5 is not a whole number"}) {
    EXPECT_NE(problems.find(expected), std::string::npos) << expected << "\n" << problems;
  }
  const Light bad = Light::point({0, 0, 0}).withShadow({.resolution = 8, .normalOffset = 1, .bias = -1});
  const auto found = validate(bad);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(describe(0, found[0]), "light 0: shadow.resolution 8 is outside [16, 8192] texels");
  EXPECT_EQ(describe(0, found[1]), "light 0: shadow.bias -1 is outside [0, 64] texels");
}

// glTF keeps `shadow` in the light's extras.lightpack (what convert writes, read back the same),
// and reads a node's extras.shadow (a custom property on a Blender light) too.
TEST(ShadowSettingsIo, GltfKeepsShadowsAndReadsThemFromNodes) {
  Scene scene = parseScene(R"({ "lights": [
      { "type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "outerAngle": 30, "shadow": { "bias": 4 } },
      { "type": "point", "position": [1, 2, 0] } ],
      "objects": [ { "mesh": "cube" } ] })", ".", "shadows.json");
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "lightpack-shadows.glb";
  writeGltf(scene, builtinAssets(scene), out);
  const LoadedScene back = loadGltf(out);
  ASSERT_EQ(back.scene.lights.size(), 2u);
  EXPECT_EQ(back.scene.lights[0].shadow, scene.lights[0].shadow);
  EXPECT_FALSE(back.scene.lights[1].shadow);
  std::filesystem::remove(out);

  const std::string gltf = R"({ "asset": { "version": "2.0" }, "extensionsUsed": ["KHR_lights_punctual"],
      "extensions": { "KHR_lights_punctual": { "lights": [ { "type": "point" }, { "type": "point" } ] } },
      "scenes": [ { "nodes": [0, 1] } ], "scene": 0,
      "nodes": [ { "extensions": { "KHR_lights_punctual": { "light": 0 } }, "extras": { "shadow": true } },
                 { "extensions": { "KHR_lights_punctual": { "light": 1 } },
                   "extras": { "lightpack": { "shadow": { "resolution": 512 } } } } ] })";
  const LoadedScene nodes = loadGltfFromMemory(std::vector<unsigned char>(gltf.begin(), gltf.end()), false, ".", "nodes.gltf");
  ASSERT_EQ(nodes.scene.lights.size(), 2u);
  EXPECT_EQ(nodes.scene.lights[0].shadow, ShadowSettings{});
  EXPECT_EQ(nodes.scene.lights[1].shadow, ShadowSettings{.resolution = 512});
}

}  // namespace
}  // namespace lightpack
