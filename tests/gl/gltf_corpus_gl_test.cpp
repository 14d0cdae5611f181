// tests/gltf/corpus/ (made by tests/gltf/make_corpus.py): one glTF per material feature, each
// drawn so that a renderer ignoring the feature gives a different picture. Every file is sampled
// at known points, in both renderers, against what the glTF specification says: colours by
// which of the stripes shows, shading against the CPU reference (pbr.hpp).
#include "gl_test.hpp"

#include "lightpack/gl/renderer.hpp"
#include "lightpack/gltf.hpp"
#include "lightpack/image_io.hpp"
#include "lightpack/pbr.hpp"
#include "lightpack/shading.hpp"
#include "lightpack/scene_assets.hpp"

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace lightpack::testing {
namespace {

namespace fs = std::filesystem;

// The corpus's camera sees x in [-2, 2] and y in [-1, 1]: 50 pixels a unit.
constexpr glm::ivec2 kSize{200, 100};

struct Rendered {
  Image image;
  std::string renderer;
  glm::vec3 at(float x, float y) const {  // world x, y on the quads' plane
    const int px = static_cast<int>((x + 2) / 4 * kSize.x), py = static_cast<int>((1 - y) / 2 * kSize.y);
    const float* p = image.pixel(px, py);
    return {p[0], p[1], p[2]};
  }
};

// The corpus file `name` drawn by each renderer.
std::vector<Rendered> render(const std::string& name) {
  const LoadedScene loaded = loadSceneFile(fs::path(LIGHTPACK_SOURCE_DIR) / "tests/gltf/corpus" / (name + ".gltf"));
  std::vector<Rendered> out;
  for (gl::RendererKind kind : {gl::RendererKind::Forward, gl::RendererKind::Clustered}) {
    const auto renderer = gl::makeRenderer(kind, loaded.scene, loaded.assets);
    out.push_back({renderer->render(loaded.scene.camera, kSize), gl::toString(kind)});
  }
  return out;
}

// Which stripe of the corpus's 4 x 1 texture a lit pixel shows: 'r', 'g', 'b' or 'w' (white).
char stripe(glm::vec3 c) {
  const float most = std::max({c.r, c.g, c.b});
  if (most <= 0) return '0';
  const glm::vec3 n = c / most;
  if (n.r > 0.9f && n.g > 0.9f && n.b > 0.9f) return 'w';
  if (n.r > 0.9f && n.g < 0.1f && n.b < 0.1f) return 'r';
  if (n.g > 0.9f && n.r < 0.1f && n.b < 0.1f) return 'g';
  if (n.b > 0.9f && n.r < 0.1f && n.g < 0.1f) return 'b';
  return '?';
}

// A dielectric or metal of `base` at (x, y, 0) lit head-on (N = L = +Z) by the corpus's light
// (2 lux), seen from the camera at (0, 0, 5) (lightpack's V = normalize(eye − P), orthographic too).
glm::vec3 headOn(const PbrSurface& surface, float x = 0, float y = 0) {
  const glm::vec3 z(0, 0, 1);
  return 2.0f * pbrReflected(z, glm::normalize(glm::vec3(-x, -y, 5)), z, surface);
}
glm::vec3 headOn(glm::vec3 base, float metallic, float roughness, float x = 0, float y = 0) {
  PbrSurface surface;
  surface.baseColor = base;
  surface.metallic = metallic;
  surface.roughness = roughness;
  return headOn(surface, x, y);
}

// The corpus file `name` with its material extensions taken out, drawn by the forward renderer.
Rendered withoutExtensions(const std::string& name) {
  std::ifstream in(fs::path(LIGHTPACK_SOURCE_DIR) / "tests/gltf/corpus" / (name + ".gltf"));
  nlohmann::json doc = nlohmann::json::parse(in);
  for (nlohmann::json& material : doc["materials"]) material.erase("extensions");
  doc["extensionsUsed"] = nlohmann::json::array({"KHR_lights_punctual"});
  const std::string text = doc.dump();
  const LoadedScene plain = loadGltfFromMemory(std::vector<unsigned char>(text.begin(), text.end()), false,
                                               fs::path(LIGHTPACK_SOURCE_DIR) / "tests/gltf/corpus", name + "-plain.gltf");
  return {gl::makeRenderer(gl::RendererKind::Forward, plain.scene, plain.assets)->render(plain.scene.camera, kSize), "forward"};
}

void expectNear(glm::vec3 actual, glm::vec3 expected, float relative, const std::string& what) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(actual[c], expected[c], relative * std::max(expected[c], 1e-3f)) << what << " channel " << c;
  }
}

