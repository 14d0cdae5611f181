// Scene files: defaults, rotation order, matrix, round trip, messages with JSON paths.
#include "lightpack/scene_io.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace lightpack {
namespace {

Scene parse(const std::string& json) { return parseScene(json, ".", "test.json"); }

std::string problemsOf(const std::string& json) {
  try {
    parse(json);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no problem)";
}

TEST(SceneIo, DefaultsAreTheDocumentedOnes) {
  const Scene s = parse(R"({
    "lights": [ { "type": "point", "position": [1, 2, 3] },
                { "type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "outerAngle": 30 } ],
    "materials": { "m": {} },
    "objects": [ { "mesh": "cube", "material": "m" } ] })");
  EXPECT_EQ(s.ambient, glm::vec3(0));
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].color, glm::vec3(1));
  EXPECT_EQ(s.lights[0].intensity, 1.0f);
  EXPECT_EQ(s.lights[0].attenuation, (Attenuation{1, 0, 0}));
  EXPECT_FALSE(s.lights[0].range);
  EXPECT_EQ(s.lights[1].effectiveInnerAngle(), 30.0f);  // innerAngle defaults to outerAngle
  const Material& m = s.materials.at("m").material;
  EXPECT_EQ(m.baseColor, glm::vec3(1));
  EXPECT_EQ(m.specularColor, glm::vec3(0));
  EXPECT_EQ(m.shininess, 32.0f);
  EXPECT_EQ(s.objects[0].scale, glm::vec3(1));
}

TEST(SceneIo, RotationIsXThenYThenZ) {
  const Scene s = parse(R"({ "objects": [ { "mesh": "cube", "rotation": [90, 90, 0] } ] })");
  // Rx(90) takes +Y to +Z; then Ry(90) takes +Z to +X. So R * (0, 1, 0) = (1, 0, 0).
  const glm::vec4 y = s.objects[0].worldMatrix() * glm::vec4(0, 1, 0, 0);
  EXPECT_NEAR(y.x, 1, 1e-6);
  EXPECT_NEAR(y.y, 0, 1e-6);
  EXPECT_NEAR(y.z, 0, 1e-6);
  // And with Z: Rz(90) after Rx(90): +Y -> +Z (Rx) -> +Z (Rz keeps Z).
  const Scene t = parse(R"({ "objects": [ { "mesh": "cube", "rotation": [90, 0, 90] } ] })");
  const glm::vec4 y2 = t.objects[0].worldMatrix() * glm::vec4(0, 1, 0, 0);
  EXPECT_NEAR(y2.z, 1, 1e-6);
}

TEST(SceneIo, MatrixIsColumnMajorAndReplacesTheRest) {
  const Scene s = parse(R"({ "objects": [ { "mesh": "cube", "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 5,6,7,1] } ] })");
  const glm::vec4 origin = s.objects[0].worldMatrix() * glm::vec4(0, 0, 0, 1);
  EXPECT_EQ(origin, glm::vec4(5, 6, 7, 1));  // the last four numbers are the translation column
}

TEST(SceneIo, OrthographicCamera) {
  const Scene s = parse(R"({ "camera": { "type": "orthographic", "position": [0, 5, 0.001], "target": [0, 0, 0],
                                         "height": 4, "near": 1, "far": 10 } })");
  EXPECT_EQ(s.camera.type, Camera::Type::Orthographic);
  // Visible width = height * aspect: x = +4 (aspect 2, half-width 4) maps to NDC +1.
  const glm::vec4 edge = s.camera.projection(2.0f) * glm::vec4(4, 0, -5, 1);
  EXPECT_NEAR(edge.x / edge.w, 1.0f, 1e-6f);
}

