// glTF import against hand-computed expectations, export round trips, and hostile files.
#include "test_support.hpp"
#include "lightpack/gltf.hpp"
#include "lightpack/scene_io.hpp"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <webp/encode.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>

namespace lightpack {
namespace {

namespace fs = std::filesystem;
const fs::path kFixtures = fs::path(LIGHTPACK_SOURCE_DIR) / "tests/gltf";

void expectNear(glm::vec3 a, glm::vec3 b, const std::string& what, float tolerance = 1e-5f) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tolerance) << what << "[" << i << "]";
}

class GoodFixture : public testing::TestWithParam<const char*> {};

TEST_P(GoodFixture, LightsAreTheExpectedLightpackLights) {
  const LoadedScene g = loadGltf(kFixtures / "good" / GetParam());
  const std::vector<Light>& l = g.scene.lights;
  ASSERT_EQ(l.size(), 4u);
  // Light 0, point, on node 2 under node 1 (T(0,1,0) S(2)) under node 0 (T(1,2,3) Ry(90°)):
  // position = T(1,2,3) Ry(90°) (0, 1, 0) = (1, 3, 3).
  EXPECT_EQ(l[0].type, LightType::Point);
  expectNear(l[0].position, {1, 3, 3}, "light 0 position");
  expectNear(l[0].color, {1, 0.5f, 0.25f}, "light 0 color");
  EXPECT_FLOAT_EQ(l[0].intensity, 3);
  EXPECT_EQ(g.scene.lightFalloff, LightFalloff::Gltf);  // the extension's inverse square law, exactly
  EXPECT_EQ(l[0].attenuation, Attenuation{});           // the lecture's terms do not apply
  ASSERT_TRUE(l[0].range);
  EXPECT_FLOAT_EQ(*l[0].range, 10);
  // Light 1, spot with the extension's defaults (inner 0, outer pi/4), node rotation Rx(-90°)
  // under Ry(90°): direction = Ry(90°) Rx(-90°) (0, 0, -1) = Ry(90°) (0, -1, 0) = (0, -1, 0).
  EXPECT_EQ(l[1].type, LightType::Spot);
  expectNear(l[1].position, {1, 2, 3}, "light 1 position");
  expectNear(glm::normalize(l[1].direction), {0, -1, 0}, "light 1 direction");
  EXPECT_NEAR(l[1].outerAngle, 45, 1e-4);
  ASSERT_TRUE(l[1].innerAngle);
  EXPECT_NEAR(*l[1].innerAngle, 0, 1e-6);
  EXPECT_FALSE(l[1].range);
  // Light 2, directional, rotation Rx(-45°): (0, 0, -1) -> (0, -sin 45°, -cos 45°).
  EXPECT_EQ(l[2].type, LightType::Directional);
  expectNear(glm::normalize(l[2].direction), {0, -0.70710678f, -0.70710678f}, "light 2 direction");
  EXPECT_FLOAT_EQ(l[2].intensity, 2);
  EXPECT_EQ(l[2].attenuation, Attenuation{});
  // Light 3, spot with outer = pi/2 (accepted) and inner 0.5 rad = 28.6479°.
  expectNear(l[3].position, {0, 5, 0}, "light 3 position");
  expectNear(glm::normalize(l[3].direction), {0, 0, -1}, "light 3 direction");
  EXPECT_NEAR(l[3].outerAngle, 90, 1e-4);
  EXPECT_NEAR(*l[3].innerAngle, 28.647890f, 1e-4);
}

