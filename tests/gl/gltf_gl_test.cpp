// A glTF scene and the equivalent JSON scene render to the same floats; every example survives
// the trip to glTF and back.
#include "gl_test.hpp"

#include "lightpack/gl/renderer.hpp"
#include "lightpack/gltf.hpp"
#include "lightpack/image_io.hpp"
#include "lightpack/scene_assets.hpp"
#include "lightpack/scene_io.hpp"

#include <cmath>
#include <filesystem>

namespace lightpack::testing {
namespace {

namespace fs = std::filesystem;

TEST_F(GLTest, GltfAndEquivalentJsonSceneRenderTheSame) {
  // tests/gltf/equivalent.json uses only what glTF expresses exactly: the glTF falloff, PBR
  // materials with textures. Export it, import it, render both: the same floats.
  const fs::path json = fs::path(LIGHTPACK_SOURCE_DIR) / "tests/gltf/equivalent.json";
  const LoadedScene original = loadSceneFile(json);
  const fs::path gltf = fs::temp_directory_path() / "lightpack-equivalent.glb";
  EXPECT_EQ(writeGltf(original.scene, original.assets, gltf), std::vector<std::string>{});
  const LoadedScene imported = loadGltf(gltf);
  fs::remove(gltf);
  ASSERT_EQ(imported.scene.lights.size(), 3u);

  // One camera for both (the camera's own round trip is tested in tests/unit/gltf_test.cpp):
  // a 1-ulp change in the view matrix could move a silhouette by a pixel.
  const glm::ivec2 size{240, 135};
  const Image a = gl::makeRenderer(gl::RendererKind::Forward, original.scene, original.assets)->render(original.scene.camera, size);
  const Image b = gl::makeRenderer(gl::RendererKind::Forward, imported.scene, imported.assets)->render(original.scene.camera, size);
  double worst = 0;
  float brightest = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) {
    worst = std::max(worst, std::abs(double(a.rgba[i]) - b.rgba[i]) / std::max(1.0, std::abs(double(a.rgba[i]))));
    brightest = std::max(brightest, a.rgba[i] * float(i % 4 != 3));
  }
  EXPECT_LE(worst, 1e-4);
  EXPECT_GT(brightest, 0.2f) << "the scene is dark: the comparison proves little";
  std::printf("glTF vs JSON scene: max relative difference %.3g\n", worst);
}

// Every example, lightpack → glTF → lightpack: what glTF cannot say (ambient, the lecture's
// A0/A1/A2, Blinn-Phong specular colours, hard-edged spots, exposure) travels in lightpack's
// extras, so the picture comes back within one 8-bit step (PNG output) at every pixel.
TEST_F(GLTest, EveryExampleRoundTripsThroughGltfWithinOneStep) {
  for (const char* name : {"four-lights", "sun", "spotlights", "stage", "materials", "showcase"}) {
    const fs::path json = fs::path(LIGHTPACK_SOURCE_DIR) / "examples" / (std::string(name) + ".json");
    const LoadedScene original = loadSceneFile(json);
    const fs::path glb = fs::temp_directory_path() / (std::string("lightpack-roundtrip-") + name + ".glb");
    writeGltf(original.scene, original.assets, glb);
    const LoadedScene back = loadSceneFile(glb);
    fs::remove(glb);
    EXPECT_EQ(back.scene.ambient, original.scene.ambient) << name;
    EXPECT_EQ(back.scene.exposure, original.scene.exposure) << name;
    EXPECT_EQ(back.scene.toneMap, original.scene.toneMap) << name;
    EXPECT_EQ(back.scene.lightFalloff, original.scene.lightFalloff) << name;
    ASSERT_EQ(back.scene.lights.size(), original.scene.lights.size()) << name;
    const glm::ivec2 size{240, 135};
    const Image a = gl::makeRenderer(gl::RendererKind::Forward, original.scene, original.assets)->render(original.scene.camera, size);
    const Image b = gl::makeRenderer(gl::RendererKind::Forward, back.scene, back.assets)->render(original.scene.camera, size);
    int worst = 0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i) {
      if (i % 4 == 3) continue;
      worst = std::max(worst, std::abs(int(linearToSrgb8(a.rgba[i])) - int(linearToSrgb8(b.rgba[i]))));
    }
    EXPECT_LE(worst, 1) << name << ": 8-bit steps apart";
  }
}

}  // namespace
}  // namespace lightpack::testing
