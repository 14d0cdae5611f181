// The clustered renderer against its brute-force mode (same buffer layout, every light for every
// fragment), the light-count view against a CPU recount, and index-list overflow.
#include "gl_test.hpp"

#include "lightpack/clustering.hpp"
#include "lightpack/gl/multisample.hpp"
#include "lightpack/gl/renderer.hpp"
#include "bench/grid_scene.hpp"
#include "lightpack/log.hpp"
#include "lightpack/mesh.hpp"
#include "lightpack/scene_assets.hpp"
#include "lightpack/scene_io.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <random>

namespace lightpack::testing {
namespace {

constexpr glm::ivec2 kSize{192, 108};

SceneAssets planeAndSphere() { return builtinMeshAssets(24); }

// Largest per-channel difference between two renders of the same size.
float largestDifference(const Image& a, const Image& b) {
  float worst = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) worst = std::max(worst, std::abs(a.rgba[i] - b.rgba[i]));
  return worst;
}

// Largest per-channel difference between the clustered and brute-force renders.
float clusteredVersusBruteForce(const Scene& scene, const SceneAssets& assets, glm::ivec2 size = kSize,
                                const gl::Sampling& sampling = {}) {
  const auto clustered = gl::makeRenderer(gl::RendererKind::Clustered, scene, assets);
  const auto brute = gl::makeRenderer(gl::RendererKind::BruteForce, scene, assets);
  const Image a = clustered->render(scene.camera, size, sampling);
  return largestDifference(a, brute->render(scene.camera, size, sampling));
}

TEST_F(GLTest, ClusteredEqualsBruteForceOnTheGridScene) {
  for (int n : {64, 1024}) {
    const Scene scene = makeGridScene(n);
    EXPECT_LE(clusteredVersusBruteForce(scene, planeAndSphere(), {320, 180}), 1.0f / 255) << n << " lights";
  }
}

TEST_F(GLTest, ClusteredEqualsBruteForceOnEveryExample) {
  for (const char* name : {"four-lights", "sun", "spotlights", "stage"}) {
    const std::string path = std::string(LIGHTPACK_SOURCE_DIR) + "/examples/" + name + ".json";
    const Scene scene = loadScene(path);
    EXPECT_LE(clusteredVersusBruteForce(scene, loadAssets(scene, path)), 1.0f / 255) << name;
  }
}

// Random scenes: every light type, ranges and automatic ranges, spots with fades and hard
// edges, lights behind the camera, across the near plane, and cameras inside light volumes.
TEST_F(GLTest, ClusteredEqualsBruteForceOnRandomScenes) {
  std::mt19937 rng(777);
  auto uniform = [&](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); };
  auto vec = [&](float lo, float hi) { return glm::vec3(uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)); };
  const SceneAssets assets = planeAndSphere();
  for (int s = 0; s < 20; ++s) {
    Scene scene;
    scene.camera.position = vec(-6, 6) + glm::vec3(0, 4, 0);
    scene.camera.target = vec(-2, 2);
    scene.camera.near = uniform(0.05f, 0.5f);
    scene.camera.far = uniform(20, 80);
    if (s % 5 == 4) {
      scene.camera.type = Camera::Type::Orthographic;
      scene.camera.height = uniform(4, 12);
    }
    scene.ambient = glm::vec3(0.02f);
    scene.materials["m"] = SceneMaterial{.material = blinnPhong(glm::vec3(0.8f), glm::vec3(0.3f), 24)};
    // Half-transparent balls in every third scene: the depth pre-pass leaves them out, so the
    // tiles' bounds must reach in front of the opaque depth and out to the sky behind them.
    SceneMaterial glass{.material = blinnPhong(glm::vec3(0.3f, 0.6f, 0.9f), glm::vec3(0.5f), 40)};
    glass.material.alphaMode = AlphaMode::Blend;
    glass.material.alpha = 0.5f;
    scene.materials["glass"] = glass;
    SceneObject plane;
    plane.mesh = "plane";
    plane.material = "m";
    plane.scale = {20, 1, 20};
    scene.objects.push_back(plane);
    for (int o = 0; o < 4; ++o) {
      SceneObject ball;
      ball.mesh = "sphere";
      ball.material = s % 3 == 1 && o % 2 ? "glass" : "m";
      ball.position = vec(-4, 4) * glm::vec3(1, 0.3f, 1) + glm::vec3(0, 0.5f, 0);
      scene.objects.push_back(ball);
    }
    const int count = 1 + static_cast<int>(rng() % 40);
    for (int i = 0; i < count; ++i) {
      const glm::vec3 where = i == 0 ? scene.camera.position + glm::vec3(0.01f)   // camera inside its volume
                              : i == 1 ? scene.camera.position - 2.0f * glm::normalize(scene.camera.target - scene.camera.position)  // behind
                              : vec(-8, 8) * glm::vec3(1, 0.5f, 1) + glm::vec3(0, 2, 0);
      Light light = rng() % 3 == 0 ? Light::spot(where, vec(-1, 1) + glm::vec3(0, -1.5f, 0)).withOuterAngle(uniform(10, 90))
                                   : Light::point(where);
      if (light.type == LightType::Spot && rng() % 2) light.innerAngle = light.outerAngle * uniform(0, 1);
      if (rng() % 7 == 0) light = Light::directional(vec(-1, 1) + glm::vec3(0, -1.5f, 0));
      light.color = vec(0.2f, 1);
      light.intensity = uniform(0.5f, 3);
      if (light.isPositional()) {
        light.attenuation = {1, uniform(0, 0.5f), uniform(0.05f, 1)};
        if (rng() % 2) light.range = uniform(1, 8);
      }
      scene.lights.push_back(light);
    }
    EXPECT_LE(clusteredVersusBruteForce(scene, assets), 1.0f / 255) << "random scene " << s;
  }
}