TEST_P(GoodFixture, MeshesMaterialsAndCamera) {
  const LoadedScene g = loadGltf(kFixtures / "good" / GetParam());
  ASSERT_EQ(g.scene.objects.size(), 4u);
  // Object 0: the quad with unsigned-byte indices, placed by a matrix at z = -2.
  const SceneObject& quad = g.scene.objects[0];
  const MeshData& mesh = g.assets.meshes.at(quad.mesh);
  EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(glm::vec3(quad.worldMatrix() * glm::vec4(mesh.positions[0], 1)), glm::vec3(-0.5f, -0.5f, -2));
  expectNear(mesh.normals[0], {0, 0, 1}, "generated normal");  // counter-clockwise in XY faces +Z
  EXPECT_EQ(mesh.uvs[0], glm::vec2(0, 0));  // glTF (0, 1) is the image's bottom-left: v flipped
  EXPECT_EQ(mesh.uvs[2], glm::vec2(1, 1));
  // The normalized unsigned byte and short UVs, and the uint indices, read the same.
  for (int o : {1, 2}) {
    const MeshData& m = g.assets.meshes.at(g.scene.objects[static_cast<std::size_t>(o)].mesh);
    EXPECT_EQ(m.uvs, mesh.uvs) << "object " << o;
    EXPECT_EQ(m.indices, mesh.indices) << "object " << o;
  }
  EXPECT_EQ(g.assets.meshes.at(g.scene.objects[3].mesh).indices, (std::vector<std::uint32_t>{0, 1, 2}));  // no indices
  // Material: base (0.8, 0.6, 0.4), metallic 0.25, roughness 0.5, imported as PBR exactly.
  const Material& m = g.scene.materials.at(quad.material).material;
  EXPECT_EQ(m.model, ShadingModel::Pbr);
  expectNear(m.baseColor, {0.8f, 0.6f, 0.4f}, "baseColor");
  EXPECT_FLOAT_EQ(m.metallic, 0.25f);
  EXPECT_FLOAT_EQ(m.roughness, 0.5f);
  // The lecture's mapping, on request (--shading blinn-phong):
  //   baseColor = base x 0.75 = (0.6, 0.45, 0.3); specular = 0.04 x 0.75 + base x 0.25 = (0.23, 0.18, 0.13)
  //   shininess = 2 / 0.5^4 - 2 = 30
  const LoadedScene mapped = loadGltf(kFixtures / "good" / GetParam(), ShadingModel::BlinnPhong);
  const Material& b = mapped.scene.materials.at(quad.material).material;
  EXPECT_EQ(b.model, ShadingModel::BlinnPhong);
  expectNear(b.baseColor, {0.6f, 0.45f, 0.3f}, "baseColor");
  expectNear(b.specularColor, {0.23f, 0.18f, 0.13f}, "specular");
  EXPECT_NEAR(b.shininess, 30, 1e-4);
  // Camera on a node at (0, 1, 6) looking down its -Z, yfov 0.8 rad = 45.8366°.
  expectNear(g.scene.camera.position, {0, 1, 6}, "camera position");
  // Its target is on that axis, as far as the centre of what is drawn: the quads and triangle
  // span z = -2 (the bounds' centre is at z = -2), so 8 ahead.
  expectNear(g.scene.camera.target, {0, 1, -2}, "camera target");
  EXPECT_NEAR(g.scene.camera.fovY, 45.836624f, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(ExternalBufferDataUriAndGlb, GoodFixture,
                         testing::Values("lights.gltf", "lights-embedded.gltf", "lights.glb"),
                         [](const testing::TestParamInfo<const char*>& p) {
                           std::string n = p.param;
                           for (char& c : n) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return n;
                         });

TEST(GltfImport, SpotWithoutItsSpotObjectGetsTheDefaultCone) {
  const LoadedScene g = loadGltf(kFixtures / "lenient/spot-without-spot-object.gltf");
  ASSERT_EQ(g.scene.lights.size(), 4u);
  EXPECT_NEAR(g.scene.lights[1].outerAngle, 45, 1e-4);  // pi/4
  EXPECT_NEAR(g.scene.lights[1].effectiveInnerAngle(), 0, 1e-6);
}

// Values of the wrong JSON type are reported at their path (fuzz/regressions/gltf/light-type-is-an-object
// made an uncaught nlohmann type_error of a light's "type": {}).
TEST(GltfImport, WrongJsonTypesAreReportedNotThrown) {
  const auto messageOf = [](const std::string& lights) {
    const std::string text = R"({"asset": {"version": "2.0"}, "extensionsUsed": ["KHR_lights_punctual"],
                                 "extensions": {"KHR_lights_punctual": {"lights": )" + lights + "}}}";
    try {
      loadGltfFromMemory(std::vector<unsigned char>(text.begin(), text.end()), false, ".", "bad.gltf");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(messageOf(R"([{"type": {}}])").find(R"(lights[0].type {} must be "directional", "point" or "spot")"),
            std::string::npos) << messageOf(R"([{"type": {}}])");
  EXPECT_NE(messageOf(R"([{"type": "spot", "spot": 3}])").find("lights[0].spot must be an object"), std::string::npos);
  EXPECT_NE(messageOf(R"([{"type": "spot", "spot": {"outerConeAngle": "wide"}}])").find("lights[0].spot must be an object"),
            std::string::npos);
}

TEST(GltfExport, RoundTripGivesTheSameLights) {
  // The glTF falloff: every light is KHR_lights_punctual's own, so the file says it exactly.
  Scene scene = parseScene(R"({
    "lightFalloff": "gltf",
    "lights": [
      { "type": "directional", "direction": [-0.3, -1, -0.2], "color": [1, 0.9, 0.8], "intensity": 0.7 },
      { "type": "point", "position": [2, 1, -3], "color": [1, 0.2, 0.2], "intensity": 4, "range": 0.5 },
      { "type": "spot", "position": [0, 4, 0], "direction": [0.2, -1, 0.1], "intensity": 6,
        "outerAngle": 35, "innerAngle": 20 },
      { "type": "spot", "position": [1, 3, 1], "direction": [0, 0, 1], "outerAngle": 90, "innerAngle": 0 },
      { "type": "directional", "direction": [0, 0, 1] } ],
    "objects": [ { "mesh": "cube", "position": [0, 0.5, 0] } ] })", kFixtures, "roundtrip.json");
  const SceneAssets assets = loadAssets(scene, "roundtrip.json");
  const fs::path out = fs::temp_directory_path() / "lightpack-roundtrip.glb";
  const std::vector<std::string> warnings = writeGltf(scene, assets, out);
  const LoadedScene back = loadGltf(out);
  ASSERT_EQ(back.scene.lights.size(), scene.lights.size());
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& a = scene.lights[i];
    const Light& b = back.scene.lights[i];
    EXPECT_EQ(a.type, b.type) << i;
    if (a.isPositional()) {
      expectNear(a.position, b.position, "position " + std::to_string(i));
    }
    if (a.type != LightType::Point) {
      expectNear(glm::normalize(a.direction), glm::normalize(b.direction), "direction " + std::to_string(i));
    }
    expectNear(a.color, b.color, "color " + std::to_string(i));
    EXPECT_NEAR(a.intensity, b.intensity, 1e-5f) << i;
    EXPECT_EQ(a.range.has_value(), b.range.has_value()) << i;
    if (a.range) {
      EXPECT_NEAR(*a.range, *b.range, 1e-5f) << i;
    }
    if (a.type == LightType::Spot) {
      EXPECT_NEAR(a.outerAngle, b.outerAngle, 1e-4f) << i;
      EXPECT_NEAR(a.effectiveInnerAngle(), b.effectiveInnerAngle(), 1e-4f) << i;
    }
  }
  fs::remove(out);
  EXPECT_EQ(back.scene.lightFalloff, LightFalloff::Gltf);
  // Every light here is expressible in glTF (inverse square, inner < outer), and no material is
  // named: nothing to warn about.
  EXPECT_EQ(warnings, std::vector<std::string>{});
}

TEST(GltfExport, PbrMaterialsRoundTripExactly) {
  // Every factor and every texture slot of a PBR material is glTF's own: written and read back
  // with no loss, and without a warning.
  const Scene scene = loadScene(kFixtures / "equivalent.json");
  const SceneAssets assets = loadAssets(scene, "equivalent.json");
  const fs::path out = fs::temp_directory_path() / "lightpack-pbr.glb";
  EXPECT_EQ(writeGltf(scene, assets, out), std::vector<std::string>{});
  const LoadedScene back = loadGltf(out);
  fs::remove(out);
  EXPECT_EQ(back.scene.lightFalloff, LightFalloff::Gltf);
  for (const auto& [name, m] : scene.materials) {  // each comes back under its own name
    ASSERT_TRUE(back.scene.materials.contains(name)) << name;
    const SceneMaterial& b = back.scene.materials.at(name);
    EXPECT_EQ(b.material, m.material) << name;
    EXPECT_EQ(b.texture.empty(), m.texture.empty()) << name;
    EXPECT_EQ(b.metallicRoughnessTexture.empty(), m.metallicRoughnessTexture.empty()) << name;
  }
  // The checker texture is embedded byte for byte, once, and both slots that use it name it.
  EXPECT_EQ(back.assets.embeddedImages.size(), 1u);
}

