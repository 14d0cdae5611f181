// Every validation rule of docs/lighting-model.md#validation, each rejected with a message naming the field.
#include "lightpack/error.hpp"
#include "lightpack/light.hpp"
#include "lightpack/packing.hpp"
#include "lightpack/shading.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace lightpack {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// The one message validation gives for `light` (index 2), or "" when it is valid.
std::string messageFor(const Light& light) {
  const auto problems = validate(light);
  return problems.empty() ? "" : describe(2, problems.front());
}

struct Case {
  const char* name;
  Light light;
  const char* message;
};

void PrintTo(const Case& c, std::ostream* out) { *out << c.name; }

class LightRule : public testing::TestWithParam<Case> {};

TEST_P(LightRule, IsRejectedWithItsMessage) {
  EXPECT_EQ(messageFor(GetParam().light), GetParam().message);
  EXPECT_EQ(validate(GetParam().light).size(), 1u) << "exactly one rule should fire";
  try {
    pack(GetParam().light, 2);
    ADD_FAILURE() << "pack accepted an invalid light";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), GetParam().message);
  }
}

INSTANTIATE_TEST_SUITE_P(
    LightRules, LightRule,
    testing::Values(
        Case{"NaNPosition", Light::point({kNaN, 0, 0}), "light 2: position (nan, 0, 0) is not finite"},
        Case{"InfiniteDirection", Light::directional({0, -kInf, 0}),
             "light 2: direction (0, -inf, 0) is not finite"},
        Case{"ZeroDirection", Light::directional({0, 0, 0}), "light 2: direction has zero length"},
        Case{"ZeroSpotAxis", Light::spot({0, 1, 0}, {0, 0, 0}), "light 2: direction has zero length"},
        Case{"NegativeColor", Light::point({0, 0, 0}).withColor({1, -0.5f, 0}),
             "light 2: color (1, -0.5, 0) has a negative component"},
        Case{"NaNColor", Light::point({0, 0, 0}).withColor({kNaN, 0, 0}),
             "light 2: color (nan, 0, 0) is not finite"},
        Case{"NegativeIntensity", Light::point({0, 0, 0}).withIntensity(-1), "light 2: intensity -1 is negative"},
        Case{"InfiniteIntensity", Light::point({0, 0, 0}).withIntensity(kInf), "light 2: intensity inf is not finite"},
        Case{"OverflowingRadiance", Light::point({0, 0, 0}).withColor({1e30f, 0, 0}).withIntensity(1e30f),
             "light 2: intensity 1e+30 times color (1e+30, 0, 0) overflows a float"},
        Case{"RadianceAboveTheLimit", Light::point({0, 0, 0}).withColor({0, 2, 1}).withIntensity(1e10f),
             "light 2: intensity 1e+10 times color (0, 2, 1) is 2e+10, above the limit of 1e+10 (shading would "
             "overflow a float)"},
        Case{"NegativeAttenuation", Light::point({0, 0, 0}).withAttenuation(1, -0.1f, 0),
             "light 2: attenuation (1, -0.1, 0) has a negative term"},
        Case{"ZeroAttenuation", Light::point({0, 0, 0}).withAttenuation(0, 0, 0),
             "light 2: attenuation (0, 0, 0) divides by zero at every distance"},
        Case{"NaNAttenuation", Light::point({0, 0, 0}).withAttenuation(1, kNaN, 0),
             "light 2: attenuation (1, nan, 0) is not finite"},
        Case{"AttenuationOnDirectional", Light::directional({0, -1, 0}).withAttenuation(1, 0.1f, 0),
             "light 2: attenuation is set on a directional light (it has no distance)"},
        Case{"RangeOnDirectional", Light::directional({0, -1, 0}).withRange(5),
             "light 2: range is set on a directional light (it has no distance)"},
        Case{"NegativeRange", Light::point({0, 0, 0}).withAttenuation(1, 0, 1).withRange(-2),
             "light 2: range -2 must be greater than 0"},
        Case{"ZeroRange", Light::point({0, 0, 0}).withAttenuation(1, 0, 1).withRange(0),
             "light 2: range 0 must be greater than 0"},
        Case{"RangeInsideTheClamp", Light::point({0, 0, 0}).withAttenuation(0.5f, 0, 0.5f).withRange(1),
             "light 2: range 1 ends the light where its attenuation is still 1 (the clamp); the range "
             "must lie beyond it"},
        Case{"OuterAngleZero", Light::spot({0, 1, 0}, {0, -1, 0}).withOuterAngle(0),
             "light 2: outerAngle 0° is outside (0°, 90°]"},
        Case{"OuterAngleTooWide", Light::spot({0, 1, 0}, {0, -1, 0}).withOuterAngle(91),
             "light 2: outerAngle 91° is outside (0°, 90°]"},
        Case{"OuterAngleNaN", Light::spot({0, 1, 0}, {0, -1, 0}).withOuterAngle(kNaN),
             "light 2: outerAngle nan is not finite"},
        Case{"InnerAngleLarger", Light::spot({0, 1, 0}, {0, -1, 0}).withOuterAngle(30).withInnerAngle(35),
             "light 2: innerAngle 35° is larger than outerAngle 30°"},
        Case{"InnerAngleNegative", Light::spot({0, 1, 0}, {0, -1, 0}).withInnerAngle(-1),
             "light 2: innerAngle -1° is negative"}),
    [](const testing::TestParamInfo<Case>& param) { return param.param.name; });