TEST(SceneIo, RoundTripGivesTheSameScene) {
  const std::string source = R"({
    "camera": { "type": "perspective", "position": [0, 4, 8], "target": [0, 0.5, 0], "up": [0, 1, 0],
                "fovY": 50, "near": 0.2, "far": 80 },
    "ambient": [0.05, 0.04, 0.03],
    "environment": { "file": "neutral", "intensity": 0.8, "rotation": -45 },
    "lights": [
      { "type": "directional", "direction": [-0.3, -1, -0.2], "color": [1, 0.95, 0.9], "intensity": 0.5 },
      { "type": "point", "position": [2, 1, 0], "color": [1, 0.2, 0.2], "attenuation": [1, 0.09, 0.032] },
      { "type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "color": [1, 1, 1],
        "attenuation": [1, 0, 0.05], "outerAngle": 30, "innerAngle": 24, "range": 12 } ],
    "materials": { "floor": { "baseColor": [0.8, 0.8, 0.8], "texture": "textures/checker.png",
                              "specular": [0.4, 0.4, 0.4], "shininess": 32 } },
    "objects": [
      { "mesh": "plane", "material": "floor", "scale": [10, 1, 10] },
      { "mesh": "sphere", "material": "floor", "position": [0, 1, 0], "rotation": [10, 20, 30] },
      { "mesh": "cube", "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0.1,0.2,0.3,1] } ] })";
  const Scene first = parse(source);
  const std::string written = toJson(first);
  const Scene second = parse(written);
  EXPECT_EQ(first, second) << written;
  ASSERT_TRUE(second.environment.has_value());
  EXPECT_EQ(second.environment->rotation, -45);
  EXPECT_NE(written.find("0.09"), std::string::npos) << "floats are written in their short form";
  EXPECT_EQ(toJson(second), written);  // a fixed point
}

TEST(SceneIo, AlphaSidesAndMappingsReadAsDocumentedAndRoundTrip) {
  const Scene scene = parse(R"({
    "materials": {
      "leaf": { "model": "pbr", "texture": "leaf.png", "alpha": 0.9, "alphaMode": "mask", "alphaCutoff": 0.3,
                "doubleSided": true, "normalTexture": "n.png",
                "mappings": { "texture": { "offset": [0.5, 0], "scale": [2, 2], "rotation": 90, "texCoord": 1,
                                           "wrapS": "mirrored-repeat", "wrapT": "clamp-to-edge",
                                           "magFilter": "nearest", "minFilter": "nearest-mipmap-linear" },
                              "normalTexture": { "scale": [4, 4] } } },
      "glass": { "alpha": 0.25, "alphaMode": "blend" } } })");
  const SceneMaterial& leaf = scene.materials.at("leaf");
  EXPECT_EQ(leaf.material.alphaMode, AlphaMode::Mask);
  EXPECT_FLOAT_EQ(leaf.material.alpha, 0.9f);
  EXPECT_FLOAT_EQ(leaf.material.alphaCutoff, 0.3f);
  EXPECT_EQ(leaf.material.doubleSided, std::optional<bool>(true));
  const TextureMapping& base = leaf.mapping(TextureSlot::BaseColor);
  EXPECT_EQ(base.offset, glm::vec2(0.5f, 0));
  EXPECT_EQ(base.texCoord, 1);
  EXPECT_EQ(base.wrapS, TextureWrap::MirroredRepeat);
  EXPECT_EQ(base.wrapT, TextureWrap::ClampToEdge);
  EXPECT_EQ(base.magFilter, TextureFilter::Nearest);
  EXPECT_EQ(base.minFilter, TextureFilter::NearestMipmapLinear);
  EXPECT_EQ(leaf.mapping(TextureSlot::Normal).scale, glm::vec2(4, 4));
  EXPECT_EQ(scene.materials.at("glass").material.alphaMode, AlphaMode::Blend);
  EXPECT_EQ(scene.materials.at("glass").material.doubleSided, std::nullopt) << "unset unless given";
  // KHR_texture_transform's matrix: T(0.5, 0) · R(90°) · S(2, 2) takes (1, 0) to (0.5, 0) + R(2, 0)
  // = (0.5, −2), R turning (u, v) into (cos u + sin v, −sin u + cos v) as the Khronos renderer and
  // the TextureTransformTest asset have it (this test once shared the opposite sign with the code).
  const glm::vec3 moved = base.matrix() * glm::vec3(1, 0, 1);
  EXPECT_NEAR(moved.x, 0.5f, 1e-6f);
  EXPECT_NEAR(moved.y, -2.0f, 1e-6f);
  const std::string written = toJson(scene);
  EXPECT_EQ(parse(written), scene) << written;
}

TEST(SceneIo, BadAlphaAndMappingValuesAreNamed) {
  const std::string problems = problemsOf(R"({ "materials": {
    "a": { "alphaMode": "half", "alpha": 2, "doubleSided": "yes" },
    "b": { "mappings": { "normalTexture": {} } },
    "c": { "model": "pbr", "mappings": { "texture": { "texCoord": 2, "wrapS": "tile", "spin": 1 } } } } })");
  for (const char* expected : {"materials.a.alpha 2 is outside [0, 1]", "materials.a.alphaMode \"half\" must be \"opaque\", \"mask\" or \"blend\"",
                               "materials.a.doubleSided must be true or false, not a string",
                               "materials.b.mappings.normalTexture is not a texture slot of a blinn-phong material",
                               "materials.c.mappings.texture.texCoord 2 must be 0 or 1",
                               "materials.c.mappings.texture.wrapS \"tile\" must be one of \"repeat\", \"clamp-to-edge\", \"mirrored-repeat\"",
                               "materials.c.mappings.texture.spin is an unknown key"}) {
    EXPECT_NE(problems.find(expected), std::string::npos) << expected << "\n" << problems;
  }
}