TEST(GltfExport, WhatGltfCannotSayComesBackFromExtras) {
  // The lecture's falloff, a hard edge, Blinn-Phong materials and ambient light: other viewers get
  // the nearest glTF; lightpack reads the originals back (extras.lightpack).
  const Scene scene = loadScene(fs::path(LIGHTPACK_SOURCE_DIR) / "examples/spotlights.json");
  const SceneAssets assets = loadAssets(scene, "spotlights.json");
  const fs::path out = fs::temp_directory_path() / "lightpack-extras.glb";
  writeGltf(scene, assets, out);
  const LoadedScene back = loadGltf(out);
  fs::remove(out);
  EXPECT_EQ(back.scene.lightFalloff, LightFalloff::ConstantLinearQuadratic);
  EXPECT_EQ(back.scene.ambient, scene.ambient);
  ASSERT_EQ(back.scene.lights.size(), scene.lights.size());
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    EXPECT_EQ(back.scene.lights[i].attenuation, scene.lights[i].attenuation) << i;
    EXPECT_FLOAT_EQ(back.scene.lights[i].intensity, scene.lights[i].intensity) << i;
    EXPECT_NEAR(back.scene.lights[i].effectiveInnerAngle(), scene.lights[i].effectiveInnerAngle(), 1e-5f) << i;
  }
  // Materials come back under the scene's names (glTF's material "name").
  const Material& floor = back.scene.materials.at("floor").material;
  EXPECT_EQ(floor.model, ShadingModel::BlinnPhong);
  EXPECT_EQ(floor.specularColor, scene.materials.at("floor").material.specularColor);
  EXPECT_EQ(floor.shininess, scene.materials.at("floor").material.shininess);
  EXPECT_EQ(back.scene.materials.at("white").material, scene.materials.at("white").material);
}

TEST(GltfExport, WarnsAboutWhatGltfCannotExpress) {
  const Scene scene = loadScene(fs::path(LIGHTPACK_SOURCE_DIR) / "examples/spotlights.json");
  const SceneAssets assets = loadAssets(scene, "spotlights.json");
  const fs::path out = fs::temp_directory_path() / "lightpack-spotlights.gltf";
  const std::vector<std::string> warnings = writeGltf(scene, assets, out, /*embed=*/true);
  auto has = [&](const std::string& text) {
    return std::any_of(warnings.begin(), warnings.end(), [&](const std::string& w) { return w.find(text) != std::string::npos; });
  };
  // Each says what other viewers will see.
  EXPECT_TRUE(has("lights[2]: attenuation (1, 0.7, 1.8) is the lecture's falloff: other viewers use the inverse "
                  "square law with intensity 0.666667")) << testing::PrintToString(warnings);
  EXPECT_TRUE(has("lights[0]: a hard-edged spot is not part of glTF"));
  EXPECT_TRUE(has("materials.floor: Blinn-Phong (specular (0.2, 0.2, 0.2), shininess 32) is not part of glTF: other "
                  "viewers show a dielectric of roughness 0.492"));
  EXPECT_TRUE(has("ambient (0.02, 0.02, 0.02) is not part of glTF: other viewers show no ambient light"));
  EXPECT_NO_THROW(loadGltf(out));
  fs::remove(out);
}

using Hostile = test_support::FileAndMessage;

class HostileFile : public testing::TestWithParam<Hostile> {};