TEST_F(GLTest, CorpusMetalnessComesFromTheMetallicRoughnessTexture) {
  const glm::vec3 brown(0.6f, 0.35f, 0.15f);
  const float roughness = 128.0f / 255;  // the texture's green channel × roughnessFactor 1
  for (const Rendered& r : render("metal-from-texture")) {
    expectNear(r.at(-1, 0), headOn(brown, 0, roughness, -1), 0.01f, r.renderer + " left: blue 0, a dielectric");
    expectNear(r.at(1, 0), headOn(brown, 1, roughness, 1), 0.01f, r.renderer + " right: blue 255, a metal");
  }
}

TEST_F(GLTest, CorpusAlphaMaskCutsOutWhatIsBelowTheCutoff) {
  for (const Rendered& r : render("alpha-mask")) {
    EXPECT_EQ(stripe(r.at(-1, 0)), 'r') << r.renderer << ": alpha 0.2 < 0.5, the red quad behind shows";
    EXPECT_EQ(stripe(r.at(1, 0)), 'w') << r.renderer << ": alpha 0.8 ≥ 0.5, the white quad in front";
  }
}

TEST_F(GLTest, CorpusAlphaBlendIsOverTheQuadBehind) {
  const glm::vec3 expected = 0.25f * headOn({0, 1, 0}, 0, 1) + 0.75f * headOn({1, 0, 0}, 0, 1);
  for (const Rendered& r : render("alpha-blend")) expectNear(r.at(0, 0), expected, 0.01f, r.renderer);
}

TEST_F(GLTest, CorpusDoubleSidedBackFacesAreLitAndOthersCulled) {
  for (const Rendered& r : render("double-sided")) {
    expectNear(r.at(-1, 0), headOn({1, 1, 1}, 0, 1, -1), 0.01f, r.renderer + " double-sided back face, normal flipped");
    EXPECT_EQ(r.at(1, 0), glm::vec3(0)) << r.renderer << ": single-sided back face culled";
  }
}

TEST_F(GLTest, CorpusWrapModesRepeatClampAndMirror) {
  // u = 1.3625 at x = 0.725: the fractional part 0.36 (green); clamped to the last stripe (white);
  // mirrored to 2 − u = 0.64 (blue).
  for (const Rendered& r : render("wrap-modes")) {
    EXPECT_EQ(stripe(r.at(0.725f, 2.0f / 3)), 'g') << r.renderer << " repeat";
    EXPECT_EQ(stripe(r.at(0.725f, 0)), 'w') << r.renderer << " clamp-to-edge";
    EXPECT_EQ(stripe(r.at(0.725f, -2.0f / 3)), 'b') << r.renderer << " mirrored-repeat";
  }
}

TEST_F(GLTest, CorpusTextureTransformScalesAndOffsetsUvs) {
  for (const Rendered& r : render("texture-transform")) {  // u' = 0.5 u + 0.25
    EXPECT_EQ(stripe(r.at(-1, 0)), 'g') << r.renderer << ": u 0.25 → 0.375";
    EXPECT_EQ(stripe(r.at(1, 0)), 'b') << r.renderer << ": u 0.75 → 0.625";
    EXPECT_EQ(stripe(r.at(-1.95f, 0)), 'g') << r.renderer << ": u 0.0125 → 0.256, never red";
  }
}

TEST_F(GLTest, CorpusSecondUvSetIsUsedWhereATextureAsksForIt) {
  for (const Rendered& r : render("texcoord-1")) {
    const std::string seen = {stripe(r.at(-1.5f, 0)), stripe(r.at(-0.5f, 0)), stripe(r.at(0.5f, 0)), stripe(r.at(1.5f, 0))};
    EXPECT_EQ(seen, "rgbw") << r.renderer << " (TEXCOORD_0 alone would give rrrr)";
  }
}

