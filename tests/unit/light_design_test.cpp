// Design by distance (light_design.hpp): the terms solved by hand in the comments, then checked
// through the packer and the CPU reference's distanceFactor / spotFactor, which know nothing of
// the solver.
#include "lightpack/error.hpp"
#include "lightpack/light_design.hpp"
#include "lightpack/packing.hpp"
#include "lightpack/shading.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace lightpack {
namespace {

// What the light the design makes does at `d`, through the shading path.
float factorAt(const AttenuationDesign& design, float d) {
  Light light = Light::point({0, 0, 0});
  light.attenuation = design.attenuation;
  light.range = design.range;
  return distanceFactor(pack(light), d);
}

std::string messageOf(const AttenuationGoal& goal) {
  try {
    designAttenuation(goal);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(AttenuationDesign, FullUntilOneHalfAtTwo) {
  // A1 = 0: A0 + A2 = 1, A0 + 4 A2 = 2 -> A2 = 1/3, A0 = 2/3.
  const AttenuationDesign design = designAttenuation({.fullUntil = 1, .halfAt = 2});
  EXPECT_FLOAT_EQ(design.attenuation.constant, 2.0f / 3);
  EXPECT_FLOAT_EQ(design.attenuation.linear, 0);
  EXPECT_FLOAT_EQ(design.attenuation.quadratic, 1.0f / 3);
  EXPECT_FALSE(design.range);
  EXPECT_FLOAT_EQ(factorAt(design, 0.5f), 1);  // g = 2/3 + 1/12 = 3/4: clamped
  EXPECT_NEAR(factorAt(design, 1), 1, 1e-6);
  EXPECT_LT(factorAt(design, 1.01f), 1);  // the clamp ends at d1, not later
  EXPECT_NEAR(factorAt(design, 2), 0.5f, 1e-6);
}

TEST(AttenuationDesign, FullOnlyAtTheLight) {
  // d1 = 0 forces A0 = 1; A1 = 0 leaves 100 A2 = 1.
  const Attenuation a = designAttenuation({.fullUntil = 0, .halfAt = 10}).attenuation;
  EXPECT_FLOAT_EQ(a.constant, 1);
  EXPECT_FLOAT_EQ(a.quadratic, 0.01f);
}

TEST(AttenuationDesign, AnotherTermFixed) {
  // d1 = 1, d2 = 3, A2 = 0: A0 + A1 = 1, A0 + 3 A1 = 2 -> A1 = 1/2, A0 = 1/2.
  const Attenuation a = designAttenuation({.fullUntil = 1, .halfAt = 3, .fixedTerm = AttenuationTerm::Quadratic}).attenuation;
  EXPECT_FLOAT_EQ(a.constant, 0.5f);
  EXPECT_FLOAT_EQ(a.linear, 0.5f);
  EXPECT_FLOAT_EQ(a.quadratic, 0);
  // A1 = 1/4: A2 = (2 - 1 - 2/4) / 8 = 1/16, A0 = 1 - 1/4 - 1/16 = 11/16.
  const Attenuation b = designAttenuation({.fullUntil = 1, .halfAt = 3, .fixedValue = 0.25f}).attenuation;
  EXPECT_FLOAT_EQ(b.constant, 11.0f / 16);
  EXPECT_FLOAT_EQ(b.quadratic, 1.0f / 16);
  // A0 = 0 would need A1 = 7/6, A2 = -1/6: A0 lies in [1/2 (A2 = 0), 7/8 (A1 = 0)].
  const std::string message = messageOf({.fullUntil = 1, .halfAt = 3, .fixedTerm = AttenuationTerm::Constant});
  EXPECT_NE(message.find("A0 = 0 cannot meet full until 1 and half at 3"), std::string::npos) << message;
  EXPECT_NE(message.find("between 0.5 and 0.875"), std::string::npos) << message;
}

TEST(AttenuationDesign, WhereA0IsTheBoundOnA1) {
  // d1 = 1, d2 = 1.8 (< 2 d1): A0 reaches 0 before A2 does. A0 = 0: A1 + A2 = 1, 1.8 A1 + 3.24 A2 = 2
  // -> A2 = 0.2 / 1.44 = 5/36, A1 = 31/36; so A1 lies in [0, 31/36], not [0, 1/0.8] (where A2 = 0).
  const Attenuation a = designAttenuation({.fullUntil = 1, .halfAt = 1.8f, .fixedTerm = AttenuationTerm::Constant}).attenuation;
  EXPECT_FLOAT_EQ(a.linear, 31.0f / 36);
  EXPECT_FLOAT_EQ(a.quadratic, 5.0f / 36);
  const std::string message = messageOf({.fullUntil = 1, .halfAt = 1.8f, .fixedValue = 1});
  EXPECT_NE(message.find("A1 lies between 0 and 0.8611"), std::string::npos) << message;
}

TEST(AttenuationDesign, HalfTooSoonAfterFull) {
  // Even A2 alone halves the light only at sqrt(2) d1 = 2.828 for d1 = 2.
  const std::string message = messageOf({.fullUntil = 2, .halfAt = 2.5f});
  EXPECT_NE(message.find("half at 2.5 comes too soon after full until 2"), std::string::npos) << message;
  EXPECT_NE(message.find("2.82843"), std::string::npos) << message;
  // At exactly sqrt(2) d1 the pure quadratic is the one solution.
  const Attenuation edge = designAttenuation({.fullUntil = 1, .halfAt = std::sqrt(2.0f)}).attenuation;
  EXPECT_NEAR(edge.constant, 0, 1e-6);
  EXPECT_NEAR(edge.quadratic, 1, 1e-6);
}

TEST(AttenuationDesign, DarkByPicksTheSolutionAndTheRange) {
  // d1 = 0, d2 = 1, d3 = 30, dark = 1/256, range 30, so fr = 1/256 and g(1) = 2 / (1 + 1/256) = 512/257.
  // A0 = 1; A1 + A2 = 255/257; 30 A1 + 900 A2 = 255 -> A1 = 255·643 / (257·870), A2 = 255/257 - A1.
  const AttenuationDesign design = designAttenuation({.fullUntil = 0, .halfAt = 1, .darkBy = 30});
  const double a1 = 255.0 * 643 / (257.0 * 870);
  EXPECT_FLOAT_EQ(design.attenuation.constant, 1);
  EXPECT_FLOAT_EQ(design.attenuation.linear, float(a1));
  EXPECT_FLOAT_EQ(design.attenuation.quadratic, float(255.0 / 257 - a1));
  ASSERT_TRUE(design.range);
  EXPECT_FLOAT_EQ(*design.range, 30);
  // The rebased factor the shader applies: 1/2 at d2, 0 at d3.
  EXPECT_NEAR(factorAt(design, 1), 0.5f, 1e-6);
  EXPECT_NEAR(factorAt(design, 30), 0, 1e-6);
  EXPECT_GT(factorAt(design, 29), 0);
}

TEST(AttenuationDesign, DarkByOutsideWhatTermsCanDo) {
  // d1 = 0, d2 = 1: A1 = 0 gives 1 + (255/257) d² = 256 at d = sqrt(257) = 16.03 (the soonest);
  // A2 = 0 gives 1 + (255/257) d = 256 at d = 257 (the latest).
  for (float d3 : {10.0f, 300.0f}) {
    const std::string message = messageOf({.fullUntil = 0, .halfAt = 1, .darkBy = d3});
    EXPECT_NE(message.find("between 16.03 (A1 = 0) and 257"), std::string::npos) << message;
  }
}

TEST(AttenuationDesign, BadOrder) {
  EXPECT_NE(messageOf({.fullUntil = 3, .halfAt = 2}).find("half at 2 must lie beyond full until 3"), std::string::npos);
  EXPECT_NE(messageOf({.fullUntil = -1, .halfAt = 2}).find("full until -1 must be at least 0"), std::string::npos);
  EXPECT_NE(messageOf({.fullUntil = 1, .halfAt = 2, .darkBy = 2}).find("dark by 2 must lie beyond half at 2"), std::string::npos);
  EXPECT_NE(messageOf({.fullUntil = 1, .halfAt = NAN}).find("finite"), std::string::npos);
}

// spotF through the packer at `degrees` from the axis.
float spotAt(const SpotAngles& angles, float degrees, LightFalloff falloff) {
  const Light light = Light::spot({0, 0, 0}, {0, -1, 0}).withOuterAngle(angles.outerAngle).withInnerAngle(angles.innerAngle);
  const float a = glm::radians(degrees);
  const glm::vec3 toLight{-std::sin(a), std::cos(a), 0};  // L: from the surface back to the light
  return spotFactor(pack(light, 0, falloff), toLight, falloff);
}

TEST(SpotDesign, HalfAtTwentyFiveDarkBeyondThirty) {
  // cos inner = 2 cos 25° - cos 30° = 0.9465902 -> 18.8105°; glTF: cos 30° + sqrt 2 (cos 25° - cos 30°) -> 22.6323°.
  const SpotAngles lecture = designSpotAngles({.halfAt = 25, .darkBeyond = 30});
  EXPECT_NEAR(lecture.innerAngle, 18.8105f, 1e-3);
  EXPECT_FLOAT_EQ(lecture.outerAngle, 30);
  EXPECT_NEAR(spotAt(lecture, 25, LightFalloff::ConstantLinearQuadratic), 0.5f, 1e-4);
  const SpotAngles gltf = designSpotAngles({.halfAt = 25, .darkBeyond = 30, .falloff = LightFalloff::Gltf});
  EXPECT_NEAR(gltf.innerAngle, 22.6323f, 1e-3);
  EXPECT_NEAR(spotAt(gltf, 25, LightFalloff::Gltf), 0.5f, 1e-4);
}

TEST(SpotDesign, HalfTooCloseToTheAxis) {
  // 2 cos 20° - cos 30° = 1.0134 > 1. The closest: cos = cos 30° + (1 - cos 30°) / 2 -> 21.09°.
  try {
    designSpotAngles({.halfAt = 20, .darkBeyond = 30});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("half at 20° is too close to the axis for dark beyond 30°"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("21.09°"), std::string::npos) << e.what();
  }
  EXPECT_THROW(designSpotAngles({.halfAt = 30, .darkBeyond = 30}), Error);
  EXPECT_THROW(designSpotAngles({.halfAt = 10, .darkBeyond = 95}), Error);
}

}  // namespace
}  // namespace lightpack
