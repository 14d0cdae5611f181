// The CPU reference shade() against values computed by hand, the specular gate, degenerate
// inputs, and a large random sweep that must never produce NaN or infinity.
#include "lightpack/light.hpp"
#include "lightpack/packing.hpp"
#include "lightpack/shading.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace lightpack {
namespace {

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

TEST(Shade, HandComputedHeadOn) {
  // Point light 2 above P, colour (1, 0.5, 0.25) x intensity 2 = (2, 1, 0.5), A = (1, 0, 0.25):
  // f = 1 / (2 (2 * 0.25 + 0) + 1) = 1 / 2 = 0.5. Eye above too: L = V = H = N, so N.L = N.H = 1.
  //   diffuse  = 0.5 * 1 * (2, 1, 0.5)      = (1, 0.5, 0.25)
  //   specular = 0.5 * 1 * 1^32 * (2, 1, 0.5) = (1, 0.5, 0.25)
  // base = (0.8, 0.8, 0.8) * texel (1, 0.5, 1) = (0.8, 0.4, 0.8); specular colour 0.5; ambient 0.1
  //   out = 0.1 * base + diffuse * base + specular * 0.5
  //       = (0.08, 0.04, 0.08) + (0.8, 0.2, 0.2) + (0.5, 0.25, 0.125) = (1.38, 0.49, 0.405)
  const PackedLight light = pack(Light::point({0, 2, 0}).withColor({1, 0.5f, 0.25f}).withIntensity(2)
                                     .withAttenuation(1, 0, 0.25f));
  const SurfacePoint p{{0, 0, 0}, {0, 1, 0}, {1, 0.5f, 1}};
  const Material m = blinnPhong({0.8f, 0.8f, 0.8f}, {0.5f, 0.5f, 0.5f}, 32);
  const glm::vec3 out = shade(p, {0, 2, 0}, m, glm::vec3(0.1f), {&light, 1});
  EXPECT_NEAR(out.x, 1.38f, 1e-6f);
  EXPECT_NEAR(out.y, 0.49f, 1e-6f);
  EXPECT_NEAR(out.z, 0.405f, 1e-6f);
}

TEST(Shade, HandComputedOffAxisHighlight) {
  // Sun straight overhead (L = (0, 1, 0)), eye at 45°: V = (1, 1, 0) / sqrt 2,
  // H = normalize(L + V) = (0.7071, 1.7071, 0) / 1.8478 = (0.38268, 0.92388, 0) -> N.H = cos 22.5°.
  // specular = 0.92388^32 = exp(32 ln 0.92388) = exp(-2.53357) = 0.0793763; diffuse = N.L = 1.
  const PackedLight sun = pack(Light::directional({0, -1, 0}));
  const SurfacePoint p{{0, 0, 0}, {0, 1, 0}, {1, 1, 1}};
  const LightSum sum = accumulateLights(p, {3, 3, 0}, 32, {&sun, 1});
  EXPECT_NEAR(sum.diffuse.x, 1.0f, 1e-6f);
  EXPECT_NEAR(sum.specular.x, 0.0793763f, 1e-5f);
}

TEST(Shade, LightsAddUp) {
  // Two suns from above with colours (1, 0, 0) and (0, 0, 1): diffuse is their sum (1, 0, 1).
  const std::vector<PackedLight> lights = pack(std::vector<Light>{
      Light::directional({0, -1, 0}).withColor({1, 0, 0}),
      Light::directional({0, -1, 0}).withColor({0, 0, 1})});
  const SurfacePoint p{{0, 0, 0}, {0, 1, 0}, {1, 1, 1}};
  const LightSum sum = accumulateLights(p, {0, 1, 0}, 32, lights);
  EXPECT_EQ(sum.diffuse, glm::vec3(1, 0, 1));
}

TEST(Shade, SpecularGateWhenSurfaceFacesAway) {
  // Light grazing from just below the horizon, eye above: N.H = 0.90 > 0 but N.L < 0, so the
  // gate (N.L > 0 ? 1 : 0) must remove the highlight (it would be 0.9^32 = 0.034 without it).
  const PackedLight below = pack(Light::directional({-1, 0.1f, 0}));  // travels up: L = (1, -0.1, 0)
  const SurfacePoint p{{0, 0, 0}, {0, 1, 0}, {1, 1, 1}};
  const glm::vec3 eye{-1, 1, 0};
  ASSERT_GT(glm::dot(p.normal, safeNormalize(glm::vec3(below.position) + safeNormalize(eye))), 0.5f);
  const LightSum sum = accumulateLights(p, eye, 32, {&below, 1});
  EXPECT_EQ(sum.diffuse, glm::vec3(0));
  EXPECT_EQ(sum.specular, glm::vec3(0));

  // N.L = 0 exactly (light along the surface): the gate is closed too.
  const PackedLight grazing = pack(Light::directional({-1, 0, 0}));
  EXPECT_EQ(accumulateLights(p, eye, 32, {&grazing, 1}).specular, glm::vec3(0));
}

TEST(Shade, FragmentExactlyAtTheLight) {
  // toLight = 0: L must be 0 (not NaN), so N.L = 0, no diffuse, no specular, finite output.
  for (const Light& light : {Light::point({1, 2, 3}), Light::spot({1, 2, 3}, {0, -1, 0})}) {
    const PackedLight packed = pack(light);
    const SurfacePoint p{{1, 2, 3}, {0, 1, 0}, {1, 1, 1}};
    const glm::vec3 out = shade(p, {0, 5, 0}, Material{}, glm::vec3(0.1f), {&packed, 1});
    EXPECT_TRUE(finite(out)) << light;
    EXPECT_EQ(out, glm::vec3(0.1f)) << light;  // ambient * base only
  }
}

TEST(Shade, DegenerateNormalAndEyeAtFragment) {
  const PackedLight light = pack(Light::point({0, 1, 0}));
  const SurfacePoint p{{0, 0, 0}, {0, 0, 0}, {1, 1, 1}};
  EXPECT_TRUE(finite(shade(p, {0, 0, 0}, Material{}, glm::vec3(0), {&light, 1})));
  EXPECT_EQ(safeNormalize(glm::vec3(0)), glm::vec3(0));
  EXPECT_EQ(safeNormalize(glm::vec3(0, 3, 0)), glm::vec3(0, 1, 0));
}

// Random valid lights of every type with every option, random fragments (some exactly at a
// light, some with zero normals, some with the eye on the surface): 100,000 evaluations.
TEST(Shade, RandomSweepNeverProducesNaNOrInfinity) {
  std::mt19937 rng(20261212);
  std::uniform_real_distribution<float> unit(0, 1), coord(-50, 50);
  auto v3 = [&] { return glm::vec3(coord(rng), coord(rng), coord(rng)); };
  auto nonzero = [&] { glm::vec3 v = v3(); return glm::length(v) > 0 ? v : glm::vec3(0, -1, 0); };
  auto randomLight = [&]() {
    Light light;
    switch (rng() % 3) {
      case 0: light = Light::directional(nonzero()); break;
      case 1: light = Light::point(v3()); break;
      default: {
        light = Light::spot(v3(), nonzero()).withOuterAngle(0.01f + 89.99f * unit(rng));
        const int edge = static_cast<int>(rng() % 3);
        if (edge == 1) light.innerAngle = light.outerAngle;                  // hard edge
        if (edge == 2) light.innerAngle = light.outerAngle * unit(rng);      // fade band
      }
    }
    light.color = glm::vec3(unit(rng), unit(rng), unit(rng)) * 10.0f;
    light.intensity = unit(rng) * 100;
    if (light.isPositional()) {
      light.attenuation = {unit(rng) < 0.2f ? 0 : unit(rng), unit(rng), unit(rng) < 0.2f ? 0 : unit(rng)};
      if (light.attenuation == Attenuation{0, 0, 0}) light.attenuation.quadratic = 1;
      if (rng() % 2) {
        const float r = 1 + 99 * unit(rng);
        if (attenuationAt(light.attenuation, r) < 1) light.range = r;
      }
    }
    return light;
  };

  int evaluations = 0;
  for (int scene = 0; scene < 12500; ++scene) {
    std::vector<Light> lights;
    const int n = 1 + static_cast<int>(rng() % 8);
    for (int i = 0; i < n; ++i) lights.push_back(randomLight());
    const std::vector<PackedLight> packed = pack(lights);
    const Material material = blinnPhong(glm::vec3(unit(rng)), glm::vec3(unit(rng)), 0.01f + 500 * unit(rng));
    for (int f = 0; f < 8; ++f, ++evaluations) {
      SurfacePoint p{v3(), nonzero(), glm::vec3(unit(rng))};
      if (f == 0) p.position = lights[0].position;        // exactly at a light
      if (f == 1) p.normal = glm::vec3(0);                 // degenerate normal
      const glm::vec3 eye = f == 2 ? p.position : v3();    // eye on the surface
      const glm::vec3 out = shade(p, eye, material, glm::vec3(0.05f), packed);
      ASSERT_TRUE(finite(out)) << "scene " << scene << " fragment " << f << " light 0: " << lights[0];
      ASSERT_GE(std::min({out.x, out.y, out.z}), 0.0f);
    }
  }
  EXPECT_EQ(evaluations, 100000);
}

}  // namespace
}  // namespace lightpack