// "model": "unlit" (KHR_materials_unlit): the base colour, its texture and coverage; lit keys are
// named as what an unlit material does not have; written back as read.
TEST(SceneIo, UnlitMaterialsTakeTheBaseColourAloneAndRoundTrip) {
  const Scene scene = parse(R"({ "materials": {
    "sign": { "model": "unlit", "baseColor": [0.2, 0.4, 0.6], "texture": "sign.png", "alpha": 0.5, "alphaMode": "blend",
              "doubleSided": true } } })");
  const SceneMaterial& sign = scene.materials.at("sign");
  EXPECT_EQ(sign.material.model, ShadingModel::Unlit);
  EXPECT_EQ(sign.material.baseColor, glm::vec3(0.2f, 0.4f, 0.6f));
  EXPECT_EQ(sign.texture, "sign.png");
  const std::string written = toJson(scene);
  EXPECT_NE(written.find("\"unlit\""), std::string::npos) << written;
  EXPECT_EQ(written.find("metallic"), std::string::npos) << written;
  EXPECT_EQ(parse(written), scene) << written;
  const std::string problems = problemsOf(R"({ "materials": {
    "u": { "model": "unlit", "roughness": 0.5, "mappings": { "normalTexture": {} } } } })");
  for (const char* expected : {"materials.u.roughness is an unknown key (an unlit material shows its base colour as it is, lit by nothing)",
                               "materials.u.mappings.normalTexture is not a texture slot of an unlit material"}) {
    EXPECT_NE(problems.find(expected), std::string::npos) << expected << "\n" << problems;
  }
}