TEST_P(HostileFile, IsRejectedWithItsMessage) {
  try {
    loadGltf(kFixtures / "hostile" / GetParam().file);
    FAIL() << "accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().message), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Guards, HostileFile,
    testing::Values(
        Hostile{"uri-absolute.gltf", "buffers[0].uri \"/etc/passwd\" is absolute"},
        Hostile{"uri-escapes.gltf", "buffers[0].uri \"../good/lights.bin\" leaves the scene's folder"},
        Hostile{"uri-http.gltf", "buffers[0].uri \"http://example.com/lights.bin\" is a URI"},
        Hostile{"uri-file-scheme.gltf", "buffers[0].uri \"file:///etc/passwd\" is a URI"},
        Hostile{"uri-directory.gltf", "buffers[0].uri \"a-directory.bin\" names a directory"},
        Hostile{"uri-missing.gltf", "buffers[0].uri \"no-such-file.bin\": no such file"},
        Hostile{"uri-data-not-base64.gltf", "buffers[0].uri is a data URI that is not base64"},
        Hostile{"image-uri-escapes.gltf", "images[0].uri \"../../../etc/x.png\" leaves the scene's folder"},
        Hostile{"accessor-past-view.gltf", "accessors[0] offset 0 + 400 elements x stride 12 runs past its buffer view"},
        Hostile{"accessor-offset-past-view.gltf", "accessors[0] offset 1000 + 4 elements x stride 12 runs past"},
        Hostile{"view-past-buffer.gltf", "bufferViews[0] offset 0 + length 100000 runs past its buffer"},
        Hostile{"view-index-invalid.gltf", "accessors[0] has no valid bufferView"},
        Hostile{"node-cycle.gltf", "nodes[2].children[0] node 1 already has parent 0"},
        Hostile{"node-self-child.gltf", "nodes[2].children[0] is the node itself (a cycle)"},
        Hostile{"node-depth-absurd.gltf", "is nested more than 64 deep"},
        Hostile{"non-finite-number.gltf", "number overflow parsing '1e999'"},
        Hostile{"light-intensity-negative.gltf", "lights[0].intensity must be a number >= 0"},
        Hostile{"light-range-zero.gltf", "lights[0].range must be a number > 0"},
        Hostile{"light-inner-not-below-outer.gltf", "innerConeAngle 0.8 must be less than outerConeAngle 0.8"},
        Hostile{"light-outer-beyond-half-pi.gltf", "outerConeAngle 2 must be at most pi/2"},
        Hostile{"light-type-unknown.gltf", "lights[0].type \"area\" must be"},
        Hostile{"light-index-invalid.gltf", "nodes[2].extensions.KHR_lights_punctual.light is not a light index"},
        Hostile{"mesh-index-invalid.gltf", "nodes[6].mesh is not a mesh index"},
        Hostile{"sparse-accessor.gltf", "accessors[0] is sparse (not supported)"},
        Hostile{"index-out-of-range.gltf", "index 200 at position 5 is not below the vertex count 4"},
        Hostile{"indices-not-triangles.gltf", "has 5 indices, not a multiple of 3"},
        Hostile{"not-json.gltf", "not-json.gltf:1:42: syntax error while parsing value"},  // the scene reader's form
        Hostile{"glb-bad-magic.glb", "is not a GLB file (no glTF magic)"},
        Hostile{"glb-truncated.glb", "GLB's JSON chunk runs past the end of the file"}),
    [](const testing::TestParamInfo<Hostile>& p) { return test_support::testNameOfFile(p.param.file); });

// A corpus file with one change made to its JSON, loaded from memory.
LoadedScene corpusWith(const std::function<void(nlohmann::json&)>& change, const char* file = "vertex-colors.gltf") {
  std::ifstream in(kFixtures / "corpus" / file);
  nlohmann::json doc = nlohmann::json::parse(in);
  change(doc);
  const std::string text = doc.dump();
  return loadGltfFromMemory(std::vector<unsigned char>(text.begin(), text.end()), false, kFixtures / "corpus", "changed.gltf");
}

bool hasWarning(const LoadedScene& scene, const std::string& text) {
  return std::any_of(scene.warnings.begin(), scene.warnings.end(), [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

TEST(GltfImport, WhatIsNotDrawnIsSaidOnceAndARequiredExtensionItCannotReadIsAnError) {
  EXPECT_TRUE(corpusWith([](nlohmann::json&) {}).warnings.empty());
  const LoadedScene used = corpusWith([](nlohmann::json& d) { d["extensionsUsed"].push_back("KHR_materials_sheen"); });
  EXPECT_TRUE(hasWarning(used, "changed.gltf: extension KHR_materials_sheen is not supported: lightpack draws the file as if it were absent"));
  const LoadedScene animated = corpusWith([](nlohmann::json& d) {
    d["animations"] = nlohmann::json::array({{{"channels", nlohmann::json::array()}, {"samplers", nlohmann::json::array()}}});
  });
  EXPECT_TRUE(hasWarning(animated, "1 animation is not played: lightpack draws the scene as it stands"));
  try {
    corpusWith([](nlohmann::json& d) {
      d["extensionsUsed"].push_back("KHR_texture_basisu");
      d["extensionsRequired"] = nlohmann::json::array({"KHR_texture_basisu"});
    });
    FAIL() << "a file requiring an unread extension loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("extensionsRequired \"KHR_texture_basisu\" is required, and lightpack cannot read it"),
              std::string::npos) << e.what();
  }
}

// `scene` written as .gltf (and .bin) by lightpack's export: the document, and the file read back.
struct ReadBack {
  nlohmann::json doc;
  LoadedScene back;
};
ReadBack exportedAndReadBack(const LoadedScene& scene, const std::string& stem) {
  const fs::path out = fs::temp_directory_path() / ("lightpack-" + stem + ".gltf");
  writeGltf(scene.scene, scene.assets, out);
  std::ifstream written(out);
  ReadBack result{nlohmann::json::parse(written), loadGltf(out)};
  fs::remove(out), fs::remove(fs::path(out).replace_extension(".bin"));
  return result;
}

// The material extensions lightpack does not read (tests/gltf/corpus/kept-extensions.gltf:
// transmission, volume, sheen, with a texture only they use and one the base colour shares) come
// back from convert as the file had them: the same values, the same image bytes and sampler
// behind each texture reference, listed in extensionsUsed; the import says so.
TEST(GltfExport, ExtensionsLightpackDoesNotReadAreWrittenBackUnchangedWithTheirTextures) {
  const LoadedScene original = loadGltf(kFixtures / "corpus" / "kept-extensions.gltf");
  for (const char* e : {"KHR_materials_transmission", "KHR_materials_volume", "KHR_materials_sheen"}) {
    EXPECT_TRUE(hasWarning(original, fmt::format("extension {} is not supported: lightpack draws the file as if it were absent "
                                                 "(convert writes it back unchanged)", e))) << e;
  }
  const auto [doc, back] = exportedAndReadBack(original, "kept-extensions");
  for (const char* e : {"KHR_materials_transmission", "KHR_materials_volume", "KHR_materials_sheen"}) {
    EXPECT_NE(std::find(doc["extensionsUsed"].begin(), doc["extensionsUsed"].end(), e), doc["extensionsUsed"].end()) << e;
  }
  EXPECT_EQ(doc.dump().find("lightpack.image"), std::string::npos) << "texture references are indices again";
  const std::string key = "#material1";
  ASSERT_FALSE(original.scene.materials.at(key).keptExtensions.empty());
  nlohmann::json was = nlohmann::json::parse(original.scene.materials.at(key).keptExtensions);
  nlohmann::json is = nlohmann::json::parse(back.scene.materials.at(key).keptExtensions);
  // Each reference's image by its bytes (the new file numbers its images its own way).
  const auto bytesOf = [](nlohmann::json& info, const LoadedScene& scene) {
    const std::string image = info["lightpack.image"].get<std::string>();
    info.erase("lightpack.image");
    return scene.assets.embeddedImages.at(image);
  };
  for (const auto& [extension, textureKey] : {std::pair("KHR_materials_transmission", "transmissionTexture"),
                                              {"KHR_materials_volume", "thicknessTexture"},
                                              {"KHR_materials_sheen", "sheenColorTexture"}}) {
    EXPECT_EQ(bytesOf(was[extension][textureKey], original), bytesOf(is[extension][textureKey], back)) << textureKey;
  }
  EXPECT_EQ(is, was);  // factors, texCoord and each texture's sampler (the clamped one) as they were
  EXPECT_EQ(was["KHR_materials_transmission"]["transmissionTexture"]["lightpack.sampler"]["wrapS"], 33071);
}

// EXT_texture_webp: a lossless WebP (made with libwebp's own encoder) as a texture with no PNG
// fallback loads pixel for pixel (rows flipped: v = 0 is the bottom), and convert writes it back
// as the same WebP bytes under the extension, required (nothing else holds the image).
TEST(GltfImport, AWebPTextureLoadsPixelForPixelAndConvertKeepsItAsWebP) {
  const std::uint8_t rgba[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 128};  // red green / blue white
  std::uint8_t* encoded = nullptr;
  const std::size_t size = WebPEncodeLosslessRGBA(rgba, 2, 2, 8, &encoded);
  ASSERT_GT(size, 0u);
  const std::string webp(reinterpret_cast<const char*>(encoded), size);
  WebPFree(encoded);
  const LoadedScene scene = corpusWith([&](nlohmann::json& d) {
    d["images"][0]["uri"] = "data:image/webp;base64," + test_support::base64(webp);
    d["textures"][0] = {{"sampler", 0}, {"extensions", {{"EXT_texture_webp", {{"source", 0}}}}}};
    d["extensionsUsed"].push_back("EXT_texture_webp");
    d["extensionsRequired"] = {"EXT_texture_webp"};
  }, "texture-transform.gltf");
  const TextureArrayData& colors = scene.assets.colorTextures;
  ASSERT_EQ(colors.width, 2);
  ASSERT_EQ(colors.height, 2);
  const std::uint8_t* layer = colors.rgba.data() + 16 * scene.assets.materialLayers.begin()->second.baseColor;
  EXPECT_TRUE(std::equal(rgba + 8, rgba + 16, layer)) << "the bottom row (blue, white) first";
  EXPECT_TRUE(std::equal(rgba, rgba + 8, layer + 8));
  const auto [doc, back] = exportedAndReadBack(scene, "webp");
  EXPECT_EQ(doc["extensionsRequired"], nlohmann::json({"EXT_texture_webp"}));
  EXPECT_EQ(doc["images"][0]["mimeType"], "image/webp");
  EXPECT_FALSE(doc["textures"][0].contains("source"));
  EXPECT_EQ(doc["textures"][0]["extensions"]["EXT_texture_webp"]["source"], 0);
  const std::vector<unsigned char>& kept = back.assets.embeddedImages.at("#image0");
  EXPECT_EQ(std::string(kept.begin(), kept.end()), webp);
}

// Found by review: an image in a buffer view outside its buffer (tinygltf copies it unchecked),
// a GLB buffer of byteLength 0 (tinygltf throws std::out_of_range), an unread extension that
// uses lightpack's own key for kept textures, and a glTF mesh file's kept extensions converted
// through a scene file: each a message or a clean convert, never a crash.
TEST(GltfImport, HostileImageViewsBuffersAndKeptKeysAreNamed) {
  const std::string outside = test_support::errorOf([] {
    corpusWith([](nlohmann::json& d) {
      d["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 8}, {"byteLength", 1u << 30}});
      d["images"][0] = {{"bufferView", d["bufferViews"].size() - 1}, {"mimeType", "image/png"}};
    }, "texture-transform.gltf");
  });
  EXPECT_NE(outside.find("images[0].bufferView names bufferViews[4], which does not lie inside a buffer with data"), std::string::npos)
      << outside;
  const LoadedScene forged = corpusWith([](nlohmann::json& d) {
    d["materials"][1]["extensions"]["KHR_materials_sheen"]["sheenColorTexture"] = {{"lightpack.image", 5}};
  }, "kept-extensions.gltf");
  EXPECT_TRUE(hasWarning(forged, "has a key lightpack keeps for itself (\"lightpack.image\"): convert leaves KHR_materials_sheen out"));
  const fs::path dir = fs::temp_directory_path() / "lightpack-kept-mesh-file";
  fs::create_directories(dir);
  fs::copy_file(kFixtures / "corpus" / "kept-extensions.gltf", dir / "part.gltf", fs::copy_options::overwrite_existing);
  std::ofstream(dir / "scene.json") << R"({"objects": [{"mesh": "part.gltf"}]})";
  const LoadedScene scene = loadSceneFile(dir / "scene.json");
  EXPECT_NO_THROW(writeGltf(scene.scene, scene.assets, dir / "out.glb"));
  fs::remove_all(dir);
}

// KHR_materials_variants (tests/gltf/corpus/materials-variants.gltf, by its construction in
// make_corpus.py): variants "blue" and "white"; the left quad red, blue under "blue", white under
// "white"; the right quad green under both.
TEST(GltfImport, MaterialVariantsAreReadAndSelected) {
  const auto none = [](nlohmann::json&) {};
  LoadedScene loaded = corpusWith(none, "materials-variants.gltf");
  Scene& scene = loaded.scene;
  ASSERT_EQ(scene.materialVariants, (std::vector<std::string>{"blue", "white"}));
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_EQ(scene.objects[0].material, "red");
  EXPECT_EQ(scene.objects[0].variantMaterials, (std::vector<std::string>{"blue", "white"}));
  EXPECT_TRUE(scene.objects[1].variantMaterials.empty()) << "no mappings";
  Scene white = scene;
  selectVariant(white, "white");
  EXPECT_EQ(white.objects[0].material, "white");
  EXPECT_EQ(white.objects[1].material, "green");
  try {
    selectVariant(scene, "blu");
    FAIL() << "an unknown variant was selected";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "variant blu: no such variant; did you mean blue? (the scene's: blue, white)");
  }
  // A variant that does not map the quad keeps the file's default, whichever variant was picked
  // before, and after a round trip through convert's writer.
  LoadedScene blueOnly = corpusWith([](nlohmann::json& d) {
    d["meshes"][0]["primitives"][0]["extensions"]["KHR_materials_variants"]["mappings"].erase(1);
  }, "materials-variants.gltf");
  selectVariant(blueOnly.scene, "blue");
  EXPECT_EQ(blueOnly.scene.objects[0].material, "blue");
  const fs::path written = fs::temp_directory_path() / "lightpack-blue-default.gltf";
  writeGltf(blueOnly.scene, blueOnly.assets, written, /*embed=*/true);
  Scene reread = loadGltf(written).scene;
  fs::remove(written);
  EXPECT_EQ(reread.objects[0].material, "blue") << "written with blue as the default";
  for (Scene* s : {&blueOnly.scene, &reread}) {
    selectVariant(*s, "white");
    EXPECT_EQ(s->objects[0].material, "red") << "white never mapped the quad: the file's own red";
  }
  // The same for a quad with no material of its own: back to none, not to the last variant's.
  Scene unset = corpusWith([](nlohmann::json& d) {
    d["meshes"][0]["primitives"][0].erase("material");
    d["meshes"][0]["primitives"][0]["extensions"]["KHR_materials_variants"]["mappings"].erase(1);
  }, "materials-variants.gltf").scene;
  ASSERT_EQ(unset.objects[0].material, "");
  selectVariant(unset, "blue");
  EXPECT_EQ(unset.objects[0].material, "blue");
  selectVariant(unset, "white");
  EXPECT_EQ(unset.objects[0].material, "") << "white gives it no material, as the file does";
  Scene plain = corpusWith([](nlohmann::json& d) { d["extensions"].erase("KHR_materials_variants"); }, "materials-variants.gltf").scene;
  EXPECT_TRUE(plain.objects[0].variantMaterials.empty()) << "without the root's variants the mappings mean nothing";
  EXPECT_THROW(selectVariant(plain, "blue"), Error);
}

TEST(GltfImport, MaterialVariantMappingsAreChecked) {
  const auto mappings = [](nlohmann::json& d) -> nlohmann::json& {
    return d["meshes"][0]["primitives"][0]["extensions"]["KHR_materials_variants"]["mappings"];
  };
  const std::pair<std::function<void(nlohmann::json&)>, std::string> cases[] = {
      {[&](nlohmann::json& d) { mappings(d)[0]["material"] = 9; },
       "meshes[0].primitives[0].extensions.KHR_materials_variants.mappings[0].material is not a material index (there are 4)"},
      {[&](nlohmann::json& d) { mappings(d)[1]["variants"] = {0}; },
       "mappings[1].variants[0] maps variant 0 a second time"},
      {[&](nlohmann::json& d) { mappings(d)[0]["variants"] = {5}; },
       "mappings[0].variants[0] is not a variant index (there are 2)"},
      {[](nlohmann::json& d) { d["extensions"]["KHR_materials_variants"]["variants"][1].erase("name"); },
       "extensions.KHR_materials_variants.variants[1].name is missing or not a string"}};
  for (const auto& [change, message] : cases) {
    try {
      corpusWith(change, "materials-variants.gltf");
      ADD_FAILURE() << "accepted: " << message;
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

// glTF lights get the help scene files get: a colour written 0-255 is warned about (an error
// under validate --strict), and a cone angle written in degrees is named as such.
TEST(GltfImport, LightsWithLikelyMistakesGetTheSceneReadersHints) {
  auto withLight = [](nlohmann::json light) {
    return [light](nlohmann::json& d) {
      d["extensionsUsed"].push_back("KHR_lights_punctual");
      d["extensions"]["KHR_lights_punctual"]["lights"] = nlohmann::json::array({light});
      d["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
      d["scenes"][0]["nodes"].push_back(d["nodes"].size() - 1);
    };
  };
  const LoadedScene bright = corpusWith(withLight({{"type", "point"}, {"color", {255, 150, 80}}}));
  EXPECT_TRUE(hasWarning(bright, "changed.gltf: extensions.KHR_lights_punctual.lights[0] (on nodes["))
      << (bright.warnings.empty() ? "(none)" : bright.warnings[0]);
  EXPECT_TRUE(hasWarning(bright, "color (255, 150, 80) has components above 1; colours are 0-1 (0-255?"));
  try {
    corpusWith(withLight({{"type", "spot"}, {"spot", {{"outerConeAngle", 30}}}}));
    FAIL() << "a 30 rad cone loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("spot.outerConeAngle 30 must be at most pi/2 (degrees? 30° = 0.5236 rad)"),
              std::string::npos) << e.what();
  }
}

// A node's light index that is no index (past INT_MAX, fractional, negative) is named, never cast
// (fuzz/regressions/gltf/light-index-past-int-max: tinygltf's int cast of 2.2e27 is undefined).
TEST(GltfImport, ALightIndexThatIsNoIndexIsNamed) {
  for (const double index : {2.22222e27, 4294967296.0, 0.5, -1.0}) {  // 2^32: tinygltf's int would be 0
    try {
      corpusWith([index](nlohmann::json& d) {
        d["extensions"]["KHR_lights_punctual"]["lights"] = nlohmann::json::array({{{"type", "point"}}});
        d["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", index}}}}}});
        d["scenes"][0]["nodes"].push_back(d["nodes"].size() - 1);
      });
      FAIL() << "light index " << index << " loaded";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("].extensions.KHR_lights_punctual.light is not a light index"), std::string::npos)
          << e.what();
    }
  }
}

