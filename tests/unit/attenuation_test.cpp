// Attenuation f = min(1, 1 / (d (d A2 + A1) + A0)) and the range rebase (docs/lighting-model.md).
// Expected values are computed by hand in the comments, never by the code under test.
#include "lightpack/light.hpp"
#include "lightpack/packing.hpp"
#include "lightpack/shading.hpp"

#include <gtest/gtest.h>

namespace lightpack {
namespace {

// The "range 50" row of the well-known constant/linear/quadratic table.
const Attenuation kTable{1.0f, 0.09f, 0.032f};

TEST(Attenuation, HandComputedDistances) {
  EXPECT_FLOAT_EQ(attenuationAt(kTable, 0.0f), 1.0f);          // 1 / (0 + 1) = 1
  EXPECT_FLOAT_EQ(attenuationAt(kTable, 1.0f), 0.8912656f);    // 1 / (1 (0.032 + 0.09) + 1) = 1 / 1.122
  EXPECT_FLOAT_EQ(attenuationAt(kTable, 5.0f), 0.4444444f);    // 1 / (5 (0.16 + 0.09) + 1) = 1 / 2.25
  EXPECT_FLOAT_EQ(attenuationAt(kTable, 10.0f), 0.19607843f);  // 1 / (10 (0.32 + 0.09) + 1) = 1 / 5.1
}

TEST(Attenuation, HornerEqualsExpandedPolynomial) {
  const Attenuation a{0.7f, 0.3f, 0.05f};
  for (double d = 0.0; d < 200.0; d += 0.37) {
    const double expanded = 1.0 / (0.05 * d * d + 0.3 * d + 0.7);
    const double expected = expanded < 1.0 ? expanded : 1.0;
    EXPECT_NEAR(attenuationAt(a, static_cast<float>(d)), expected, 1e-6 * expected) << "d = " << d;
  }
}

TEST(Attenuation, ClampedToAtMostOne) {
  EXPECT_FLOAT_EQ(attenuationAt({0.5f, 0, 0}, 3.0f), 1.0f);  // 1 / 0.5 = 2 -> min(1, 2) = 1
  EXPECT_FLOAT_EQ(attenuationAt({0, 0, 1}, 0.5f), 1.0f);     // 1 / 0.25 = 4 -> 1
  EXPECT_FLOAT_EQ(attenuationAt({0, 0, 1}, 2.0f), 0.25f);    // 1 / 4, below the clamp
  EXPECT_FLOAT_EQ(attenuationAt({0, 0, 1}, 0.0f), 1.0f);     // 1 / 0 would be inf: still 1
}

// A white point light straight above a fragment whose normal points at it: N.L = 1, so the
// diffuse sum is exactly the light's distance factor.
float diffuseBelow(const Light& light, float height) {
  const SurfacePoint p{light.position - glm::vec3(0, height, 0), {0, 1, 0}, {1, 1, 1}};
  const PackedLight packed = pack(light);
  return accumulateLights(p, light.position, 32, {&packed, 1}).diffuse.x;
}

TEST(Attenuation, ShaderLoopUsesIt) {
  const Light light = Light::point({0, 10, 0}).withAttenuation(1.0f, 0.09f, 0.032f);
  EXPECT_FLOAT_EQ(diffuseBelow(light, 5.0f), 0.4444444f);  // 1 / 2.25, as above
}

TEST(Attenuation, DirectionalLightsIgnoreDistance) {
  const PackedLight sun = pack(Light::directional({0, -1, 0}).withColor({0.5f, 0.5f, 0.5f}));
  for (glm::vec3 where : {glm::vec3(0, 0, 0), glm::vec3(1e4f, -300, 7), glm::vec3(-2, 1e3f, 0)}) {
    const SurfacePoint p{where, {0, 1, 0}, {1, 1, 1}};
    // Packed A = (1, 0, 0): f = 1 at every distance; N.L = 1; diffuse = colour = 0.5.
    EXPECT_FLOAT_EQ(accumulateLights(p, where + glm::vec3(0, 1, 0), 32, {&sun, 1}).diffuse.x, 0.5f);
  }
}

TEST(RangeRebase, ExactlyZeroAtAndBeyondTheRange) {
  // A = (1, 0, 1), range 3: fr = 1 / (1 + 9) = 0.1; f'(d) = (f - 0.1) / 0.9.
  const PackedLight light = pack(Light::point({0, 0, 0}).withAttenuation(1, 0, 1).withRange(3));
  EXPECT_FLOAT_EQ(light.attenuation.w, 0.1f);
  EXPECT_FLOAT_EQ(distanceFactor(light, 0.0f), 1.0f);        // (1 - 0.1) / 0.9
  EXPECT_FLOAT_EQ(distanceFactor(light, 1.0f), 0.44444445f);  // (0.5 - 0.1) / 0.9
  EXPECT_EQ(distanceFactor(light, 3.0f), 0.0f);
  EXPECT_EQ(distanceFactor(light, 4.0f), 0.0f);   // 1/17 < 0.1: clamped to 0, not negative
  EXPECT_EQ(distanceFactor(light, 1e6f), 0.0f);
}

TEST(RangeRebase, ContinuousUpToTheRange) {
  const PackedLight light = pack(Light::point({0, 0, 0}).withAttenuation(1, 0, 1).withRange(3));
  // Just inside: f(2.999) = 1 / (1 + 8.994) = 0.10006; (0.10006 - 0.1) / 0.9 = 6.67e-5.
  EXPECT_NEAR(distanceFactor(light, 2.999f), 6.67e-5f, 1e-6f);
  // No step anywhere: neighbouring samples never differ by more than the slope allows.
  float previous = distanceFactor(light, 0.0f);
  for (float d = 0.001f; d < 3.5f; d += 0.001f) {
    const float current = distanceFactor(light, d);
    EXPECT_LE(current, previous) << "d = " << d;  // monotone
    EXPECT_LT(previous - current, 1e-3f) << "step at d = " << d;
    previous = current;
  }
}

TEST(RangeRebase, NoRangeLeavesTheLecturesFormula) {
  const PackedLight light = pack(Light::point({0, 0, 0}).withAttenuation(1.0f, 0.09f, 0.032f));
  EXPECT_EQ(light.attenuation.w, 0.0f);
  for (float d : {0.0f, 1.0f, 5.0f, 10.0f, 1000.0f}) {
    EXPECT_EQ(distanceFactor(light, d), attenuationAt(kTable, d)) << "d = " << d;
  }
}

}  // namespace
}  // namespace lightpack