// KHR_materials_ior and _specular's keys: read, checked, and written only where not the default.
TEST(SceneIo, IorAndSpecularKeysReadCheckAndRoundTrip) {
  const Scene scene = parse(R"({ "materials": {
    "glass": { "model": "pbr", "ior": 1.33, "specularWeight": 0.5, "specularColor": [1, 0.8, 0.6] },
    "plain": { "model": "pbr" } } })");
  const Material& glass = scene.materials.at("glass").material;
  EXPECT_FLOAT_EQ(glass.ior, 1.33f);
  EXPECT_FLOAT_EQ(glass.specularWeight, 0.5f);
  EXPECT_EQ(glass.specularTint, glm::vec3(1, 0.8f, 0.6f));
  const float r = (1.33f - 1) / (1.33f + 1);
  EXPECT_NEAR(dielectricF0(glass).y, r * r * 0.8f, 1e-7f);
  EXPECT_NEAR(dielectricF0(scene.materials.at("plain").material).x, 0.04f, 1e-8f) << "(0.5 / 2.5)² by hand";
  const std::string written = toJson(scene);
  EXPECT_EQ(parse(written), scene) << written;
  EXPECT_EQ(written.find("\"ior\": 1.5"), std::string::npos) << "defaults are not written: " << written;
  const std::string problems = problemsOf(R"({ "materials": {
    "a": { "model": "pbr", "ior": 0.9, "specularWeight": 2 }, "b": { "ior": 1.5 } } })");
  for (const char* expected : {"materials.a.ior 0.9 must be ≥ 1, or 0", "materials.a.specularWeight 2 is outside [0, 1]",
                               "materials.b.ior is an unknown key (it belongs to \"model\": \"pbr\" materials)"}) {
    EXPECT_NE(problems.find(expected), std::string::npos) << expected << "\n" << problems;
  }
}

// KHR_materials_clearcoat's keys: read, checked, written only where not the default, PBR's alone.
TEST(SceneIo, ClearcoatKeysReadCheckAndRoundTrip) {
  const Scene scene = parse(R"({ "materials": {
    "lacquer": { "model": "pbr", "clearcoat": 1, "clearcoatRoughness": 0.1 }, "plain": { "model": "pbr" } } })");
  const Material& lacquer = scene.materials.at("lacquer").material;
  EXPECT_FLOAT_EQ(lacquer.clearcoat, 1);
  EXPECT_FLOAT_EQ(lacquer.clearcoatRoughness, 0.1f);
  const std::string written = toJson(scene);
  EXPECT_EQ(parse(written), scene) << written;
  EXPECT_EQ(written.find("\"clearcoat\": 0"), std::string::npos) << "defaults are not written: " << written;
  const std::string problems = problemsOf(R"({ "materials": {
    "a": { "model": "pbr", "clearcoat": -0.5, "clearcoatRoughness": 2 }, "b": { "clearcoat": 1 } } })");
  for (const char* expected : {"materials.a.clearcoat -0.5 is outside [0, 1]", "materials.a.clearcoatRoughness 2 is outside [0, 1]",
                               "materials.b.clearcoat is an unknown key (it belongs to \"model\": \"pbr\" materials)"}) {
    EXPECT_NE(problems.find(expected), std::string::npos) << expected << "\n" << problems;
  }
}