// A texCoord that is no small integer is said, never cast (an int cast of 1e30 is undefined); one
// of the wrong type is named.
TEST(GltfImport, ATexCoordThatIsNoIndexIsSaidOrNamed) {
  const LoadedScene far = corpusWith([](nlohmann::json& d) {
    d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = 1e30;
  }, "texture-transform.gltf");
  EXPECT_TRUE(hasWarning(far, "uses TEXCOORD_1e+30; lightpack reads TEXCOORD_0 and TEXCOORD_1 only"));
  try {
    corpusWith([](nlohmann::json& d) {
      d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]["KHR_texture_transform"]["rotation"] = "90";
    }, "texture-transform.gltf");
    FAIL() << "a rotation of \"90\" loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("KHR_texture_transform.rotation must be a number"), std::string::npos) << e.what();
  }
}

// KHR_materials_ior and _specular are read as the scene format reads its keys: a value out of
// range is named at its path.
TEST(GltfImport, IorAndSpecularAreReadAndChecked) {
  const LoadedScene read = corpusWith([](nlohmann::json& d) {
    d["materials"][0]["extensions"] = {{"KHR_materials_ior", {{"ior", 1.33}}}, {"KHR_materials_specular", {{"specularFactor", 0.25}}}};
  });
  ASSERT_FALSE(read.scene.materials.empty());
  const Material& m = read.scene.materials.begin()->second.material;
  EXPECT_FLOAT_EQ(m.ior, 1.33f);
  EXPECT_FLOAT_EQ(m.specularWeight, 0.25f);
  try {
    corpusWith([](nlohmann::json& d) { d["materials"][0]["extensions"] = {{"KHR_materials_ior", {{"ior", 0.5}}}}; });
    FAIL() << "ior 0.5 loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("materials[0].extensions.KHR_materials_ior.ior 0.5 must be ≥ 1, or 0"), std::string::npos)
        << e.what();
  }
  try {  // beyond a float's range: named as infinite, not cast (undefined)
    corpusWith([](nlohmann::json& d) { d["materials"][0]["extensions"] = {{"KHR_materials_ior", {{"ior", 1e300}}}}; });
    FAIL() << "ior 1e300 loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("KHR_materials_ior.ior inf must be ≥ 1, or 0"), std::string::npos) << e.what();
  }
}