TEST_F(GLTest, CorpusVertexColoursMultiplyTheBaseColour) {
  for (const Rendered& r : render("vertex-colors")) {
    // Linear interpolation from red (x = -2) to blue (x = 2): at x = -1, 3/4 red and 1/4 blue
    // (green only from the dielectric's white specular; a white base would have green diffuse).
    expectNear(r.at(-1, 0), headOn({0.75f, 0, 0.25f}, 0, 1, -1), 0.01f, r.renderer + " x = -1");
    expectNear(r.at(1, 0), headOn({0.25f, 0, 0.75f}, 0, 1, 1), 0.01f, r.renderer + " x = 1");
  }
}

TEST_F(GLTest, CorpusEmissiveStrengthScalesTheEmissiveFactor) {
  for (const Rendered& r : render("emissive-strength")) expectNear(r.at(0, 0), {4, 2, 1}, 1e-4f, r.renderer);
}

// KHR_materials_unlit: each stripe is shadeUnlit's 0.5 × its colour in both renderers, lights and
// all; the same file with the extension taken out is lit as its fallback, and differs.
TEST_F(GLTest, CorpusUnlitShowsTheBaseColourTermAsItIs) {
  Material half;
  half.baseColor = glm::vec3(0.5f);
  const glm::vec3 expected[] = {shadeUnlit(half, {1, 0, 0}), shadeUnlit(half, {0, 1, 0}), shadeUnlit(half, {0, 0, 1}),
                                shadeUnlit(half, {1, 1, 1})};
  EXPECT_EQ(expected[3], glm::vec3(0.5f));  // the reference by hand: 0.5 × white
  for (const Rendered& r : render("unlit")) {
    for (int i = 0; i < 4; ++i) expectNear(r.at(-1.5f + static_cast<float>(i), 0), expected[i], 1e-6f, r.renderer);
  }
  EXPECT_GT(glm::length(withoutExtensions("unlit").at(1.5f, 0) - expected[3]), 0.05f)
      << "without the extension the fallback is lit";
}

// A file with no camera is framed as glTF viewers frame it: from +Z, its bounds' front face filling
// the tighter direction of a 16:9 view with 5 % to spare. The corpus quad is 4 × 2, wider than
// 16:9, so by hand its width is 640 / 1.05 = 610 of 640 pixels (the old framing showed ~45 %).
TEST_F(GLTest, AFileWithNoCameraIsFramedTightly) {
  std::ifstream in(fs::path(LIGHTPACK_SOURCE_DIR) / "tests/gltf/corpus/vertex-colors.gltf");
  nlohmann::json doc = nlohmann::json::parse(in);
  doc.erase("cameras");
  doc["nodes"][0].erase("camera");
  const std::string text = doc.dump();
  const LoadedScene framed = loadGltfFromMemory(std::vector<unsigned char>(text.begin(), text.end()), false,
                                                fs::path(LIGHTPACK_SOURCE_DIR) / "tests/gltf/corpus", "no-camera.gltf");
  const glm::ivec2 size{640, 360};
  const Image image = gl::makeRenderer(gl::RendererKind::Forward, framed.scene, framed.assets)->render(framed.scene.camera, size);
  int lit = 0;
  for (int x = 0; x < size.x; ++x) lit += image.pixel(x, size.y / 2)[0] + image.pixel(x, size.y / 2)[2] > 0.01f;
  EXPECT_NEAR(lit, 610, 3) << "lit pixels across the middle row";
  EXPECT_EQ(framed.scene.camera.target, glm::vec3(0));
}