// The extensions' texture keys: read into their slots with their mappings, the coat normal map's
// scale with them, written back (a slot's mapping under its key), and PBR's alone.
TEST(SceneIo, ExtensionTextureKeysReadAndRoundTrip) {
  const Scene scene = parse(R"({ "materials": { "lacquer": { "model": "pbr", "clearcoat": 1,
    "specularTexture": "w.png", "specularColorTexture": "tint.png", "clearcoatTexture": "coat.png",
    "clearcoatRoughnessTexture": "rough.png", "clearcoatNormalTexture": "bumps.png", "clearcoatNormalScale": 0.5,
    "mappings": { "clearcoatNormalTexture": { "scale": [2, 2], "texCoord": 1 } } } } })");
  const SceneMaterial& m = scene.materials.at("lacquer");
  EXPECT_EQ(m.specularTexture, "w.png");
  EXPECT_EQ(m.specularColorTexture, "tint.png");
  EXPECT_EQ(m.clearcoatTexture, "coat.png");
  EXPECT_EQ(m.clearcoatRoughnessTexture, "rough.png");
  EXPECT_EQ(m.clearcoatNormalTexture, "bumps.png");
  EXPECT_FLOAT_EQ(m.material.clearcoatNormalScale, 0.5f);
  EXPECT_EQ(m.mapping(TextureSlot::ClearcoatNormal).scale, glm::vec2(2));
  EXPECT_EQ(m.mapping(TextureSlot::ClearcoatNormal).texCoord, 1);
  const std::string written = toJson(scene);
  EXPECT_EQ(parse(written), scene) << written;
  const std::string problems = problemsOf(R"({ "materials": {
    "a": { "clearcoatTexture": "coat.png" }, "b": { "model": "pbr", "clearcoatNormalScale": "big" },
    "c": { "model": "pbr", "mappings": { "sheenTexture": {} } } } })");
  for (const char* expected : {"materials.a.clearcoatTexture is an unknown key (it belongs to \"model\": \"pbr\" materials)",
                               "materials.b.clearcoatNormalScale", "materials.c.mappings.sheenTexture is not a texture slot (texture, "}) {
    EXPECT_NE(problems.find(expected), std::string::npos) << expected << "\n" << problems;
  }
}

TEST(SceneIo, WriteSceneIsAtomicAndReadable) {
  const auto dir = std::filesystem::temp_directory_path() / "lightpack-scene-io-test";
  std::filesystem::create_directories(dir);
  const Scene s = parse(R"({ "lights": [ { "type": "point", "position": [1, 2, 3] } ] })");
  writeScene(dir / "out.json", s);
  EXPECT_EQ(loadScene(dir / "out.json"), s);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1) << "no temporary left";
  std::filesystem::remove_all(dir);
}

TEST(SceneIo, SyntaxErrorsGiveLineAndColumn) {
  EXPECT_EQ(problemsOf("{\n  \"ambient\": [0, 0, 0],\n  \"lights\": [ oops ]\n}"),
            "test.json:3:15: syntax error while parsing value - invalid literal; last read: '\"lights\": [ o'");
}

TEST(SceneIo, EveryProblemIsListedWithItsPath) {
  const std::string problems = problemsOf(R"({
    "ambient": [0, 0],
    "lights": [ { "type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0], "outerAngle": 30, "innerAngle": 40 } ],
    "objects": [ { "mesh": "cube", "colour": [1, 0, 0] } ] })");
  EXPECT_EQ(problems,
            "test.json: ambient must be an array of 3 numbers, not 2 values\n"
            "test.json: lights[0].innerAngle 40° is larger than outerAngle 30°\n"
            "test.json: objects[0].colour is an unknown key; an object takes mesh, material, name, position, rotation, "
            "scale, matrix");
}

TEST(SceneIo, PathsStayInsideTheScenesFolder) {
  EXPECT_NO_THROW(resolveInside(".", "textures/a.png", "t"));
  EXPECT_NO_THROW(resolveInside(".", "textures/../textures/a.png", "t"));
  EXPECT_THROW(resolveInside(".", "../a.png", "t"), Error);
  EXPECT_THROW(resolveInside(".", "textures/../../a.png", "t"), Error);
  EXPECT_THROW(resolveInside(".", "/etc/passwd", "t"), Error);
  EXPECT_THROW(resolveInside(".", "file:///etc/passwd", "t"), Error);
  EXPECT_THROW(resolveInside(".", "C:/Windows/a.png", "t"), Error);
  EXPECT_THROW(resolveInside(".", "", "t"), Error);
}

TEST(SceneIo, SymbolicLinksCannotEscape) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "lightpack-symlink-test";
  fs::remove_all(dir);
  fs::create_directories(dir / "scene");
  fs::create_directory_symlink("/etc", dir / "scene" / "link");
  EXPECT_THROW(resolveInside(dir / "scene", "link/passwd", "objects[0].mesh"), Error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lightpack