TEST_F(GLTest, LightCountViewEqualsACpuRecountOfTheClusterLists) {
  // Straight down at a horizontal plane with an orthographic camera: every fragment lies at
  // view depth 10, so its cluster is known on the CPU: its pixel's tile, the slice of depth 10.
  Scene scene;
  scene.camera.type = Camera::Type::Orthographic;
  scene.camera.position = {0, 10, 0};
  scene.camera.target = {0, 0, 0};
  scene.camera.up = {0, 0, -1};
  scene.camera.height = 8;
  scene.camera.near = 1;
  scene.camera.far = 50;
  scene.materials["m"] = {};
  SceneObject plane;
  plane.mesh = "plane";
  plane.material = "m";
  plane.scale = {40, 1, 40};
  scene.objects.push_back(plane);
  scene.lights.push_back(Light::directional({0, -1, 0}));
  std::mt19937 rng(5);
  for (int i = 0; i < 30; ++i) {
    const float x = std::uniform_real_distribution<float>(-8, 8)(rng), z = std::uniform_real_distribution<float>(-5, 5)(rng);
    scene.lights.push_back(Light::point({x, 0.5f, z}).withAttenuation(1, 0, 1).withRange(1.5f));
  }
  const glm::ivec2 size{160, 96};
  // Without depth bounds, and with them: the depth pre-pass sees depth 10 in every tile, and
  // the CPU is told the same.
  for (const bool bounded : {false, true}) {
    gl::RendererOptions options;
    options.clusters.depthBounds = bounded;
    const auto renderer = gl::makeRenderer(gl::RendererKind::Clustered, scene, planeAndSphere(), options);
    const Image counts = renderer->renderLightCounts(scene.camera, size);
    ClusterAssigner assigner(options.clusters);
    const glm::ivec2 tiles = tileCountFor(size, options.clusters.tileSize);
    const std::vector<glm::vec2> bounds(bounded ? static_cast<std::size_t>(tiles.x * tiles.y) : 0, glm::vec2(10, 10));
    ClusterFrame cpu;
    assigner.assign(scene.lights, FrameView::of(scene.camera, size), size, LightFalloff::ConstantLinearQuadratic, bounds, cpu);
    int mismatches = 0;
    std::size_t listed = 0;
    for (int y = 0; y < size.y; ++y) {
      for (int x = 0; x < size.x; ++x) {
        const int glY = size.y - 1 - y;  // the image's row 0 is the top; tiles count from the bottom
        const int tx = x / cpu.grid.tileSize, ty = glY / cpu.grid.tileSize;
        const glm::vec2 slicing = cpu.tileSlices[static_cast<std::size_t>(ty * cpu.grid.tiles.x + tx)];
        const int slice = static_cast<int>(std::floor(std::log(10.0f) * slicing.x + slicing.y));
        const int cluster = cpu.grid.clusterIndex(tx, ty, slice);
        const std::uint32_t expected = static_cast<std::uint32_t>(cpu.globalCount) + cpu.clusters[2 * cluster + 1];
        listed += cpu.clusters[2 * cluster + 1];
        mismatches += counts.pixel(x, y)[0] != static_cast<float>(expected);
      }
    }
    EXPECT_EQ(mismatches, 0) << (bounded ? "with" : "without") << " depth bounds";
    EXPECT_EQ(cpu.globalCount, 1);  // the directional light
    EXPECT_GT(listed, 0u);
  }
}