// KHR_materials_ior and _specular: black dielectrics seen head-on show only F0 (V·H ≈ 1). Right
// against left is what the F0 formula gives by hand (25/9 for ior 2; 0.5 × (1, 0.5, 0.25) for
// the specular factors), and each side is the CPU reference; without the extensions, 1.
// (±x, −0.01) are pixel centres (x = 0.01 + k / 50), mirror images of each other: the same V·H on
// both sides. `tolerance` is relative, for the ratio (a fifth of it for the CPU reference).
void expectFresnelRatio(const std::string& name, const Material& right, glm::vec3 byHand, float x = 0.99f,
                        float tolerance = 1e-3f) {
  PbrSurface surface = untexturedSurface(right);
  surface.baseColor = glm::vec3(0);
  constexpr float y = -0.01f;
  for (const Rendered& r : render(name)) {
    const glm::vec3 left = r.at(-x, y), shown = r.at(x, y);
    expectNear(shown / left, byHand, tolerance, name + " " + r.renderer + ": right / left");
    expectNear(shown, headOn(surface, x, y), tolerance / 5, name + " " + r.renderer + ": the CPU reference");
  }
  const Rendered plain = withoutExtensions(name);
  expectNear(plain.at(x, y) / plain.at(-x, y), glm::vec3(1), 1e-3f, name + " without its extension");
}

TEST_F(GLTest, CorpusIorSetsTheDielectricsF0) {
  Material ior2 = pbr(glm::vec3(0), 0, 0.5f);
  ior2.ior = 2;
  expectFresnelRatio("ior", ior2, glm::vec3((1.0f / 9) / 0.04f));
}

TEST_F(GLTest, CorpusSpecularScalesAndTintsTheDielectricsFresnel) {
  Material specular = pbr(glm::vec3(0), 0, 0.5f);
  specular.specularWeight = 0.5f;
  specular.specularTint = {1, 0.5f, 0.25f};
  expectFresnelRatio("specular", specular, glm::vec3(0.5f, 0.25f, 0.125f));
}

// KHR_materials_clearcoat: over the same black dielectric (roughness 0.5) a coat of roughness 0.3,
// seen head-on (x = ±0.01: V is 0.1° from N), weighs 0.04 and reflects its lobe 0.25 / (π 0.09²):
// right / left = 0.96 + 0.04 · 0.25 / 0.0081 / 0.16 = 8.676 by hand (the base's lobe 0.16 / π).
TEST_F(GLTest, CorpusClearcoatAddsItsOwnLobeOverTheBase) {
  Material coated = pbr(glm::vec3(0), 0, 0.5f);
  coated.clearcoat = 1;
  coated.clearcoatRoughness = 0.3f;
  expectFresnelRatio("clearcoat", coated, glm::vec3(0.96f + 0.04f * 0.25f / 0.0081f / 0.16f), 0.01f);
}

// The renderers compile the coat in only while a material has one: an edit that takes it away
// draws the quads alike, and one that brings it back draws it again (the PBR program made anew).
TEST_F(GLTest, AnEditThatTakesAwayOrBringsBackTheCoatIsDrawn) {
  const LoadedScene loaded = loadSceneFile(fs::path(LIGHTPACK_SOURCE_DIR) / "tests/gltf/corpus/clearcoat.gltf");
  auto uncoated = loaded.scene.materials;
  for (auto& [name, m] : uncoated) m.material.clearcoat = 0;
  constexpr float x = 0.01f, y = -0.01f;
  for (gl::RendererKind kind : {gl::RendererKind::Forward, gl::RendererKind::Clustered}) {
    const auto renderer = gl::makeRenderer(kind, loaded.scene, loaded.assets);
    renderer->setMaterials(uncoated);
    const Rendered plain{renderer->render(loaded.scene.camera, kSize), gl::toString(kind)};
    expectNear(plain.at(x, y) / plain.at(-x, y), glm::vec3(1), 1e-3f, plain.renderer + ": the coat taken away");
    renderer->setMaterials(loaded.scene.materials);
    const Rendered coated{renderer->render(loaded.scene.camera, kSize), gl::toString(kind)};
    expectNear(coated.at(x, y) / coated.at(-x, y), glm::vec3(0.96f + 0.04f * 0.25f / 0.0081f / 0.16f), 1e-3f,
               coated.renderer + ": the coat brought back");
  }
}