// A material keeps its glTF name (convert writes it back); one with no name, or a name it shares,
// is known by its index; the objects name what their primitives use.
TEST(GltfImport, MaterialsKeepTheirNamesUnlessTheyHaveNoneOfTheirOwn) {
  const LoadedScene named = corpusWith([](nlohmann::json& d) { d["materials"][0]["name"] = "rust"; });
  EXPECT_TRUE(named.scene.materials.contains("rust"));
  ASSERT_FALSE(named.scene.objects.empty());
  EXPECT_EQ(named.scene.objects[0].material, "rust");
  const LoadedScene twice = corpusWith([](nlohmann::json& d) {
    d["materials"][0]["name"] = "same";
    d["materials"].push_back(d["materials"][0]);
    d["materials"].push_back(nlohmann::json{{"pbrMetallicRoughness", nlohmann::json::object()}});
  });
  EXPECT_TRUE(twice.scene.materials.contains("#material0"));
  EXPECT_TRUE(twice.scene.materials.contains("#material1"));
  EXPECT_TRUE(twice.scene.materials.contains("#material2"));
  EXPECT_FALSE(twice.scene.materials.contains("same"));
  // Converted again, the names stay.
  const fs::path out = fs::temp_directory_path() / "lightpack-names.glb";
  writeGltf(named.scene, named.assets, out);
  const LoadedScene back = loadGltf(out);
  fs::remove(out);
  EXPECT_TRUE(back.scene.materials.contains("rust"));
}