TEST_F(GLTest, IndexListOverflowStillRendersEveryLight) {
  const Scene scene = makeGridScene(256);
  const SceneAssets assets = planeAndSphere();
  gl::RendererOptions tiny;
  tiny.clusters.maxIndices = 100;  // far fewer than the ~50,000 entries this frame needs
  std::vector<std::string> warnings;
  const LogSink previous = setLogSink([&](LogLevel, const std::string& m) { warnings.push_back(m); });
  const auto clustered = gl::makeRenderer(gl::RendererKind::Clustered, scene, assets, tiny);
  const Image a = clustered->render(scene.camera, kSize);
  clustered->render(scene.camera, kSize);  // a second overflowing frame: no second warning
  setLogSink(previous);
  EXPECT_TRUE(clustered->stats().fellBack);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("no light is dropped"), std::string::npos) << warnings[0];
  const Image b = gl::makeRenderer(gl::RendererKind::BruteForce, scene, assets)->render(scene.camera, kSize);
  EXPECT_LE(largestDifference(a, b), 1.0f / 255);
}

TEST_F(GLTest, ClusteredMatchesForwardWithinTheAutomaticRangeBound) {
  // four-lights.json has unranged lights: the clustered path gives them automatic ranges, so the
  // picture may move by at most 1/1024 per light (docs/lighting-model.md), 4/1024 here, times material colour.
  const std::string path = std::string(LIGHTPACK_SOURCE_DIR) + "/examples/four-lights.json";
  const Scene scene = loadScene(path);
  const SceneAssets assets = loadAssets(scene, path);
  const Image f = gl::makeRenderer(gl::RendererKind::Forward, scene, assets)->render(scene.camera, kSize);
  const Image c = gl::makeRenderer(gl::RendererKind::Clustered, scene, assets)->render(scene.camera, kSize);
  const float worst = largestDifference(f, c);
  EXPECT_LE(worst, 4.0f / 1024 * 1.0001f);
  EXPECT_GT(worst, 0.0f) << "automatic ranges should change something";
}