// KHR_materials_specular's textures (1 × 1, on the right only): the weight's alpha 128/255 and the
// colour sRGB (255, 188, 0), (1, 0.50289, 0) by the sRGB curve ((188/255 + 0.055) / 1.055)^2.4 (a
// linear read: 0.737): right / left = weight × tint head-on (F0 = 0.04 w tint, F90 = w); the
// factors alone (left) are glTF's defaults. Within 1 %: the GL's sRGB decode is its own
// (llvmpipe's is 0.4 % above the curve at 128).
TEST_F(GLTest, CorpusSpecularTexturesScaleAndTintTheFresnel) {
  Material textured = pbr(glm::vec3(0), 0, 0.5f);
  textured.specularWeight = 128.0f / 255;
  textured.specularTint = {1, 0.50289f, 0};
  expectFresnelRatio("specular-textures", textured, textured.specularWeight * textured.specularTint, 0.99f, 1e-2f);
}

// KHR_materials_clearcoat's factor and roughness textures: both quads coated (1, roughness 1: the
// lobe 0.25 / π); the right one's textures make the coat c = 128/255 and its roughness r = 77/255.
// Head-on: left (0.96 · 0.16 + 0.04 · 0.25) / π, right ((1 − 0.04 c) 0.16 + 0.04 c · 0.25 / r⁴) / π.
TEST_F(GLTest, CorpusClearcoatTexturesScaleTheCoatAndItsRoughness) {
  const float c = 128.0f / 255, r = 77.0f / 255;
  Material right = pbr(glm::vec3(0), 0, 0.5f);
  right.clearcoat = c;
  right.clearcoatRoughness = r;
  const float left = 0.96f * 0.16f + 0.04f * 0.25f, shown = (1 - 0.04f * c) * 0.16f + 0.04f * c * 0.25f / (r * r * r * r);
  expectFresnelRatio("clearcoat-textures", right, glm::vec3(shown / left), 0.01f);
}

// KHR_materials_clearcoat's normal texture tilts the coat, not the base: the right quad's texel
// (140, 160, 245) is (0.098, 0.255, 0.922) in the tangent frame, whose +X follows u (world +x
// here) and +Y the image's up (world +y), as glTF's normal textures have it. Each side against the
// CPU reference with that coat normal (and without a map on the left); the highlight moves: at
// x = 0.99 the view's half vector leans 5.6° the other way, so the tilted coat shows less of it.
TEST_F(GLTest, CorpusClearcoatNormalTextureTiltsTheCoatAlone) {
  PbrSurface surface = untexturedSurface(pbr(glm::vec3(0), 0, 0.5f));
  surface.clearcoat = 1;
  surface.clearcoatRoughness = 0.5f;
  PbrSurface tilted = surface;
  tilted.clearcoatNormal = glm::normalize(glm::vec3(140, 160, 245) / 255.0f * 2.0f - 1.0f);
  constexpr float x = 0.99f, y = -0.01f;
  for (const Rendered& r : render("clearcoat-normal")) {
    expectNear(r.at(-x, y), headOn(surface, -x, y), 2e-4f, r.renderer + " left: the interpolated normal");
    expectNear(r.at(x, y), headOn(tilted, x, y), 2e-4f, r.renderer + " right: the coat's own normal");
    EXPECT_LT(r.at(x, y).g, 0.9f * r.at(-x, y).g) << r.renderer << ": the tilted coat reflects less towards this view";
  }
  const Rendered plain = withoutExtensions("clearcoat-normal");
  expectNear(plain.at(x, y) / plain.at(-x, y), glm::vec3(1), 1e-3f, "without its extension");
}

