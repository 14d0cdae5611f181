// SlotPool and LightTable: generational handles, versions instead of dirty ranges, exclusions.
#include "test_support.hpp"
#include "lightpack/error.hpp"
#include "lightpack/light_table.hpp"
#include "lightpack/slot_pool.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace lightpack {
namespace {

using test_support::errorOf;

TEST(SlotPool, TakesTheLowestFreeSlotAndAFreedHandleGoesStale) {
  SlotPool pool;
  const SlotHandle a = pool.take(), b = pool.take(), c = pool.take();
  EXPECT_EQ(a, (SlotHandle{0, 1}));
  EXPECT_EQ(b, (SlotHandle{1, 1}));
  EXPECT_EQ(c, (SlotHandle{2, 1}));
  pool.free(1);
  EXPECT_FALSE(pool.contains(b));
  EXPECT_EQ(pool.end(), 3u);
  EXPECT_EQ(pool.takenCount(), 2u);
  const SlotHandle again = pool.take();
  EXPECT_EQ(again, (SlotHandle{1, 2}));  // the same slot, a new generation
  EXPECT_FALSE(pool.contains(b));
  EXPECT_TRUE(pool.contains(again));
  pool.free(2);
  EXPECT_EQ(pool.end(), 2u);
  EXPECT_FALSE(pool.contains(SlotHandle{}));  // generation 0 is never issued
  pool.freeAll();
  EXPECT_EQ(pool.end(), 0u);
  EXPECT_FALSE(pool.contains(a));
}

TEST(LightTable, StoresEachLightOnceWithItsPackedFields) {
  LightTable table;
  const LightHandle h = table.add(Light::point({1, 2, 3}).withColor({0.5f, 0.25f, 1}));
  EXPECT_EQ(table.size(), 1);
  EXPECT_EQ(table.slotCount(), 1);
  EXPECT_EQ(table.get(h).position, glm::vec3(1, 2, 3));
  const PackedLight expected = pack(table.get(h), 0, table.falloff());
  EXPECT_EQ(table.packed(0).position, expected.position);
  EXPECT_EQ(table.array(LightArray::Colors)[0], expected.color);
  EXPECT_EQ(table.array(LightArray::Attenuations)[0], expected.attenuation);
}

TEST(LightTable, InvalidLightsAreRefusedNamingTheSlotBeforeAnythingChanges) {
  LightTable table;
  table.add(Light::point({0, 0, 0}));
  const std::uint64_t version = table.version();
  Light bad = Light::spot({0, 0, 0}, {0, -1, 0});
  bad.outerAngle = 200;
  const std::string message = errorOf([&] { table.add(bad); });
  EXPECT_EQ(message.rfind("light 1: ", 0), 0u) << message;
  EXPECT_EQ(table.size(), 1);
  EXPECT_EQ(table.version(), version);
  const std::vector<Light> lights{Light::point({0, 0, 0}), bad};
  EXPECT_EQ(errorOf([&] { table.assign(lights); }).rfind("light 1: ", 0), 0u);
  EXPECT_EQ(table.version(), version);
}

TEST(LightTable, OnlyTheChangedFieldsGetANewVersion) {
  LightTable table;
  const LightHandle h = table.add(Light::point({0, 0, 0}));
  const std::uint64_t before = table.version();
  Light brighter = table.get(h);
  table.update(h, brighter.withIntensity(2));  // the colour field only
  EXPECT_GT(table.versionOf(0, LightArray::Colors), before);
  EXPECT_LE(table.versionOf(0, LightArray::Positions), before);
  EXPECT_LE(table.versionOf(0, LightArray::Attenuations), before);
  EXPECT_GT(table.versionOf(0), before);
  const std::uint64_t after = table.version();
  table.update(h, table.get(h));  // the same light: nothing changes
  EXPECT_EQ(table.version(), after);
}

TEST(LightTable, StaleHandlesAreNamedAsSuch) {
  LightTable table;
  const LightHandle h = table.add(Light::point({0, 0, 0}));
  table.remove(h);
  EXPECT_EQ(errorOf([&] { table.update(h, Light::point({1, 1, 1})); }),
            "LightTable::update: stale handle (slot 0, generation 1): its light was removed or it never came from "
            "this LightTable");
  const LightHandle again = table.add(Light::point({2, 0, 0}));
  EXPECT_EQ(again.slot, 0u);
  EXPECT_FALSE(table.contains(h));
  EXPECT_TRUE(table.contains(again));
}

TEST(LightTable, AFreeSlotPacksDarkAndTheCountCoversTheHighestTaken) {
  LightTable table;
  const LightHandle a = table.add(Light::point({0, 0, 0}));
  table.add(Light::point({1, 0, 0}));
  table.remove(a);
  EXPECT_EQ(table.size(), 1);
  EXPECT_EQ(table.slotCount(), 2);
  EXPECT_EQ(table.packed(0).color, kDarkLight.color);
  EXPECT_EQ(table.packed(0).attenuation, kDarkLight.attenuation);
}

TEST(LightTable, AssignReplacesEveryLightAndKeepsTheVersionsOfUnchangedSlots) {
  LightTable table;
  std::vector<Light> lights{Light::point({0, 0, 0}), Light::point({1, 0, 0}), Light::point({2, 0, 0})};
  table.assign(lights);
  const LightHandle first{0, 1};
  EXPECT_TRUE(table.contains(first));
  const std::uint64_t before = table.version();
  lights[1] = lights[1].withIntensity(3);
  lights.pop_back();
  table.assign(lights);
  EXPECT_FALSE(table.contains(first));  // every earlier handle goes stale
  EXPECT_EQ(table.slotCount(), 2);
  EXPECT_LE(table.versionOf(0), before);  // slot 0 holds the same light
  EXPECT_GT(table.versionOf(1), before);
  EXPECT_GT(table.versionOf(2), before);  // freed
}

TEST(LightTable, AnExcludedSlotPacksDarkButKeepsItsLight) {
  LightTable table;
  const Light lamp = Light::point({0, 1, 0}).withIntensity(4);
  Light brighter = lamp;
  brighter.intensity = 8;
  const LightHandle h = table.add(lamp);
  const std::uint64_t before = table.version();
  table.exclude(0, true);
  EXPECT_TRUE(table.excluded(0));
  EXPECT_EQ(table.exclusions()[0], 1);
  EXPECT_EQ(table.packed(0).color, kDarkLight.color);
  EXPECT_GT(table.versionOf(0, LightArray::Colors), before);
  EXPECT_EQ(table.get(h).intensity, lamp.intensity);
  // An update while excluded changes the light, not what the layouts see.
  table.update(h, brighter);
  EXPECT_EQ(table.packed(0).color, kDarkLight.color);
  table.includeAll();
  EXPECT_FALSE(table.excluded(0));
  EXPECT_EQ(table.packed(0).color, pack(brighter).color);
  // Assigning keeps an exclusion while the slot still holds a light.
  table.exclude(0, true);
  const std::vector<Light> same{lamp};
  table.assign(same);
  EXPECT_TRUE(table.excluded(0));
}

TEST(LightTable, TablesAreToldApartAndACopyIsAnotherTable) {
  const LightTable a, b;
  EXPECT_NE(a.id(), b.id());
  EXPECT_NE(a.id(), 0u);
  LightTable c = a;
  EXPECT_NE(c.id(), a.id());
  const std::uint64_t before = c.id();
  c = b;
  EXPECT_NE(c.id(), before);
  EXPECT_NE(c.id(), b.id());
}

TEST(LightTable, RecordSlotsAreCheckedLikeHandles) {
  LightTable table;
  table.add(Light::point({0, 0, 0}));
  EXPECT_EQ(errorOf([&] { table.claimRecord(0); }), "LightTable::claimRecord: slot 0 is not free");
  EXPECT_EQ(errorOf([&] { table.writeRecord(0, LightArray::Colors, glm::vec4(1)); }),
            "LightTable::writeRecord: slot 0 is not a record slot (claimRecord)");
  EXPECT_EQ(errorOf([&] { table.freeRecord(3); }), "LightTable::freeRecord: slot 3 is not a record slot (claimRecord)");
  table.claimRecord(1);
  EXPECT_TRUE(table.isRecord(1));
  EXPECT_FALSE(table.contains(LightHandle{1, 1})) << "a record slot has no handle";
  table.writeRecord(1, LightArray::Colors, glm::vec4(1, 0, 0, -1));
  EXPECT_EQ(table.packed(1).color, glm::vec4(1, 0, 0, -1));
  table.freeRecord(1);
  EXPECT_EQ(table.packed(1).color, kDarkLight.color);
}

}  // namespace
}  // namespace lightpack
