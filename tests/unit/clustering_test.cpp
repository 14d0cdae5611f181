// Automatic ranges (docs/lighting-model.md#ranges: the 1/1024 rule) and the CPU side of cluster assignment.
#include "lightpack/clustering.hpp"
#include "bench/grid_scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <span>

namespace lightpack {
namespace {

TEST(AutomaticRange, WhereTheLightFallsTo1Over1024) {
  // A = (1, 0, 1), white: 1 + d² = 1024 -> d = sqrt(1023) = 31.9844.
  EXPECT_NEAR(automaticRange(Light::point({0, 0, 0}).withAttenuation(1, 0, 1)), 31.9844f, 1e-3f);
  // Linear only, colour max 0.5: 1 + 2 d = 512 -> d = 255.5.
  EXPECT_NEAR(automaticRange(Light::point({0, 0, 0}).withColor({0.5f, 0.1f, 0}).withAttenuation(1, 2, 0)), 255.5f, 1e-3f);
  // Intensity counts: A = (1, 0, 4), intensity 4: 1 + 4 d² = 4096 -> d = 31.9961.
  EXPECT_NEAR(automaticRange(Light::point({0, 0, 0}).withIntensity(4).withAttenuation(1, 0, 4)), 31.9961f, 1e-3f);
  // No falloff: never reaches 1/1024 (global); black: reaches nothing.
  EXPECT_TRUE(std::isinf(automaticRange(Light::point({0, 0, 0}))));
  EXPECT_EQ(automaticRange(Light::point({0, 0, 0}).withIntensity(0).withAttenuation(1, 0, 1)), 0.0f);
  // The rebased value at the automatic range is 0, and the change anywhere is at most 1/1024.
  const Light light = Light::point({0, 0, 0}).withAttenuation(1, 0, 1);
  const float r = automaticRange(light);
  const float fr = attenuationAt(light.attenuation, r);
  EXPECT_NEAR(fr, 1.0f / 1024, 1e-7f);
  for (float d = 0; d < r; d += 0.25f) {
    const float f = attenuationAt(light.attenuation, d);
    EXPECT_LE(f - (f - fr) / (1 - fr), 1.0f / 1024 + 1e-7f) << d;
  }
}

TEST(ClusterAssignment, GlobalsFirstAndEveryClusterListSorted) {
  Scene scene = makeGridScene(64);
  scene.lights.push_back(Light::directional({0, -1, 0}));
  const ClusterFrame a = assignLights(scene.lights, scene.camera, {1280, 720});
  // Global: the directional light, plus any light that would be listed in most clusters (at
  // 64 lights of range 11.25, the few right below the camera). They head the index list.
  ASSERT_GE(a.globalCount, 1);
  EXPECT_LT(a.globalCount, 8);
  const auto globals = std::span(a.indices).first(static_cast<std::size_t>(a.globalCount));
  EXPECT_NE(std::find(globals.begin(), globals.end(), 64u), globals.end()) << "directional not global";
  EXPECT_TRUE(std::is_sorted(globals.begin(), globals.end()));
  ASSERT_EQ(a.clusters.size(), static_cast<std::size_t>(a.grid.clusterCount()) * 2);
  std::size_t total = static_cast<std::size_t>(a.globalCount);
  for (int c = 0; c < a.grid.clusterCount(); ++c) {
    const std::uint32_t offset = a.clusters[2 * c], count = a.clusters[2 * c + 1];
    EXPECT_EQ(offset, total);
    for (std::uint32_t j = 0; j < count; ++j) {
      const std::uint32_t light = a.indices[offset + j];
      EXPECT_LT(light, 65u);
      EXPECT_EQ(std::find(globals.begin(), globals.end(), light), globals.end()) << "a global light in a list";
      if (j > 0) {
        EXPECT_LT(a.indices[offset + j - 1], a.indices[offset + j]);
      }
    }
    total += count;
  }
  EXPECT_EQ(total, a.indices.size());
  EXPECT_GT(total, static_cast<std::size_t>(a.globalCount));
}

TEST(ClusterAssignment, LightsOutsideTheViewAreInNoCluster) {
  Scene scene = makeGridScene(4);
  scene.lights = {Light::point({0, 0.5f, 100}).withAttenuation(1, 0, 1).withRange(2),   // behind the camera
                  Light::point({500, 0.5f, 0}).withAttenuation(1, 0, 1).withRange(2)};  // far to the side
  const ClusterFrame a = assignLights(scene.lights, scene.camera, {1280, 720});
  EXPECT_TRUE(a.indices.empty());
  EXPECT_EQ(a.globalCount, 0);
}

// The lights another loop draws (LightTable::exclusions()) are listed nowhere, global or not;
// the others are listed exactly as without them.
TEST(ClusterAssignment, LeftOutLightsAreListedNowhere) {
  Scene scene = makeGridScene(16);
  scene.lights.push_back(Light::directional({0, -1, 0}));
  const glm::ivec2 viewport{640, 360};
  const FrameView view = FrameView::of(scene.camera, viewport);
  ClusterAssigner assigner{ClusterConfig{}};
  ClusterFrame all, some;
  assigner.assign(scene.lights, view, viewport, scene.lightFalloff, {}, all);
  std::vector<std::uint8_t> leftOut(scene.lights.size(), 0);
  leftOut[3] = leftOut[16] = 1;  // a point light and the directional one
  assigner.assign(scene.lights, view, viewport, scene.lightFalloff, {}, some, leftOut);
  auto listed = [](const ClusterFrame& f, std::uint32_t light) {
    return std::count(f.indices.begin(), f.indices.end(), light);
  };
  ASSERT_GT(listed(all, 3), 0);
  ASSERT_GT(listed(all, 16), 0);
  EXPECT_EQ(listed(some, 3), 0);
  EXPECT_EQ(listed(some, 16), 0);
  EXPECT_EQ(some.globalCount, all.globalCount - 1);
  for (std::uint32_t light = 0; light < 16; ++light) {
    if (light != 3) {
      EXPECT_EQ(listed(some, light), listed(all, light)) << light;
    }
  }
}

TEST(ClusterAssignment, OverflowIsReportedNotTruncated) {
  const Scene scene = makeGridScene(256);
  ClusterConfig config;
  config.maxIndices = 10;
  const ClusterFrame a = assignLights(scene.lights, scene.camera, {1280, 720}, config);
  EXPECT_TRUE(a.overflowed);
  EXPECT_TRUE(a.indices.empty());
  EXPECT_TRUE(a.clusters.empty());
}

}  // namespace
}  // namespace lightpack