// A scene file that uses a glTF file as a mesh: with no material named, each piece keeps the
// file's own (here its transformed stripes); with one named, the scene's wins for every piece.
TEST_F(GLTest, GltfMeshesInSceneFilesKeepTheirMaterialsUnlessTheSceneNamesOne) {
  const fs::path dir = fs::temp_directory_path() / "lightpack-gltf-mesh";
  fs::create_directories(dir);
  fs::copy_file(fs::path(LIGHTPACK_SOURCE_DIR) / "tests/gltf/corpus/texture-transform.gltf", dir / "piece.gltf",
                fs::copy_options::overwrite_existing);
  for (const bool named : {false, true}) {
    std::ofstream(dir / "scene.json") << R"({
      "camera": { "type": "orthographic", "position": [0, 0, 5], "target": [0, 0, 0], "height": 2 },
      "lights": [ { "type": "directional", "direction": [0, 0, -1], "intensity": 2 } ],
      "materials": { "white": { "baseColor": [1, 1, 1] } },
      "objects": [ { "mesh": "piece.gltf")" << (named ? R"(, "material": "white")" : "") << R"( } ] })";
    const LoadedScene loaded = loadSceneFile(dir / "scene.json");
    for (gl::RendererKind kind : {gl::RendererKind::Forward, gl::RendererKind::Clustered}) {
      const Rendered r{gl::makeRenderer(kind, loaded.scene, loaded.assets)->render(loaded.scene.camera, kSize), gl::toString(kind)};
      const std::string seen = {stripe(r.at(-1, 0)), stripe(r.at(1, 0))};
      EXPECT_EQ(seen, named ? "ww" : "gb") << r.renderer << (named ? ": the scene's white material" : ": the file's own stripes");
    }
  }
  fs::remove_all(dir);
}

// KHR_materials_variants drawn: the left quad red by default, blue and white under the variants;
// the right one green throughout. Written back by lightpack and read again, the variants stay.
TEST_F(GLTest, CorpusMaterialVariantsSwitchTheLeftQuad) {
  const LoadedScene loaded = loadSceneFile(fs::path(LIGHTPACK_SOURCE_DIR) / "tests/gltf/corpus/materials-variants.gltf");
  const fs::path copy = fs::temp_directory_path() / "lightpack-variants.glb";
  writeGltf(loaded.scene, loaded.assets, copy);
  const LoadedScene back = loadSceneFile(copy);
  fs::remove(copy);
  EXPECT_EQ(back.scene.materialVariants, loaded.scene.materialVariants);
  const auto drawn = [&](const LoadedScene& file, const char* variant) {
    Scene scene = file.scene;
    if (*variant) selectVariant(scene, variant);
    return Rendered{gl::makeRenderer(gl::RendererKind::Forward, scene, file.assets)->render(scene.camera, kSize), variant};
  };
  for (const LoadedScene* file : {&loaded, &back}) {
    const Rendered plain = drawn(*file, ""), blue = drawn(*file, "blue"), white = drawn(*file, "white");
    const auto hue = [](glm::vec3 c) { return glm::normalize(c); };
    EXPECT_GT(hue(plain.at(-1, 0)).r, 0.99f) << "red by default";
    EXPECT_GT(hue(blue.at(-1, 0)).b, 0.99f) << "blue under \"blue\"";
    EXPECT_NEAR(white.at(-1, 0).r, white.at(-1, 0).b, 1e-4f) << "white under \"white\"";
    EXPECT_GT(white.at(-1, 0).r, 0.1f);
    for (const Rendered* r : {&plain, &blue, &white}) EXPECT_GT(hue(r->at(1, 0)).g, 0.99f) << "green throughout";
  }
}

// Each corpus file written back out by lightpack (samplers, KHR_texture_transform, TEXCOORD_1,
// COLOR_0, alpha, sides, emissive strength) and read again draws the same picture.
TEST_F(GLTest, CorpusFilesRoundTripThroughLightpacksExport) {
  for (const auto& entry : fs::directory_iterator(fs::path(LIGHTPACK_SOURCE_DIR) / "tests/gltf/corpus")) {
    const LoadedScene original = loadSceneFile(entry.path());
    const fs::path copy = fs::temp_directory_path() / ("lightpack-corpus-" + entry.path().stem().string() + ".glb");
    writeGltf(original.scene, original.assets, copy);
    const LoadedScene back = loadSceneFile(copy);
    fs::remove(copy);
    const Image a = gl::makeRenderer(gl::RendererKind::Forward, original.scene, original.assets)->render(original.scene.camera, kSize);
    const Image b = gl::makeRenderer(gl::RendererKind::Forward, back.scene, back.assets)->render(original.scene.camera, kSize);
    int worst = 0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i) {
      worst = std::max(worst, std::abs(int(linearToSrgb8(a.rgba[i])) - int(linearToSrgb8(b.rgba[i]))));
    }
    EXPECT_LE(worst, 1) << entry.path().filename() << ": 8-bit steps apart";
  }
}

}  // namespace
}  // namespace lightpack::testing