// Depth bounds list fewer lights (the grid scene's ground fills a tile's depth range of about a
// unit, where the grid's slices are 1.6 deep) and never one that adds something.
TEST_F(GLTest, DepthBoundsEvaluateFewerPairsAndDropNoneThatAffect) {
  const Scene scene = makeGridScene(1024);
  double evaluated[2] = {0, 0};
  Image counts[2];
  for (const bool bounded : {false, true}) {
    gl::RendererOptions options;
    options.clusters.depthBounds = bounded;
    counts[bounded] = gl::makeRenderer(gl::RendererKind::Clustered, scene, planeAndSphere(), options)
                          ->renderLightCounts(scene.camera, {640, 360});
    for (std::size_t p = 0; p < counts[bounded].rgba.size(); p += 4) evaluated[bounded] += counts[bounded].rgba[p];
  }
  int differing = 0;
  for (std::size_t p = 0; p < counts[0].rgba.size(); p += 4) differing += counts[0].rgba[p + 1] != counts[1].rgba[p + 1];
  EXPECT_EQ(differing, 0) << "pixels whose affecting lights changed";
  EXPECT_LT(evaluated[1], 0.8 * evaluated[0]) << evaluated[1] << " pairs with depth bounds, " << evaluated[0] << " without";
}

// A glass ball, which the depth pre-pass leaves out, in front of the ground and against the sky,
// lit by small lights around it: its fragments lie nearer than the ground's depth bounds, and
// where it covers the sky, in tiles the opaque pass saw nothing of.
TEST_F(GLTest, DepthBoundsKeepTheLightsOfBlendedObjects) {
  Scene scene;
  scene.camera.position = {0, 1.6f, 6};
  scene.camera.target = {0, 1.2f, 0};
  scene.camera.far = 30;
  scene.materials["ground"] = SceneMaterial{.material = blinnPhong(glm::vec3(0.8f), glm::vec3(0.3f), 24)};
  SceneMaterial glass{.material = blinnPhong(glm::vec3(0.6f, 0.8f, 1.0f), glm::vec3(0.5f), 40)};
  glass.material.alphaMode = AlphaMode::Blend;
  glass.material.alpha = 0.6f;
  scene.materials["glass"] = glass;
  SceneObject ground, ball;
  ground.mesh = "plane";
  ground.material = "ground";
  ground.scale = {8, 1, 8};
  ball.mesh = "sphere";
  ball.material = "glass";
  ball.position = {0, 1.4f, 0};
  ball.scale = glm::vec3(1.2f);
  scene.objects = {ground, ball};
  std::mt19937 rng(11);
  auto uniform = [&](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); };
  for (int i = 0; i < 300; ++i) {
    const glm::vec3 p{uniform(-1.8f, 1.8f), uniform(0.2f, 2.6f), uniform(-1.8f, 1.8f)};
    scene.lights.push_back(Light::point(p).withColor({uniform(0.3f, 1), uniform(0.3f, 1), 1}).withAttenuation(1, 0, 4).withRange(0.7f));
  }
  EXPECT_LE(clusteredVersusBruteForce(scene, planeAndSphere(), {320, 180}), 1.0f / 255);
}