// `scene` written as a .gltf in the temporary folder: the JSON written, and the scene read back.
struct Exported {
  nlohmann::json json;
  LoadedScene back;
};
Exported exportAndReadBack(const Scene& scene, const char* fileName) {
  const fs::path out = fs::temp_directory_path() / fileName;
  writeGltf(scene, loadAssets(scene, "named.json"), out);
  std::ifstream in(out);
  Exported exported{nlohmann::json::parse(in), loadGltf(out)};
  fs::remove(out);
  fs::remove(fs::path(out).replace_extension(".bin"));
  return exported;
}

// A light's name goes to glTF (the light's and its node's) and comes back, as the scene file's.
TEST(GltfExport, LightNamesGoBothWays) {
  Scene scene = parseScene(R"({"lights": [{"type": "point", "name": "desk lamp", "position": [0, 1, 0]},
                                         {"type": "directional", "direction": [0, -1, 0]}],
                              "objects": [{"mesh": "plane"}]})", ".", "named.json");
  ASSERT_EQ(scene.lights[0].name, "desk lamp");
  EXPECT_EQ(toJson(scene).find("\"name\": \"desk lamp\"") != std::string::npos, true) << toJson(scene);
  const auto [written, back] = exportAndReadBack(scene, "lightpack-light-names.gltf");
  EXPECT_EQ(written["extensions"]["KHR_lights_punctual"]["lights"][0]["name"], "desk lamp");
  ASSERT_EQ(back.scene.lights.size(), 2u);
  EXPECT_EQ(back.scene.lights[0].name, "desk lamp");
  EXPECT_EQ(back.scene.lights[1].name, "");
}

// Object and camera names go to glTF (the node's, the camera's) and come back, both ways; an
// object without one keeps its mesh's name as its node's, as before.
TEST(GltfExport, ObjectAndCameraNamesGoBothWays) {
  Scene scene = parseScene(R"({"camera": {"name": "front", "position": [0, 1, 5]},
                              "objects": [{"mesh": "plane", "name": "floor"}, {"mesh": "cube"}]})", ".", "named.json");
  ASSERT_EQ(scene.objects[0].name, "floor");
  ASSERT_EQ(scene.camera.name, "front");
  EXPECT_EQ(parseScene(toJson(scene), ".", "again.json"), scene) << toJson(scene);
  const auto [written, back] = exportAndReadBack(scene, "lightpack-object-names.gltf");
  EXPECT_EQ(written["cameras"][0]["name"], "front");
  ASSERT_EQ(back.scene.objects.size(), 2u);
  EXPECT_EQ(back.scene.objects[0].name, "floor");
  EXPECT_EQ(back.scene.objects[1].name, "cube");
  EXPECT_EQ(back.scene.camera.name, "front");
}

