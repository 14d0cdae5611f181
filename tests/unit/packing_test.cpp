// Each light type's packed vec4s against values written by hand (docs/light-layouts.md, classic layout).
#include "lightpack/light.hpp"
#include "lightpack/packing.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lightpack {
namespace {

void expectVec4(glm::vec4 actual, glm::vec4 expected, const char* what) {
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(actual[i], expected[i], 1e-6f) << what << "[" << i << "]";
}

TEST(Packing, Directional) {
  // Travels along (0, -2, 0): the packed xyz is the unit direction *to* the light, (0, 1, 0).
  const PackedLight p = pack(Light::directional({0, -2, 0}).withColor({1, 0.5f, 0}).withIntensity(2));
  expectVec4(p.position, {0, 1, 0, 0}, "position");
  expectVec4(p.color, {2, 1, 0, -1}, "color");              // colour x 2; cosInner -1 (not a spot)
  expectVec4(p.spotDirection, {0, 0, -1, -2}, "spotDirection");  // cosOuter -2
  expectVec4(p.attenuation, {1, 0, 0, 0}, "attenuation");   // f = 1, no range
}

TEST(Packing, Point) {
  const PackedLight p = pack(Light::point({1, 2, 3}).withColor({0.2f, 0.4f, 0.6f}).withAttenuation(1, 0.09f, 0.032f));
  expectVec4(p.position, {1, 2, 3, 1}, "position");
  expectVec4(p.color, {0.2f, 0.4f, 0.6f, -1}, "color");
  expectVec4(p.spotDirection, {0, 0, -1, -2}, "spotDirection");
  expectVec4(p.attenuation, {1, 0.09f, 0.032f, 0}, "attenuation");
}

TEST(Packing, PointWithRange) {
  // A = (1, 0, 1), range 3: fr = 1 / (3 (3 * 1 + 0) + 1) = 1 / 10.
  const PackedLight p = pack(Light::point({0, 0, 0}).withAttenuation(1, 0, 1).withRange(3));
  expectVec4(p.attenuation, {1, 0, 1, 0.1f}, "attenuation");
}

TEST(Packing, SpotWithFade) {
  // outer 60°: cos = 0.5; inner 0°: cos = 1. Axis (0, -2, 0) normalized to (0, -1, 0).
  const PackedLight p = pack(Light::spot({0, 4, 0}, {0, -2, 0}).withOuterAngle(60).withInnerAngle(0)
                                 .withAttenuation(1, 0, 0.05f));
  expectVec4(p.position, {0, 4, 0, 1}, "position");
  expectVec4(p.color, {1, 1, 1, 1}, "color");
  expectVec4(p.spotDirection, {0, -1, 0, 0.5f}, "spotDirection");
  expectVec4(p.attenuation, {1, 0, 0.05f, 0}, "attenuation");
}

TEST(Packing, SpotHardEdge) {
  // inner unset = outer = 60°: cosInner = 0.5 and cosOuter is widened to 0.5 - 1e-4 = 0.4999.
  const PackedLight p = pack(Light::spot({0, 4, 0}, {1, 0, 0}).withOuterAngle(60));
  EXPECT_NEAR(p.color.w, 0.5f, 1e-6f);
  EXPECT_NEAR(p.spotDirection.w, 0.4999f, 1e-6f);
  expectVec4(p.spotDirection, {1, 0, 0, 0.4999f}, "spotDirection");
}

TEST(Packing, ManyLightsKeepTheirOrder) {
  const std::vector<Light> lights{Light::point({1, 0, 0}), Light::directional({0, 0, 1})};
  const auto packed = pack(lights);
  ASSERT_EQ(packed.size(), 2u);
  expectVec4(packed[0].position, {1, 0, 0, 1}, "lights[0].position");
  expectVec4(packed[1].position, {0, 0, -1, 0}, "lights[1].position");
}

TEST(Packing, DarkSlotAddsNothing) {
  EXPECT_EQ(kDarkLight.color, glm::vec4(0, 0, 0, -1));
  EXPECT_EQ(kDarkLight.attenuation, glm::vec4(1, 0, 0, 0));
}

}  // namespace
}  // namespace lightpack
