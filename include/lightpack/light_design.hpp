// Design by distance: a light's terms from what it should do where, the inverse of the
// explorers' curves (docs/lighting-model.md#design-by-distance).
//
// Attenuation. The lecture's f(d) = min(1, 1 / g(d)), g(d) = A0 + A1 d + A2 d², with every term
// ≥ 0, so g grows with d. "Full until d1" is g(d1) = 1: the clamp holds up to d1 and no further.
// "Half at d2" is g(d2) = 2. Two linear conditions on three terms leave a line of solutions;
// along it, writing s = A1,
//     A2(s) = (t2 − 1 − s (d2 − d1)) / (d2² − d1²),   A0(s) = 1 − s d1 − A2(s) d1²,
// and every term is ≥ 0 for s in [0, s_max]. A solution exists only if d2 ≥ √2 · d1: the
// steepest falloff with terms ≥ 0 is A2 alone (f = (d1 / d)²). One more condition picks the
// point on the line: either one term fixed (A1 = 0 unless you say otherwise), or "f = 1/256 at
// d3" (A1 = 0 there is the soonest d3 can be, A1 = s_max the latest). With d3 the light's range
// is d3 as well, and the half point is solved for the range's rebase f' = (f − fr) / (1 − fr),
// fr = f(d3): g(d2) = 2 / (1 + fr), so f' is exactly 1/2 at d2 and 0 at d3.
//
// Spotlights. spotF = t = clamp((cos θ − cos outer) / (cos inner − cos outer), 0, 1) is linear in
// the cosine, so "half at Y°, dark beyond Z°" gives outer = Z and cos inner = cos Z + (cos Y −
// cos Z) / t½, t½ = 1/2 (cos inner = 2 cos Y − cos Z); glTF's falloff squares t, t½ = 1/√2.
// No inner angle exists when that cosine exceeds 1 (Y too close to the axis for Z).
#pragma once

#include "lightpack/light.hpp"

#include <optional>

namespace lightpack {

enum class AttenuationTerm { Constant, Linear, Quadratic };

/// What a positional light should do with distance (world units).
struct AttenuationGoal {
  float fullUntil = 0;  ///< d1 ≥ 0: f = 1 (the clamp) up to here, and below 1 beyond
  float halfAt = 1;     ///< d2 > d1: f = 1/2 here
  /// d3 > d2: f = `darkFraction` here, and the light's range is d3 (it reaches 0 there).
  /// Unset: `fixedTerm` = `fixedValue` picks the solution, and the light has no range.
  std::optional<float> darkBy{};
  float darkFraction = 1.0f / 256;  ///< in (0, 1/2): what "dark" means at d3
  AttenuationTerm fixedTerm = AttenuationTerm::Linear;
  float fixedValue = 0;  ///< ≥ 0
  friend bool operator==(const AttenuationGoal&, const AttenuationGoal&) = default;
};

struct AttenuationDesign {
  Attenuation attenuation;
  std::optional<float> range;  ///< d3, when the goal has one
};

/// The terms (and range) that meet `goal` exactly. Throws lightpack::Error naming the condition
/// that no terms ≥ 0 can meet and the values that can (e.g. the interval d3 must lie in).
AttenuationDesign designAttenuation(const AttenuationGoal& goal);

/// What a spotlight's cone should do, in degrees from its axis.
struct SpotGoal {
  float halfAt = 20;      ///< Y < Z: spotF = 1/2 here (and far enough from the axis: see designSpotAngles)
  float darkBeyond = 30;  ///< Z in (0, 90]: the outer angle
  LightFalloff falloff = LightFalloff::ConstantLinearQuadratic;  ///< glTF squares the ramp
  friend bool operator==(const SpotGoal&, const SpotGoal&) = default;
};

struct SpotAngles {
  float innerAngle;  ///< degrees
  float outerAngle;  ///< degrees
};

/// The angles that meet `goal`. Throws lightpack::Error when no inner angle does (naming the
/// widest half angle the outer one allows).
SpotAngles designSpotAngles(const SpotGoal& goal);

}  // namespace lightpack
