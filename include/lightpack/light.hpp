// Light value types: directional, point and spot lights, and their validation.
//
// Conventions (docs/lighting-model.md, docs/scene-format.md):
//  - `direction` is always the direction in which the light travels (sun rays, spot axis).
//    The packer stores its negation for directional lights (the direction *to* the light).
//  - Angles are half-angles in degrees, measured from the spot axis. Inside `innerAngle` a spot
//    is fully lit, outside `outerAngle` it is dark, and between the two it fades linearly in
//    cosine: spotF = clamp((dot(-L, axis) - cos(outer)) / (cos(inner) - cos(outer)), 0, 1).
//    `innerAngle` unset means innerAngle == outerAngle: a hard edge, the lecture's first spotlight.
//  - Attenuation (positional lights only), with d the distance to the light:
//        f = min(1, 1 / (d * (d * A2 + A1) + A0))        Horner's rule; f is *at most* 1
//    and, with a finite `range` R, rebased so that it reaches exactly 0 at R:
//        fr = f(R),  f' = max(0, (f - fr) / (1 - fr))     (fr must be below 1)
//  - `color` is linear RGB; the shader receives color * intensity, which may exceed 1.
//  - A scene (and a LightManager) may use the glTF falloff instead of the lecture's, for every
//    positional light (LightFalloff::Gltf, KHR_lights_punctual's reference code):
//        f = 1 / max(d², 1e-4), times clamp(1 - (d / R)⁴, 0, 1) with a range R (no clamp at 1),
//        and the spot factor squared: spotF = t², t = the lecture's clamp above.
//    Attenuation terms do not apply there; any range > 0 is valid.
#pragma once

#include "lightpack/enum_names.hpp"

#include <glm/vec3.hpp>

#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace lightpack {

enum class LightType {
  Directional,  ///< infinitely far away (the sun): packed with w = 0, never attenuated
  Point,        ///< positional, shines in all directions
  Spot,         ///< positional, shines into a cone around `direction`
};

inline constexpr EnumName<LightType> kLightTypeNames[] = {
    {LightType::Directional, "directional"}, {LightType::Point, "point"}, {LightType::Spot, "spot"}};
constexpr std::span<const EnumName<LightType>> namesOf(LightType) { return kLightTypeNames; }
/// Name used in messages and scene files: "directional", "point", "spot".
inline const char* toString(LightType type) { return nameOf(type); }

/// How positional lights fall off with distance (docs/lighting-model.md).
enum class LightFalloff {
  /// The lecture's (and OpenGL's fixed-function lights'): f = min(1, 1 / (A2 d² + A1 d + A0)),
  /// rebased to 0 at a range; spotF linear in cosine.
  ConstantLinearQuadratic,
  Gltf,  ///< KHR_lights_punctual: f = 1 / max(d², 1e-4) × the range window; spotF squared
  Lecture [[deprecated("renamed LightFalloff::ConstantLinearQuadratic")]] = ConstantLinearQuadratic,
};

inline constexpr EnumName<LightFalloff> kLightFalloffNames[] = {
    {LightFalloff::ConstantLinearQuadratic, "constant-linear-quadratic"},
    {LightFalloff::Gltf, "gltf"},
    {LightFalloff::ConstantLinearQuadratic, "lecture", true}};  // its name until 2026-12
constexpr std::span<const EnumName<LightFalloff>> namesOf(LightFalloff) { return kLightFalloffNames; }
/// "constant-linear-quadratic" or "gltf", as scene files write it ("lecture" is read as the first).
inline const char* toString(LightFalloff falloff) { return nameOf(falloff); }

/// The three terms of f = 1 / (A2 d² + A1 d + A0). Default: no falloff.
struct Attenuation {
  float constant = 1;   ///< A0, ≥ 0
  float linear = 0;     ///< A1, ≥ 0, per world unit
  float quadratic = 0;  ///< A2, ≥ 0, per world unit²
  friend bool operator==(const Attenuation&, const Attenuation&) = default;
};

/// How one light's shadow map is made and read (docs/shadows.md). The defaults suit most scenes;
/// the two biases are in texels of the map, so they follow its resolution and the light's reach.
struct ShadowSettings {
  /// Texels on a side of the map (of each of a point light's six faces, of each cascade), in
  /// [kMinShadowResolution, kMaxShadowResolution].
  int resolution = 1024;
  /// The lookup moves this many texels off the surface, along its normal (normal offset).
  float normalOffset = 1.5f;
  /// ... and this many texels × tan(angle between the normal and the light) towards the light
  /// (slope-scaled bias).
  float bias = 2.5f;
  friend bool operator==(const ShadowSettings&, const ShadowSettings&) = default;
};

inline constexpr int kMinShadowResolution = 16;
inline constexpr int kMaxShadowResolution = 8192;
/// The largest either bias may be, in texels: beyond it a shadow detaches from what casts it.
inline constexpr float kMaxShadowBias = 64;

