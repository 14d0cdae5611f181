// The branchless spot factor spotF = clamp((spotDot - cosOuter) / (cosInner - cosOuter), 0, 1).
#include "lightpack/light.hpp"
#include "lightpack/packing.hpp"
#include "lightpack/shading.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lightpack {
namespace {

// L (surface -> light) for a spot that points straight down (axis (0, -1, 0)) and a surface
// point whose -L makes spotDot with the axis.
glm::vec3 toLightFor(float spotDot) {
  return -glm::vec3(std::sqrt(1 - spotDot * spotDot), -spotDot, 0);
}

TEST(Spotlight, InsideOutsideAndFadeBand) {
  // outer 30°, inner 20°: cos 30° = 0.8660254, cos 20° = 0.9396926.
  const PackedLight spot = pack(Light::spot({0, 0, 0}, {0, -1, 0}).withOuterAngle(30).withInnerAngle(20));
  EXPECT_FLOAT_EQ(spotFactor(spot, toLightFor(0.95f)), 1.0f);  // inside the inner cone
  EXPECT_FLOAT_EQ(spotFactor(spot, toLightFor(1.0f)), 1.0f);   // on the axis
  EXPECT_FLOAT_EQ(spotFactor(spot, toLightFor(0.8f)), 0.0f);   // outside the outer cone
  EXPECT_FLOAT_EQ(spotFactor(spot, toLightFor(-1.0f)), 0.0f);  // behind the light
  // In the band: (0.9 - 0.8660254) / (0.9396926 - 0.8660254) = 0.0339746 / 0.0736672 = 0.46119.
  EXPECT_NEAR(spotFactor(spot, toLightFor(0.9f)), 0.46119f, 1e-4f);
}

TEST(Spotlight, MidpointOfTheBandIsOneHalf) {
  // outer 60° (cos 0.5), inner 0° (cos 1): the midpoint spotDot 0.75 gives (0.75 - 0.5) / 0.5.
  const PackedLight spot = pack(Light::spot({0, 0, 0}, {0, -1, 0}).withOuterAngle(60).withInnerAngle(0));
  EXPECT_NEAR(spotFactor(spot, toLightFor(0.75f)), 0.5f, 1e-6f);
}

TEST(Spotlight, HardEdgeHasNoNaNAndCutsAtTheAngle) {
  // inner == outer == 30°: cosInner - cosOuter would be 0; the packer widens it to 1e-4.
  const PackedLight spot = pack(Light::spot({0, 0, 0}, {0, -1, 0}).withOuterAngle(30));
  EXPECT_NEAR(spot.color.w - spot.spotDirection.w, kMinSpotCosineBand, 1e-7f);  // float rounding
  for (float dot : {-1.0f, 0.0f, 0.8f, 0.86f, 0.8660254f, 0.87f, 1.0f}) {
    const float f = spotFactor(spot, toLightFor(dot));
    EXPECT_FALSE(std::isnan(f)) << "spotDot " << dot;
  }
  EXPECT_FLOAT_EQ(spotFactor(spot, toLightFor(0.8660254f)), 1.0f);  // exactly on the edge: lit
  EXPECT_FLOAT_EQ(spotFactor(spot, toLightFor(0.87f)), 1.0f);       // just inside
  EXPECT_FLOAT_EQ(spotFactor(spot, toLightFor(0.86f)), 0.0f);       // just outside
}

TEST(Spotlight, OmnidirectionalLightsAreNeverCut) {
  // Packed cosines -2 / -1: spotF = clamp(spotDot + 2, 0, 1) = 1 on all of [-1, 1].
  const PackedLight omni = pack(Light::point({0, 0, 0}));
  for (float dot = -1.0f; dot <= 1.0f; dot += 0.125f) {
    EXPECT_EQ(spotFactor(omni, toLightFor(dot)), 1.0f) << "spotDot " << dot;
  }
  EXPECT_EQ(spotFactor(omni, glm::vec3(0, 0, 1)), 1.0f);   // straight along the packed axis
  EXPECT_EQ(spotFactor(omni, glm::vec3(0, 0, -1)), 1.0f);  // spotDot = -1
  const PackedLight sun = pack(Light::directional({0, -1, 0}));
  EXPECT_EQ(spotFactor(sun, glm::vec3(0, 1, 0)), 1.0f);
}

TEST(Spotlight, ShaderLoopAppliesIt) {
  // A spot 1 above a floor, outer 30° hard edge: a point at 20° from the axis is lit with
  // N.L = cos 20° = 0.9396926; a point at 40° gets nothing.
  const PackedLight spot = pack(Light::spot({0, 1, 0}, {0, -1, 0}).withOuterAngle(30));
  const glm::vec3 eye{0, 5, 0};
  const SurfacePoint lit{{std::tan(0.34906585f), 0, 0}, {0, 1, 0}, {1, 1, 1}};   // tan 20°
  const SurfacePoint dark{{std::tan(0.6981317f), 0, 0}, {0, 1, 0}, {1, 1, 1}};   // tan 40°
  EXPECT_NEAR(accumulateLights(lit, eye, 32, {&spot, 1}).diffuse.x, 0.9396926f, 1e-6f);
  EXPECT_EQ(accumulateLights(dark, eye, 32, {&spot, 1}).diffuse.x, 0.0f);
}

}  // namespace
}  // namespace lightpack
