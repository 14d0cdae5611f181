// Orbit: the camera the viewers turn, zoom and pan, checked against hand-placed positions.
#include "lightpack/orbit.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace lightpack {
namespace {

void expectNear(glm::vec3 a, glm::vec3 b, float tolerance = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(Orbit, PlacesTheCameraByYawAndPitchAboutUp) {
  Orbit o;
  o.target = {1, 2, 3};
  o.distance = 2;
  o.yaw = 0, o.pitch = 0;
  expectNear(o.apply(Camera{}).position, {1, 2, 5});  // yaw 0: on +z of the target
  o.yaw = std::acos(0.0f);
  expectNear(o.apply(Camera{}).position, {3, 2, 3});  // yaw 90°: on +x
  o.pitch = std::acos(0.0f) / 2;                      // 45° up: √2 across, √2 up
  expectNear(o.apply(Camera{}).position, {1 + std::sqrt(2.0f), 2 + std::sqrt(2.0f), 3});
  EXPECT_EQ(o.apply(Camera{}).target, o.target);
}

TEST(Orbit, FromGivesBackTheCameraItCameFrom) {
  Camera c;
  c.position = {3, 5, -4};
  c.target = {0, 1, 0};
  const Camera back = Orbit::from(c).apply(c);
  expectNear(back.position, c.position);
  expectNear(back.up, c.up);
  c.up = {0, 0, 1};  // a z-up scene keeps its up axis
  c.position = {0, -5, 2};
  const Orbit zUp = Orbit::from(c);
  expectNear(zUp.apply(c).position, c.position);
  EXPECT_NEAR(zUp.pitch, std::asin(2 / std::sqrt(40.0f)), 1e-5f);  // (0, −6, 2) from the target
}

TEST(Orbit, TurnStopsShortOfThePolesAndZoomStaysInRange) {
  Orbit o;
  o.turn(0.5f, 10);
  EXPECT_FLOAT_EQ(o.pitch, Orbit::kMaxPitch);
  EXPECT_FLOAT_EQ(o.yaw, 0.5f);
  EXPECT_NEAR(Orbit::kMaxPitch, 89.0 * std::acos(-1.0) / 180, 1e-6);
  o.zoom(1e-9f);
  EXPECT_FLOAT_EQ(o.distance, Orbit::kMinDistance);
  o.zoom(1e12f);
  EXPECT_FLOAT_EQ(o.distance, Orbit::kMaxDistance);
}

TEST(Orbit, PanMovesTheTargetAcrossTheView) {
  Orbit o;
  o.yaw = 0, o.pitch = 0, o.distance = 10;  // looking along −z: right is +x, up is +y
  o.pan({0.1f, 0.2f});
  expectNear(o.target, {1, 2, 0});
}

}  // namespace
}  // namespace lightpack