/// One light. A plain value: copy it, compare it, print it. Build one with the named
/// constructors and the chainable `with*` setters:
///
///     auto spot = Light::spot({0, 4, 0}, {0, -1, 0}).withOuterAngle(30).withInnerAngle(24);
struct Light {
  LightType type = LightType::Point;
  /// World position. Ignored by directional lights.
  glm::vec3 position{0, 0, 0};
  /// Direction the light travels (need not be unit length, must not be zero).
  /// Used by directional and spot lights; ignored by point lights.
  glm::vec3 direction{0, -1, 0};
  /// Linear RGB, each component ≥ 0. Default white.
  glm::vec3 color{1, 1, 1};
  /// Scales `color`; ≥ 0. Default 1.
  float intensity = 1;
  /// Positional lights only; a directional light must keep the default (1, 0, 0).
  Attenuation attenuation{};
  /// Positional lights only: distance (world units, > 0) at which the light reaches exactly 0.
  /// Unset: the lecture's attenuation, unchanged.
  std::optional<float> range{};
  /// Spot lights only: half-angle of the cone in degrees, in (0, 90]. Default 45.
  float outerAngle = 45;
  /// Spot lights only: half-angle in degrees where the fade begins, in [0, outerAngle].
  /// Unset: equal to `outerAngle` (a hard edge).
  std::optional<float> innerAngle{};
  /// Set: the light casts shadows (docs/shadows.md), made with these settings. Unset: none.
  std::optional<ShadowSettings> shadow{};
  /// What the file calls the light ("name" in scene files and glTF), kept through convert; ""
  /// for none. Not shading: the GPU never sees it.
  std::string name{};

  static Light directional(glm::vec3 direction);
  static Light point(glm::vec3 position);
  static Light spot(glm::vec3 position, glm::vec3 direction);

  Light& withColor(glm::vec3 c) { color = c; return *this; }
  Light& withIntensity(float i) { intensity = i; return *this; }
  Light& withAttenuation(float a0, float a1, float a2) { attenuation = {a0, a1, a2}; return *this; }
  Light& withRange(float r) { range = r; return *this; }
  Light& withOuterAngle(float degrees) { outerAngle = degrees; return *this; }
  Light& withInnerAngle(float degrees) { innerAngle = degrees; return *this; }
  Light& withShadow(ShadowSettings settings = {}) { shadow = settings; return *this; }
  Light& withName(std::string n) { name = std::move(n); return *this; }

  /// innerAngle, or outerAngle when it is unset.
  float effectiveInnerAngle() const { return innerAngle.value_or(outerAngle); }
  bool isPositional() const { return type != LightType::Directional; }

  friend bool operator==(const Light&, const Light&) = default;
};

std::ostream& operator<<(std::ostream& out, const Light& light);

/// One broken rule. `field` is the name of the field ("innerAngle", "attenuation", ...);
/// `detail` completes the sentence "<field> <detail>", e.g. "35° is larger than outerAngle 30°".
struct Problem {
  std::string field;
  std::string detail;
  friend bool operator==(const Problem&, const Problem&) = default;
};

/// The brightest colour × intensity component a light may have. Above it the PBR model's
/// highlight at a vanishing roughness (GGX peak 1 / (π α²) with α ≥ 1e-4, times the glTF
/// falloff's 1 / 1e-4 close to the light) overflows a float (found by fuzz/run.sh with 1.3e25).
/// A sun is about 1e5 lux, a stadium floodlight about 1e6 cd.
inline constexpr float kMaxRadiance = 1e10f;

/// Every rule of docs/lighting-model.md#validation that `light` breaks under `falloff`; empty
/// when it is valid.
std::vector<Problem> validate(const Light& light, LightFalloff falloff = LightFalloff::ConstantLinearQuadratic);

/// What is valid but probably not meant, for warnings (errors under `validate --strict`): a
/// colour above 1 (written 0-255?), spot angles below 2° (written in radians?). Field names are
/// the Light's ("color", "outerAngle", "innerAngle").
std::vector<Problem> likelyMistakes(const Light& light);

/// "light 2: innerAngle 35° is larger than outerAngle 30°" — the form the API reports.
std::string describe(int lightIndex, const Problem& problem);

/// Throws lightpack::Error naming the light and the first broken rule; does nothing if valid.
void requireValid(const Light& light, int lightIndex, LightFalloff falloff = LightFalloff::ConstantLinearQuadratic);

/// The unranged attenuation f(d) = min(1, 1 / (d (d A2 + A1) + A0)) (docs/lighting-model.md).
/// The denominator is kept ≥ 1e-30 so that A0 = 0 at d = 0 gives 1, not 1/0.
float attenuationAt(const Attenuation& a, float distance);

/// fr = f(range), the value the range rebase subtracts; 0 when the light has no range.
float attenuationAtRange(const Light& light);

/// The glTF falloff (KHR_lights_punctual): 1 / max(d², 1e-4), times the window
/// clamp(1 - (d / range)⁴, 0, 1) when `range` is set. Not clamped at 1.
float inverseSquareAt(float distance, std::optional<float> range = std::nullopt);

}  // namespace lightpack