// With 4 samples per pixel the depth bounds come from every sample (shaders/depth_range.frag).
// Sixteen boxes a tenth of a pixel wide, each at another sixteenth of a pixel, against nothing,
// each lit by a small light in front of it: some are hit by none of the pixels' first samples,
// so bounds from one sample (a blit, or sample 0) leave their tiles empty and the boxes dark.
TEST_F(GLTest, DepthBoundsOfAMultisampleTargetKeepEveryLight) {
  if (gl::supportedSampleCounts().back() < 4) GTEST_SKIP() << "this GL offers no 4-sample target";
  Scene scene;
  scene.camera.type = Camera::Type::Orthographic;
  scene.camera.position = {0, 0, 10};
  scene.camera.height = 12;  // 120 pixels: 0.1 a pixel, x from -32 at the left edge of 640
  scene.ambient = glm::vec3(0);
  scene.materials["m"] = SceneMaterial{.material = blinnPhong(glm::vec3(0.8f), glm::vec3(0.3f), 24)};
  for (int k = 0; k < 16; ++k) {
    SceneObject box;
    box.mesh = "cube";
    box.material = "m";
    const float kf = static_cast<float>(k), column = 40 * kf + 20 + (kf + 0.5f) / 16;  // a box per 32-pixel tile
    box.position = {-32 + 0.1f * column, 0, 0};
    box.scale = {0.01f, 10, 0.5f};
    scene.objects.push_back(box);
    for (float y : {-2.0f, 2.0f}) scene.lights.push_back(Light::point({box.position.x, y, 1}).withAttenuation(1, 0, 4).withRange(1.5f));
  }
  const glm::ivec2 size{640, 120};
  const gl::Sampling four{4, std::nullopt};
  const auto clustered = gl::makeRenderer(gl::RendererKind::Clustered, scene, planeAndSphere());
  const Image a = clustered->render(scene.camera, size, four);
  EXPECT_GT(clustered->stats().depthPassMs, 0) << "the depth pre-pass did not run";
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  const Image b = gl::makeRenderer(gl::RendererKind::BruteForce, scene, planeAndSphere())->render(scene.camera, size, four);
  EXPECT_LE(largestDifference(a, b), 1.0f / 255);
  float lit = 0;
  for (std::size_t p = 0; p < b.rgba.size(); p += 4) lit = std::max(lit, b.rgba[p]);
  EXPECT_GT(lit, 0.02f) << "the boxes are not lit at all: the test shows nothing";
}

// The early-out loop (docs/lighting-model.md#the-per-light-loop) skips only lights that add 0,
// so every renderer draws the same picture with it, in both shading models (materials.json and
// showcase.json are PBR).
TEST_F(GLTest, EarlyOutLoopDrawsTheBranchlessPicture) {
  gl::RendererOptions branchless, earlyOut;
  branchless.loop = gl::LightLoop::Branchless;
  earlyOut.loop = gl::LightLoop::EarlyOut;
  for (const char* name : {"examples/four-lights.json", "examples/stage.json", "examples/materials.json", "examples/showcase.json",
                           "tests/gltf/corpus/clearcoat-normal.gltf"}) {  // a coat with a normal of its own: its own early-out test
    const LoadedScene loaded = loadSceneFile(std::string(LIGHTPACK_SOURCE_DIR) + "/" + name);
    const Scene& scene = loaded.scene;
    const SceneAssets& assets = loaded.assets;
    for (auto kind : {gl::RendererKind::Forward, gl::RendererKind::Clustered, gl::RendererKind::BruteForce}) {
      const Image a = gl::makeRenderer(kind, scene, assets, branchless)->render(scene.camera, kSize);
      const Image b = gl::makeRenderer(kind, scene, assets, earlyOut)->render(scene.camera, kSize);
      EXPECT_EQ(largestDifference(a, b), 0.0f) << name << " " << gl::toString(kind);
    }
  }
}

// The web build's texel tables (rows of 2D textures) hold the same texels as the desktop's buffer
// textures: the same picture, bit for bit, from the clustered and brute-force renderers; 1,024
// lights fill four rows of lights and 1.5 of cluster lists.
TEST_F(GLTest, TexelTablesInTwoDTexturesDrawTheBufferTexturesPicture) {
  gl::RendererOptions buffer, rows;
  buffer.texelLayout = gl::TexelLayout::BufferTexture;
  rows.texelLayout = gl::TexelLayout::Rows2D;
  for (int n : {64, 1024}) {
    const Scene scene = makeGridScene(n);
    const SceneAssets assets = planeAndSphere();
    for (auto kind : {gl::RendererKind::Clustered, gl::RendererKind::BruteForce}) {
      const Image a = gl::makeRenderer(kind, scene, assets, buffer)->render(scene.camera, {320, 180});
      const Image b = gl::makeRenderer(kind, scene, assets, rows)->render(scene.camera, {320, 180});
      EXPECT_EQ(largestDifference(a, b), 0.0f) << n << " lights, " << gl::toString(kind);
    }
  }
}

}  // namespace
}  // namespace lightpack::testing
