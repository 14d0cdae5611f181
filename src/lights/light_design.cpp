#include "lightpack/light_design.hpp"

#include "lightpack/error.hpp"

#include <fmt/format.h>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace lightpack {

namespace {

// g(d) = A0 + A1 d + A2 d², in double: the solutions are differences of near-equal terms.
struct Terms {
  double a0, a1, a2;
  double at(double d) const { return a0 + d * (a1 + d * a2); }
  double term(AttenuationTerm which) const {
    return which == AttenuationTerm::Constant ? a0 : which == AttenuationTerm::Linear ? a1 : a2;
  }
};

// Every solution of g(d1) = 1, g(d2) = t2, by its linear term s (light_design.hpp).
struct SolutionLine {
  double d1, d2, t2;
  Terms at(double s) const {
    const double a2 = (t2 - 1 - s * (d2 - d1)) / (d2 * d2 - d1 * d1);
    return {1 - s * d1 - a2 * d1 * d1, s, a2};
  }
  // The largest A1 with A2 ≥ 0 (the first bound) and A0 ≥ 0 (the second, when d1 > 0).
  double maxLinear() const {
    const double keepsQuadratic = (t2 - 1) / (d2 - d1);
    if (d1 == 0) return keepsQuadratic;
    return std::min(keepsQuadratic, (d2 * d2 - t2 * d1 * d1) / (d1 * d2 * (d2 - d1)));
  }
};

// Where g(d) = target ≥ g(0): the positive root of A2 d² + A1 d + (A0 − target), written
// 2c / (b + √(b² + 4ac)) so that A2 → 0 leaves (target − A0) / A1 rather than 0 / 0.
double distanceWhere(const Terms& g, double target) {
  const double c = target - g.a0;
  return 2 * c / (g.a1 + std::sqrt(g.a1 * g.a1 + 4 * g.a2 * c));
}

const char* nameOf(AttenuationTerm term) {
  return term == AttenuationTerm::Constant ? "A0" : term == AttenuationTerm::Linear ? "A1" : "A2";
}

void requireOrdered(const AttenuationGoal& goal) {
  const auto fail = [](const std::string& why) { throw Error("attenuation design: " + why); };
  const float d1 = goal.fullUntil, d2 = goal.halfAt;
  if (!std::isfinite(d1) || !std::isfinite(d2) || (goal.darkBy && !std::isfinite(*goal.darkBy))) fail("every distance must be finite");
  if (d1 < 0) fail(fmt::format("full until {:g} must be at least 0", d1));
  if (!(d2 > d1)) fail(fmt::format("half at {:g} must lie beyond full until {:g}", d2, d1));
  if (goal.darkBy && !(*goal.darkBy > d2)) fail(fmt::format("dark by {:g} must lie beyond half at {:g}", *goal.darkBy, d2));
  if (!(goal.darkFraction > 0 && goal.darkFraction < 0.5f)) fail(fmt::format("the dark fraction {:g} must lie in (0, 1/2)", goal.darkFraction));
  if (!(goal.fixedValue >= 0) || !std::isfinite(goal.fixedValue)) fail(fmt::format("{} = {:g} must be finite and at least 0", nameOf(goal.fixedTerm), goal.fixedValue));
}

// s with g_s(d3) = 1 / darkFraction. Along the line g_s(d) = g_0(d) − s (d − d1)(d − d2) / (d1 + d2)
// (both conditions hold at d1 and d2 for every s), so past d2 a larger A1 falls off more slowly.
double linearForDarkBy(const SolutionLine& line, const AttenuationGoal& goal, double sMax) {
  const double d3 = *goal.darkBy, target = 1.0 / goal.darkFraction;
  const double s = (line.at(0).at(d3) - target) * (line.d1 + line.d2) / ((d3 - line.d1) * (d3 - line.d2));
  const double tolerance = 1e-9 * std::max(sMax, 1.0);  // rounding, also where the line is one point (sMax = 0)
  if (s < -tolerance || s > sMax + tolerance) {
    throw Error(fmt::format("attenuation design: dark (1/{:g}) by {:g} cannot follow full until {:g} and half at {:g} with terms ≥ 0: "
                            "for those, f reaches 1/{:g} between {:.4g} (A1 = 0) and {:.4g} (A1 = {:.4g}, the most that keeps A0 and A2 ≥ 0)",
                            target, d3, line.d1, line.d2, target, distanceWhere(line.at(0), target),
                            distanceWhere(line.at(sMax), target), sMax));
  }
  return std::clamp(s, 0.0, sMax);
}

// s with the goal's fixed term at its value (each term is linear in s).
double linearForFixedTerm(const SolutionLine& line, const AttenuationGoal& goal, double sMax) {
  const AttenuationTerm term = goal.fixedTerm;
  const double atZero = line.at(0).term(term), slope = line.at(1).term(term) - atZero;
  const double lo = std::min(atZero, line.at(sMax).term(term)), hi = std::max(atZero, line.at(sMax).term(term));
  const double s = slope == 0 ? 0 : (goal.fixedValue - atZero) / slope;
  const double tolerance = 1e-9 * std::max(1.0, hi);
  if (goal.fixedValue < lo - tolerance || goal.fixedValue > hi + tolerance) {
    throw Error(fmt::format("attenuation design: {} = {:g} cannot meet full until {:g} and half at {:g} with terms ≥ 0: "
                            "{} lies between {:.4g} and {:.4g} there",
                            nameOf(term), goal.fixedValue, line.d1, line.d2, nameOf(term), lo, hi));
  }
  return std::clamp(s, 0.0, sMax);
}

}  // namespace