TEST(LightRule, ValidLightsPass) {
  EXPECT_TRUE(validate(Light::directional({-0.3f, -1, -0.2f})).empty());
  EXPECT_TRUE(validate(Light::point({2, 1, 0}).withAttenuation(1, 0.09f, 0.032f)).empty());
  EXPECT_TRUE(validate(Light::spot({0, 4, 0}, {0, -1, 0}).withOuterAngle(90).withInnerAngle(0)).empty());
  EXPECT_TRUE(validate(Light::point({0, 0, 0}).withAttenuation(1, 0, 1).withRange(12)).empty());
  EXPECT_TRUE(validate(Light::point({0, 0, 0}).withIntensity(0)).empty());  // off is allowed
}

TEST(LightRule, AllProblemsAreReported) {
  const Light bad = Light::spot({0, 1, 0}, {0, 0, 0}).withColor({-1, 0, 0}).withOuterAngle(120);
  const auto problems = validate(bad);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0].field, "direction");
  EXPECT_EQ(problems[1].field, "color");
  EXPECT_EQ(problems[2].field, "outerAngle");
}

TEST(MaterialRule, NegativeColorsAndShininess) {
  EXPECT_TRUE(validate(Material{}).empty());
  auto only = [](const Material& m) {
    const auto p = validate(m);
    return p.size() == 1 ? p[0].field + " " + p[0].detail : "(" + std::to_string(p.size()) + " problems)";
  };
  EXPECT_EQ(only(blinnPhong({-0.1f, 0, 0}, {0, 0, 0}, 32)), "baseColor (-0.1, 0, 0) has a negative component");
  EXPECT_EQ(only(blinnPhong({1, 1, 1}, {0, -2, 0}, 32)), "specular (0, -2, 0) has a negative component");
  EXPECT_EQ(only(blinnPhong({1, 1, 1}, {0, 0, 0}, 0)),
            "shininess 0 must be greater than 0 (pow(0, 0) is undefined)");
  EXPECT_EQ(only(blinnPhong({1, 1, 1}, {0, 0, 0}, -4)),
            "shininess -4 must be greater than 0 (pow(0, 0) is undefined)");
  EXPECT_EQ(only(blinnPhong({1, 1, 1}, {0, 0, 0}, kNaN)), "shininess nan is not finite");
}

}  // namespace
}  // namespace lightpack