// KHR_materials_clearcoat: its factors read and checked at their paths; a coated material goes to
// glTF with the extension (declared used) and comes back the same.
TEST(GltfImport, ClearcoatIsReadCheckedAndWrittenBack) {
  const LoadedScene read = corpusWith([](nlohmann::json& d) {
    d["materials"][0]["extensions"] = {
        {"KHR_materials_clearcoat", {{"clearcoatFactor", 0.75}, {"clearcoatRoughnessFactor", 0.2}}}};
  });
  ASSERT_FALSE(read.scene.materials.empty());
  const Material& m = read.scene.materials.begin()->second.material;
  EXPECT_FLOAT_EQ(m.clearcoat, 0.75f);
  EXPECT_FLOAT_EQ(m.clearcoatRoughness, 0.2f);
  try {
    corpusWith([](nlohmann::json& d) { d["materials"][0]["extensions"] = {{"KHR_materials_clearcoat", {{"clearcoatFactor", 1.5}}}}; });
    FAIL() << "clearcoatFactor 1.5 loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("materials[0].extensions.KHR_materials_clearcoat.clearcoatFactor 1.5 is outside [0, 1]"),
              std::string::npos)
        << e.what();
  }
  const Scene scene = parseScene(R"({"materials": {"lacquer": {"model": "pbr", "clearcoat": 0.75, "clearcoatRoughness": 0.2}},
                                    "objects": [{"mesh": "cube", "material": "lacquer"}]})", ".", "named.json");
  const auto [written, back] = exportAndReadBack(scene, "lightpack-clearcoat.gltf");
  const auto lacquer = std::find_if(written["materials"].begin(), written["materials"].end(),
                                    [](const nlohmann::json& g) { return g.value("name", "") == "lacquer"; });
  ASSERT_NE(lacquer, written["materials"].end()) << written["materials"];
  EXPECT_EQ((*lacquer)["extensions"]["KHR_materials_clearcoat"]["clearcoatFactor"], 0.75);
  EXPECT_NE(written["extensionsUsed"].dump().find("KHR_materials_clearcoat"), std::string::npos) << written["extensionsUsed"];
  const Material& again = back.scene.materials.at("lacquer").material;  // doubleSided comes back set: glTF says it
  EXPECT_EQ(again.clearcoat, 0.75f);
  EXPECT_EQ(again.clearcoatRoughness, 0.2f);
}

// The extensions' textures (which tinygltf does not read) are read from the file's JSON into their
// slots: the image a layer of its array (the specular colour's the sRGB one), the texCoord and
// transform the slot's mapping, the coat normal map's scale; a textureInfo that names no texture is
// named at its path.
TEST(GltfImport, ExtensionTexturesAreReadIntoTheirSlots) {
  const LoadedScene read = corpusWith([](nlohmann::json& d) {
    d["materials"][0]["extensions"] = {
        {"KHR_materials_specular", {{"specularColorTexture", {{"index", 0}, {"texCoord", 1}}}}},
        {"KHR_materials_clearcoat", {{"clearcoatFactor", 1}, {"clearcoatNormalTexture", {{"index", 0}, {"scale", 0.5}}}}}};
  }, "texture-transform.gltf");
  ASSERT_EQ(read.scene.materials.size(), 1u);
  const auto& [name, m] = *read.scene.materials.begin();
  const MaterialLayers& layers = read.assets.materialLayers.at(name);
  EXPECT_EQ(m.specularColorTexture, m.texture) << "the base colour's image";
  EXPECT_EQ(layers.specularColor, layers.baseColor) << "one image, one layer of the colour array";
  EXPECT_EQ(m.mapping(TextureSlot::SpecularColor).texCoord, 1);
  EXPECT_FALSE(m.clearcoatNormalTexture.empty());
  EXPECT_GE(layers.clearcoatNormal, 1) << "a layer of the data array";
  EXPECT_FLOAT_EQ(m.material.clearcoatNormalScale, 0.5f);
  EXPECT_EQ(layers.specular, 0) << "no specularTexture: white";
  for (const auto& bad : std::vector<std::pair<nlohmann::json, std::string>>{
           {{{"index", 7}}, "KHR_materials_clearcoat.clearcoatTexture.index 7 names no texture (the file has 1)"},
           {{{"index", "0"}}, "KHR_materials_clearcoat.clearcoatTexture.index must be a number"},
           {3, "KHR_materials_clearcoat.clearcoatTexture must be a textureInfo object"}}) {
    const nlohmann::json& info = bad.first;  // not a structured binding: clang 14 cannot capture one
    try {
      corpusWith([&](nlohmann::json& d) { d["materials"][0]["extensions"] = {{"KHR_materials_clearcoat", {{"clearcoatTexture", info}}}}; },
                 "texture-transform.gltf");
      ADD_FAILURE() << info << " loaded";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(bad.second), std::string::npos) << e.what();
    }
  }
}

TEST(GltfMesh, SceneObjectsCanUseGltfFilesAsMeshes) {
  // All triangle primitives of the default scene, in world space: 2 + 2 + 2 + 1 triangles.
  const MeshData mesh = loadGltfMesh(kFixtures / "good/lights.glb");
  EXPECT_EQ(mesh.indices.size(), 7u * 3u);
}

#ifdef GLTFPACK  // registered only where gltfpack is installed (tests/CMakeLists.txt)
TEST(GltfMesh, GltfpackOutputIsTheSameTorusAsItsObj) {
  // A file made by another tool: meshoptimizer's gltfpack, quantized (its default) and not.
  const fs::path dir = fs::temp_directory_path() / "lightpack-gltfpack";
  fs::create_directories(dir);
  const fs::path obj = fs::path(LIGHTPACK_SOURCE_DIR) / "examples/models/torus.obj";
  for (const char* flags : {"", " -noq"}) {
    const std::string command = std::string(GLTFPACK) + " -i " + obj.string() + " -o " + (dir / "t.glb").string() + flags + " > /dev/null";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const MeshData a = loadObj(obj), b = loadGltfMesh(dir / "t.glb");
    EXPECT_EQ(a.indices.size(), b.indices.size()) << flags;
    glm::vec3 loA(1e9f), hiA(-1e9f), loB(1e9f), hiB(-1e9f);
    for (const glm::vec3& p : a.positions) loA = glm::min(loA, p), hiA = glm::max(hiA, p);
    for (const glm::vec3& p : b.positions) loB = glm::min(loB, p), hiB = glm::max(hiB, p);
    const float tolerance = *flags ? 1e-6f : 1e-3f;  // 14-bit quantized positions over ~1.1 units
    expectNear(loA, loB, std::string("min") + flags, tolerance);
    expectNear(hiA, hiB, std::string("max") + flags, tolerance);
    EXPECT_TRUE(b.closed) << flags;
  }
  fs::remove_all(dir);
}
#endif

}  // namespace
}  // namespace lightpack