AttenuationDesign designAttenuation(const AttenuationGoal& goal) {
  requireOrdered(goal);
  // With a range at d3 the rebase f' = (f − fr) / (1 − fr) is 1/2 where f = (1 + fr) / 2.
  const double fr = goal.darkBy ? goal.darkFraction : 0.0;
  const SolutionLine line{goal.fullUntil, goal.halfAt, 2 / (1 + fr)};
  // (a float's rounding of √2 · d1 still counts as √2 · d1)
  if (line.d2 * line.d2 < line.t2 * line.d1 * line.d1 * (1 - 1e-6)) {
    throw Error(fmt::format("attenuation design: half at {:g} comes too soon after full until {:g}: the steepest falloff "
                            "with terms ≥ 0 (A2 alone, f = (d1 / d)²) halves the light at {:.6g} at the earliest",
                            line.d2, line.d1, std::sqrt(line.t2) * line.d1));
  }
  const double sMax = std::max(line.maxLinear(), 0.0);
  const double s = goal.darkBy ? linearForDarkBy(line, goal, sMax) : linearForFixedTerm(line, goal, sMax);
  const Terms terms = line.at(s);
  // Rounding may leave a term a hair below 0 at an end of the line.
  const auto nonNegative = [](double v) { return static_cast<float>(std::max(v, 0.0)); };
  AttenuationDesign design{{nonNegative(terms.a0), nonNegative(terms.a1), nonNegative(terms.a2)}, goal.darkBy};
  if (!goal.darkBy) {  // the fixed term as given, not as it came back from the line
    Attenuation& a = design.attenuation;
    (goal.fixedTerm == AttenuationTerm::Constant ? a.constant : goal.fixedTerm == AttenuationTerm::Linear ? a.linear : a.quadratic) = goal.fixedValue;
  }
  return design;
}

SpotAngles designSpotAngles(const SpotGoal& goal) {
  const auto fail = [](const std::string& why) { throw Error("spot design: " + why); };
  const float y = goal.halfAt, z = goal.darkBeyond;
  if (!std::isfinite(y) || !std::isfinite(z)) fail("both angles must be finite");
  if (!(z > 0 && z <= 90)) fail(fmt::format("dark beyond {:g}° must lie in (0°, 90°]", z));
  if (!(y >= 0 && y < z)) fail(fmt::format("half at {:g}° must lie in [0°, {:g}°)", y, z));
  // spotF = t (the lecture) or t² (glTF) is 1/2 where t = tHalf.
  const double tHalf = goal.falloff == LightFalloff::Gltf ? 1 / std::sqrt(2.0) : 0.5;
  const double cosZ = std::cos(glm::radians(double(z))), cosY = std::cos(glm::radians(double(y)));
  const double cosInner = cosZ + (cosY - cosZ) / tHalf;
  if (cosInner > 1 + 1e-12) {
    const double closest = glm::degrees(std::acos(cosZ + tHalf * (1 - cosZ)));
    fail(fmt::format("half at {:g}° is too close to the axis for dark beyond {:g}°: even a fade that starts at the "
                     "axis (innerAngle 0°) stays above half until {:.4g}°",
                     y, z, closest));
  }
  return {static_cast<float>(glm::degrees(std::acos(std::min(cosInner, 1.0)))), z};
}

}  // namespace lightpack
