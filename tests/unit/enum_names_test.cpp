// Each enum's name table: written names unique and in the enum's order (the viewer's combos
// index them by value), every name read back as its value, aliases read but never written.
#include "lightpack/enum_names.hpp"
#include "lightpack/light.hpp"
#include "lightpack/material.hpp"
#include "lightpack/scene.hpp"
#include "lightpack/tone_mapping.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace lightpack {
namespace {

template <class Enum>
void checkTable(int valueCount) {
  std::set<std::string> names;
  int written = 0;
  for (const EnumName<Enum>& row : namesOf(Enum{})) {
    EXPECT_TRUE(names.insert(row.name).second) << "named twice: " << row.name;
    EXPECT_EQ(enumNamed<Enum>(row.name), row.value) << row.name;
    if (row.alias) {
      EXPECT_STRNE(nameOf(row.value), row.name) << "an alias is never written";
      continue;
    }
    EXPECT_EQ(static_cast<int>(row.value), written) << row.name << " is out of the enum's order";
    EXPECT_STREQ(nameOf(row.value), row.name);
    ++written;
  }
  EXPECT_EQ(written, valueCount);
  EXPECT_EQ(enumNamed<Enum>("no-such-name"), std::nullopt);
}

TEST(EnumNames, EveryTableNamesEachValueOnceInOrder) {
  checkTable<LightType>(3);
  checkTable<LightFalloff>(2);
  checkTable<ShadingModel>(3);
  checkTable<AlphaMode>(3);
  checkTable<TextureWrap>(3);
  checkTable<TextureFilter>(6);
  checkTable<ToneMapper>(3);
  checkTable<Camera::Type>(2);
}

TEST(EnumNames, TheNamesScenesAndMessagesUse) {
  EXPECT_STREQ(toString(LightType::Spot), "spot");
  EXPECT_STREQ(toString(LightFalloff::ConstantLinearQuadratic), "constant-linear-quadratic");
  EXPECT_EQ(enumNamed<LightFalloff>("lecture"), LightFalloff::ConstantLinearQuadratic);
  EXPECT_STREQ(toString(TextureWrap::ClampToEdge), "clamp-to-edge");  // glTF's CLAMP_TO_EDGE, in scene-file case
  EXPECT_EQ(quotedEnumNames<AlphaMode>(), "\"opaque\", \"mask\" or \"blend\"");
  EXPECT_EQ(quotedEnumNames<LightFalloff>(), "\"constant-linear-quadratic\" or \"gltf\"");
  EXPECT_EQ(enumNames<LightFalloff>(true).size(), 3u);
}

}  // namespace
}  // namespace lightpack
