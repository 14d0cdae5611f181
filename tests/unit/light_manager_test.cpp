// LightManager: capacity, the lecture's slot API, typed handles, change tracking.
#include "lightpack/error.hpp"
#include "lightpack/light_manager.hpp"

#include <gtest/gtest.h>

#include <string>

namespace lightpack {
namespace {

std::string errorOf(auto&& call) {
  try {
    call();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(LightManager, DefaultCapacityIsTheLecturesMaxLights) {
  LightManager lights;
  EXPECT_EQ(lights.capacity(), 8);
  EXPECT_EQ(lights.lightCount(), 0);
  EXPECT_EQ(lights.array(LightArray::Colors).size(), 8u);
  EXPECT_EQ(errorOf([] { LightManager none(0); }), "LightManager capacity 0 must be at least 1");
}

TEST(LightManager, FullIsAnErrorNamingCapacityAndTheClusteredPath) {
  LightManager lights(3);
  for (int i = 0; i < 3; ++i) lights.add(Light::point({float(i), 0, 0}));
  const std::string message = errorOf([&] { lights.add(Light::point({0, 0, 0})); });
  EXPECT_NE(message.find("capacity is 3 lights"), std::string::npos) << message;
  EXPECT_NE(message.find("gl::ClusteredLights"), std::string::npos) << message;
  EXPECT_EQ(lights.occupiedCount(), 3);
}

TEST(LightManager, AddPacksIntoSlots) {
  LightManager lights;
  const LightHandle a = lights.add(Light::point({1, 2, 3}));
  const LightHandle b = lights.add(Light::directional({0, -1, 0}).withColor({1, 0, 0}));
  EXPECT_EQ(a.slot, 0u);
  EXPECT_EQ(b.slot, 1u);
  EXPECT_EQ(lights.lightCount(), 2);
  EXPECT_EQ(lights.array(LightArray::Positions)[0], glm::vec4(1, 2, 3, 1));
  EXPECT_EQ(lights.array(LightArray::Positions)[1], glm::vec4(0, 1, 0, 0));
  EXPECT_EQ(lights.array(LightArray::Colors)[1], glm::vec4(1, 0, 0, -1));
  EXPECT_EQ(lights.get(b).color, glm::vec3(1, 0, 0));
}

TEST(LightManager, InvalidLightIsRejectedWithItsSlot) {
  LightManager lights;
  lights.add(Light::point({0, 0, 0}));
  EXPECT_EQ(errorOf([&] { lights.add(Light::point({0, 0, 0}).withIntensity(-1)); }),
            "light 1: intensity -1 is negative");
  EXPECT_EQ(lights.occupiedCount(), 1);  // nothing changed
}

TEST(LightManager, StaleHandlesAreDetected) {
  LightManager lights;
  const LightHandle first = lights.add(Light::point({1, 0, 0}));
  lights.remove(first);
  EXPECT_FALSE(lights.contains(first));
  const LightHandle second = lights.add(Light::point({2, 0, 0}));
  EXPECT_EQ(second.slot, first.slot);  // the slot is reused ...
  EXPECT_NE(second.generation, first.generation);  // ... under a new generation
  EXPECT_NE(errorOf([&] { lights.update(first, Light::point({9, 9, 9})); }).find("stale handle"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { lights.remove(first); }).find("stale handle"), std::string::npos);
  EXPECT_NE(errorOf([&] { lights.get(LightHandle{}); }).find("stale handle"), std::string::npos);
  EXPECT_NE(errorOf([&] { lights.get(LightHandle{99, 1}); }).find("stale handle"), std::string::npos);
  EXPECT_EQ(lights.get(second).position, glm::vec3(2, 0, 0));  // the stale update did nothing
}

TEST(LightManager, RemovedSlotsBecomeDarkAndCountShrinks) {
  LightManager lights;
  const LightHandle a = lights.add(Light::point({1, 0, 0}));
  const LightHandle b = lights.add(Light::point({2, 0, 0}));
  lights.remove(a);
  EXPECT_EQ(lights.lightCount(), 2);  // slot 1 still in use; slot 0 is dark
  EXPECT_EQ(lights.packed(0), kDarkLight);
  lights.remove(b);
  EXPECT_EQ(lights.lightCount(), 0);
}

TEST(LightManager, LectureSlotApi) {
  LightManager lights;
  lights.setPosition(2, {0, 5, 0}, true);
  lights.setColor(2, {1, 0.5f, 0});
  lights.setSpotlight(2, {0, -3, 0}, 60, 0);
  lights.setAttenuation(2, {1, 0, 1}, 3.0f);
  EXPECT_EQ(lights.lightCount(), 3);
  EXPECT_EQ(lights.occupiedCount(), 1);
  const PackedLight p = lights.packed(2);
  EXPECT_EQ(p.position, glm::vec4(0, 5, 0, 1));
  EXPECT_NEAR(p.color.w, 1.0f, 1e-6f);        // cos 0° kept next to the colour
  EXPECT_EQ(glm::vec3(p.color), glm::vec3(1, 0.5f, 0));
  EXPECT_NEAR(p.spotDirection.y, -1.0f, 1e-6f);
  EXPECT_NEAR(p.spotDirection.w, 0.5f, 1e-6f);  // cos 60°
  EXPECT_NEAR(p.attenuation.w, 0.1f, 1e-6f);    // fr = 1 / (1 + 9)
  lights.setColor(2, {0, 0, 1});
  EXPECT_NEAR(lights.packed(2).color.w, 1.0f, 1e-6f);  // setColor keeps the cosine
  lights.clearSpotlight(2);
  EXPECT_EQ(lights.packed(2).spotDirection, kDarkLight.spotDirection);
  EXPECT_EQ(lights.packed(2).color, glm::vec4(0, 0, 1, -1));
  lights.clearSlot(2);
  EXPECT_EQ(lights.lightCount(), 0);
}

TEST(LightManager, SlotApiChecksIndicesValuesAndOwners) {
  LightManager lights(4);
  EXPECT_EQ(errorOf([&] { lights.setColor(4, {1, 1, 1}); }),
            "LightManager::setColor: light 4 is outside the capacity of 4 lights (0..3)");
  EXPECT_EQ(errorOf([&] { lights.setSpotlight(1, {0, -1, 0}, 30, 40); }),
            "light 1: innerAngle 40° is larger than outerAngle 30°");
  EXPECT_EQ(lights.occupiedCount(), 0);  // a refused call claims nothing
  const LightHandle h = lights.add(Light::point({0, 0, 0}));
  EXPECT_NE(errorOf([&] { lights.setColor(static_cast<int>(h.slot), {1, 0, 0}); }).find("owned by a LightHandle"),
            std::string::npos);
}

TEST(LightManager, ChangeTrackingNamesOnlyWhatChanged) {
  LightManager lights;
  EXPECT_TRUE(lights.anyDirty());  // the first upload writes everything
  const LightHandle a = lights.add(Light::point({0, 1, 0}));
  lights.add(Light::point({0, 2, 0}));
  const LightHandle c = lights.add(Light::point({0, 3, 0}));
  lights.markUploaded();
  EXPECT_FALSE(lights.anyDirty());

  // A colour change marks only lightColors, only that slot, and not the count.
  lights.update(c, Light(lights.get(c)).withColor({1, 0, 0}));
  EXPECT_EQ(lights.dirty(LightArray::Colors), (DirtyRange{2, 1}));
  EXPECT_FALSE(lights.dirty(LightArray::Positions));
  EXPECT_FALSE(lights.dirty(LightArray::SpotDirections));
  EXPECT_FALSE(lights.dirty(LightArray::Attenuations));
  EXPECT_FALSE(lights.countDirty());

  // Two slots changed: one range covering both.
  lights.update(a, Light(lights.get(a)).withColor({0, 1, 0}));
  EXPECT_EQ(lights.dirty(LightArray::Colors), (DirtyRange{0, 3}));
  lights.markUploaded();

  // Writing the same value again changes nothing.
  lights.update(a, lights.get(a));
  EXPECT_FALSE(lights.anyDirty());

  // Removing the last light changes the count.
  lights.remove(c);
  EXPECT_TRUE(lights.countDirty());
  EXPECT_EQ(lights.lightCount(), 2);
}

}  // namespace
}  // namespace lightpack
