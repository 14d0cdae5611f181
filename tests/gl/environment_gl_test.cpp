// The environment light on the GPU (docs/environment.md): the prefiltered maps against the
// panorama, and spheres of every roughness × metallic against the Monte Carlo reference of
// src/lights/ibl.cpp, at small sizes so that the suite stays fast.
#include "gl_test.hpp"

#include "lightpack/gl/environment_maps.hpp"
#include "lightpack/gl/multisample.hpp"
#include "lightpack/gl/renderer.hpp"
#include "lightpack/ibl.hpp"
#include "lightpack/material.hpp"
#include "lightpack/panorama.hpp"

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdio>
#include <memory>

namespace lightpack {
namespace {

using testing::GLTest;

// Small maps: 64² faces, 256 GGX samples (the suite's budget; the tool's defaults are larger).
gl::EnvironmentFilter smallFilter() { return {.faceSize = 64, .levels = 5, .specularSamples = 256, .irradianceSize = 16, .irradianceSamples = 512}; }

// The irradiance cube at three face centres (+Y, +X, −Y) against the panorama's cosine-weighted mean
// radiance about +Y, by 16,384 cosine samples on the CPU.
TEST_F(GLTest, IrradianceIsTheCosineWeightedMeanOfThePanorama) {
  const Image neutral = neutralPanorama(256);
  gl::EnvironmentFilter filter = smallFilter();
  filter.faceSize = 128, filter.irradianceSize = 32, filter.irradianceSamples = 2048;
  const gl::EnvironmentMaps maps(neutral, filter);
  std::printf("prefiltered in %.0f ms\n", maps.prefilterMs());
  for (const auto& [face, direction] : {std::pair{2, glm::vec3(0, 1, 0)}, std::pair{0, glm::vec3(1, 0, 0)}, std::pair{3, glm::vec3(0, -1, 0)}}) {
    const Image irradiance = maps.readFace(true, face, 0);
    const float* centre = irradiance.pixel(16, 16);
    // A white Lambertian surface (metallic 0, no Fresnel weighting) is not what pbrEnvironment computes, so
    // the mean is taken directly: the diffuse estimator of environmentReference with base 1 and F = 0 is it.
    glm::dvec3 mean(0);
    const glm::vec3 t = std::abs(direction.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 u = glm::normalize(glm::cross(t, direction)), v = glm::cross(direction, u);
    constexpr int n = 16384;
    for (int i = 0; i < n; ++i) {
      const glm::vec2 xi = hammersley(static_cast<unsigned>(i), n);
      const float r = std::sqrt(xi.x), phi = 6.2831853f * xi.y;
      const glm::vec3 L = r * std::cos(phi) * u + r * std::sin(phi) * v + std::sqrt(1 - xi.x) * direction;
      mean += glm::dvec3(samplePanorama(neutral, L));
    }
    mean /= n;
    std::printf("face %d: %.4f against %.4f\n", face, centre[1], mean.y);
    EXPECT_NEAR(centre[1], mean.y, 0.05 * mean.y) << "face " << face;  // the PDF-chosen source mips blur a little
  }
}

struct SphereCase {
  float roughness, metallic;
};

// An orthographic view of a unit sphere from +Z, 96² pixels over a height of 2.4: pixel (x, y)
// (row 0 at the top) sees the sphere where its normal is ((px, py), sqrt(1 − px² − py²)).
TEST_F(GLTest, SpheresUnderTheEnvironmentMatchTheMonteCarloReference) {
  const Image neutral = neutralPanorama(256);
  const auto maps = std::make_shared<const gl::EnvironmentMaps>(neutral, smallFilter());
  constexpr int kSide = 96;
  const float rotation = 30;
  double worstMean = 0;
  for (const float metallic : {0.0f, 1.0f}) {
    for (const float roughness : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f}) {
      Scene scene;
      scene.camera.type = Camera::Type::Orthographic;
      scene.camera.position = {0, 0, 5};
      scene.camera.height = 2.4f;
      scene.ambient = glm::vec3(0);
      scene.materials["m"] = SceneMaterial{.material = pbr(glm::vec3(0.9f, 0.6f, 0.3f), metallic, roughness)};
      SceneObject ball;
      ball.mesh = "sphere";
      ball.material = "m";
      ball.scale = glm::vec3(2);
      scene.objects = {ball};
      const auto renderer = gl::makeRenderer(gl::RendererKind::Forward, scene, testing::builtinMeshAssets(96));
      renderer->setEnvironment(maps, 1, rotation);
      const Image image = renderer->render(scene.camera, {kSide, kSide});
      double error = 0, reference = 0;
      int pixels = 0;
      for (int y = 4; y < kSide; y += 8) {
        for (int x = 4; x < kSide; x += 8) {
          const float px = (static_cast<float>(x) + 0.5f) / kSide * 2.4f - 1.2f, py = 1.2f - (static_cast<float>(y) + 0.5f) / kSide * 2.4f;
          if (px * px + py * py > 0.8f) continue;  // the rim: the mesh's facets and grazing views
          const glm::vec3 N{px, py, std::sqrt(1 - px * px - py * py)};
          PbrSurface s = untexturedSurface(scene.materials["m"].material);
          const glm::vec3 expected = environmentReference(neutral, rotation, N, {0, 0, 1}, s, 4096);
          const float* got = image.pixel(x, y);
          for (int c = 0; c < 3; ++c) {
            error += std::abs(got[c] - expected[c]);
            reference += expected[c];
          }
          ++pixels;
        }
      }
      const double mean = error / reference;
      std::printf("roughness %.2f metallic %.0f: mean relative error %.4f over %d pixels\n", roughness, metallic, mean, pixels);
      worstMean = std::max(worstMean, mean);
      EXPECT_LT(mean, metallic > 0 ? 0.2 : 0.08) << "roughness " << roughness << ", metallic " << metallic;
    }
  }
  std::printf("worst mean relative error %.4f\n", worstMean);
}

// Every renderer reads the environment the same way, in both shading models: the clustered and
// brute-force pictures equal the forward one, and without the environment the picture is the one
// of before (no LP_ENVIRONMENT, the constant ambient only).
TEST_F(GLTest, EveryRendererAndBothModelsReadTheEnvironmentAlike) {
  const auto maps = std::make_shared<const gl::EnvironmentMaps>(neutralPanorama(128), smallFilter());
  Scene scene;
  scene.camera.position = {0, 1, 4};
  scene.ambient = glm::vec3(0.02f);
  scene.materials["metal"] = SceneMaterial{.material = pbr(glm::vec3(0.9f), 1, 0.3f)};
  scene.materials["plastic"] = SceneMaterial{.material = blinnPhong(glm::vec3(0.6f, 0.2f, 0.1f), glm::vec3(0.3f), 32)};
  SceneObject a, b;
  a.mesh = b.mesh = "sphere";
  a.material = "metal", b.material = "plastic";
  a.position = {-0.7f, 0, 0}, b.position = {0.7f, 0, 0};
  scene.objects = {a, b};
  scene.lights = {Light::directional({0.3f, -1, -0.4f}).withIntensity(0.5f)};
  const SceneAssets assets = testing::builtinMeshAssets(32);
  std::vector<Image> lit, plain;
  for (const auto kind : {gl::RendererKind::Forward, gl::RendererKind::Clustered, gl::RendererKind::BruteForce}) {
    const auto renderer = gl::makeRenderer(kind, scene, assets);
    plain.push_back(renderer->render(scene.camera, {96, 64}));
    renderer->setEnvironment(maps, 0.8f, 45);
    lit.push_back(renderer->render(scene.camera, {96, 64}));
  }
  float brighter = 0;
  for (std::size_t k = 1; k < lit.size(); ++k) {
    for (std::size_t i = 0; i < lit[0].rgba.size(); ++i) {
      EXPECT_NEAR(lit[k].rgba[i], lit[0].rgba[i], 1.0f / 255) << "renderer " << k << ", value " << i;
      if (lit[k].rgba[i] - lit[0].rgba[i] > 1.0f / 255) break;
    }
  }
  for (std::size_t i = 0; i < lit[0].rgba.size(); ++i) brighter = std::max(brighter, lit[0].rgba[i] - plain[0].rgba[i]);
  EXPECT_GT(brighter, 0.1f) << "the environment adds no light";
  // Taken away again, the renderer draws what it drew before it had one.
  const auto renderer = gl::makeRenderer(gl::RendererKind::Forward, scene, assets);
  renderer->setEnvironment(maps);
  renderer->setEnvironment(nullptr);
  EXPECT_EQ(renderer->render(scene.camera, {96, 64}).rgba, plain[0].rgba);
}

// KHR_materials_clearcoat under a uniform environment of radiance c: the coat's prefiltered
// radiance is c at every roughness, so a coated pixel is mix(uncoated, c, w) with the hand formula
// w = clearcoat × (0.04 + 0.96 (1 − N·V)⁵) (the coat's normal is the sphere's), in both renderers.
// An uncoated base of the same material is the "under" of each pixel.
TEST_F(GLTest, AClearcoatReflectsTheEnvironmentByItsFresnelWeight) {
  const glm::vec3 c(0.8f, 0.5f, 0.2f);
  Image uniform{64, 32, {}};
  for (int i = 0; i < 64 * 32; ++i) uniform.rgba.insert(uniform.rgba.end(), {c.r, c.g, c.b, 1});
  const auto maps = std::make_shared<const gl::EnvironmentMaps>(uniform, smallFilter());
  constexpr int kSide = 64;
  Scene scene;
  scene.camera.type = Camera::Type::Orthographic;
  scene.camera.position = {0, 0, 5};
  scene.camera.height = 2.4f;
  scene.ambient = glm::vec3(0);
  Material plain = pbr(glm::vec3(0.1f, 0.3f, 0.6f), 0, 0.7f), coated = plain;
  coated.clearcoat = 0.8f;
  coated.clearcoatRoughness = 0.4f;
  SceneObject ball;
  ball.mesh = "sphere";
  ball.material = "m";
  ball.scale = glm::vec3(2);
  scene.objects = {ball};
  for (const auto kind : {gl::RendererKind::Forward, gl::RendererKind::Clustered}) {
    std::vector<Image> images;
    for (const Material& m : {plain, coated}) {
      scene.materials["m"] = SceneMaterial{.material = m};
      const auto renderer = gl::makeRenderer(kind, scene, testing::builtinMeshAssets(96));
      renderer->setEnvironment(maps, 1, 0);
      images.push_back(renderer->render(scene.camera, {kSide, kSide}));
    }
    int compared = 0;
    for (int y = 4; y < kSide; y += 8) {
      for (int x = 4; x < kSide; x += 8) {
        const float px = (static_cast<float>(x) + 0.5f) / kSide * 2.4f - 1.2f, py = 1.2f - (static_cast<float>(y) + 0.5f) / kSide * 2.4f;
        if (px * px + py * py > 0.8f) continue;  // the rim: the mesh's facets
        // On the unit sphere P = N; lightpack's V is normalize(eye − P), orthographic too.
        const glm::vec3 N{px, py, std::sqrt(1 - px * px - py * py)};
        const float NdotV = glm::dot(N, glm::normalize(scene.camera.position - N));
        const float w = 0.8f * (0.04f + 0.96f * std::pow(1 - NdotV, 5.0f));
        // The weight each channel shows, (coated − under) / (c − under): one weight for all three
        // (the coat is colourless), and the hand formula's within 1 % (the mesh's facets move N·V a little
        // where it is small: 0.16682 seen for 0.16562 at N·V = 0.30).
        for (int ch = 0; ch < 3; ++ch) {
          const float under = images[0].pixel(x, y)[ch];
          const float seen = (images[1].pixel(x, y)[ch] - under) / (c[ch] - under);
          EXPECT_NEAR(seen, w, 0.01f * w) << gl::toString(kind) << " at " << x << ", " << y << ", channel " << ch;
          const float red = (images[1].pixel(x, y)[0] - images[0].pixel(x, y)[0]) / (c[0] - images[0].pixel(x, y)[0]);
          EXPECT_NEAR(seen, red, 1e-4f * w) << gl::toString(kind) << " at " << x << ", " << y << ": one weight for every channel";
        }
        ++compared;
      }
    }
    EXPECT_GT(compared, 20);
  }
}

// What is drawn where no object is: the environment itself (sharp: the panorama in the view
// direction, turned and scaled), its mean colour, or transparent black, through both resolves.
TEST_F(GLTest, TheBackgroundIsTheEnvironmentItsMeanOrNothing) {
  const Image neutral = neutralPanorama(256);
  gl::EnvironmentFilter filter = smallFilter();
  filter.faceSize = 128;
  const auto maps = std::make_shared<const gl::EnvironmentMaps>(neutral, filter);
  Scene scene;
  scene.camera.position = {0, 0, 0};
  scene.camera.target = {0, 0.2f, -1};
  const auto renderer = gl::makeRenderer(gl::RendererKind::Forward, scene, testing::builtinMeshAssets(8));
  const glm::ivec2 size{64, 36};
  const glm::vec3 centre = glm::normalize(glm::vec3(0, 0.2f, -1));
  renderer->setEnvironment(maps, 0.5f, 60, Background::Sharp);
  const Image sharp = renderer->render(scene.camera, size);
  const glm::vec3 expected = 0.5f * samplePanorama(neutral, environmentLookup(centre, 60));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(sharp.pixel(32, 18)[c], expected[c], 0.03f * expected[c] + 1e-3f) << c;
  renderer->setEnvironment(maps, 0.5f, 60, Background::Color);
  const Image flat = renderer->render(scene.camera, size);
  EXPECT_NEAR(flat.pixel(3, 3)[1], 0.5f * maps->meanRadiance().g, 1e-5f);
  EXPECT_NEAR(flat.pixel(60, 30)[1], flat.pixel(3, 3)[1], 1e-6f);
  renderer->setEnvironment(maps, 0.5f, 60, Background::None);
  for (const int samples : {1, 4}) {
    if (samples > gl::supportedSampleCounts().back()) continue;
    const Image none = renderer->render(scene.camera, size, {samples, gl::DisplayMapping{}});
    EXPECT_EQ(none.pixel(32, 18)[3], 0.0f) << samples << " samples";
    EXPECT_EQ(none.pixel(32, 18)[1], 0.0f) << samples << " samples";
  }
}

}  // namespace
}  // namespace lightpack
