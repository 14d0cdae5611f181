#include "lightpack/light.hpp"

#include "lightpack/error.hpp"

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <ostream>

namespace lightpack {

Light Light::directional(glm::vec3 direction) {
  Light light;
  light.type = LightType::Directional;
  light.direction = direction;
  return light;
}

Light Light::point(glm::vec3 position) {
  Light light;
  light.type = LightType::Point;
  light.position = position;
  return light;
}

Light Light::spot(glm::vec3 position, glm::vec3 direction) {
  Light light;
  light.type = LightType::Spot;
  light.position = position;
  light.direction = direction;
  return light;
}

namespace {

std::string vec(glm::vec3 v) { return fmt::format("({:g}, {:g}, {:g})", v.x, v.y, v.z); }

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool anyNegative(glm::vec3 v) { return v.x < 0 || v.y < 0 || v.z < 0; }

}  // namespace

std::ostream& operator<<(std::ostream& out, const Light& light) {
  out << toString(light.type) << " light {";
  if (light.isPositional()) out << " position " << vec(light.position);
  if (light.type != LightType::Point) out << " direction " << vec(light.direction);
  out << " color " << vec(light.color) << " intensity " << light.intensity;
  if (light.isPositional()) {
    const Attenuation& a = light.attenuation;
    out << fmt::format(" attenuation ({:g}, {:g}, {:g})", a.constant, a.linear, a.quadratic);
  }
  if (light.range) out << " range " << *light.range;
  if (light.type == LightType::Spot) {
    out << " outerAngle " << light.outerAngle << " innerAngle " << light.effectiveInnerAngle();
  }
  if (light.shadow) {
    const ShadowSettings& s = *light.shadow;
    out << fmt::format(" shadow {{ resolution {} normalOffset {:g} bias {:g} }}", s.resolution, s.normalOffset, s.bias);
  }
  return out << " }";
}

float attenuationAt(const Attenuation& a, float d) {
  const float denominator = d * (d * a.quadratic + a.linear) + a.constant;  // Horner's rule
  return std::min(1.0f, 1.0f / std::max(denominator, 1e-30f));
}

float attenuationAtRange(const Light& light) {
  return light.range ? attenuationAt(light.attenuation, *light.range) : 0.0f;
}

float inverseSquareAt(float d, std::optional<float> range) {
  const float window = range ? std::clamp(1.0f - std::pow(d / *range, 4.0f), 0.0f, 1.0f) : 1.0f;
  return window / std::max(d * d, 1e-4f);
}

namespace {

using Fail = const std::function<void(const char*, std::string)>&;

void checkGeometry(const Light& light, Fail fail) {
  if (light.isPositional() && !finite(light.position)) fail("position", vec(light.position) + " is not finite");
  if (light.type != LightType::Point) {
    if (!finite(light.direction)) fail("direction", vec(light.direction) + " is not finite");
    else if (glm::length(light.direction) == 0.0f) fail("direction", "has zero length");
  }
}

void checkColor(const Light& light, Fail fail) {
  if (!finite(light.color)) fail("color", vec(light.color) + " is not finite");
  else if (anyNegative(light.color)) fail("color", vec(light.color) + " has a negative component");
  if (!std::isfinite(light.intensity)) fail("intensity", fmt::format("{:g} is not finite", light.intensity));
  else if (light.intensity < 0) fail("intensity", fmt::format("{:g} is negative", light.intensity));
  else if (finite(light.color) && !finite(light.color * light.intensity)) {
    fail("intensity", fmt::format("{:g} times color {} overflows a float", light.intensity, vec(light.color)));
  } else if (finite(light.color)) {
    const glm::vec3 radiance = light.color * light.intensity;
    const float brightest = std::max({radiance.x, radiance.y, radiance.z});
    if (brightest > kMaxRadiance) {
      fail("intensity", fmt::format("{:g} times color {} is {:g}, above the limit of {:g} (shading would overflow "
                                    "a float)", light.intensity, vec(light.color), brightest, kMaxRadiance));
    }
  }
}

void checkFalloff(const Light& light, LightFalloff falloff, Fail fail) {
  const Attenuation& a = light.attenuation;
  const glm::vec3 terms{a.constant, a.linear, a.quadratic};
  if (!light.isPositional()) {
    if (a != Attenuation{}) fail("attenuation", "is set on a directional light (it has no distance)");
    if (light.range) fail("range", "is set on a directional light (it has no distance)");
    return;
  }
  const bool lecture = falloff == LightFalloff::ConstantLinearQuadratic;
  const bool termsValid = finite(terms) && !anyNegative(terms) && terms != glm::vec3(0);
  if (!lecture && a != Attenuation{}) {
    fail("attenuation", "is the lecture's falloff; with lightFalloff gltf every light falls off as 1 / d² "
                        "(use range to end it)");
  } else if (!finite(terms)) {
    fail("attenuation", vec(terms) + " is not finite");
  } else if (anyNegative(terms)) {
    fail("attenuation", vec(terms) + " has a negative term");
  } else if (terms == glm::vec3(0)) {
    fail("attenuation", "(0, 0, 0) divides by zero at every distance");
  }
  if (!light.range) return;
  const float r = *light.range;
  if (!std::isfinite(r)) fail("range", fmt::format("{:g} is not finite", r));
  else if (r <= 0) fail("range", fmt::format("{:g} must be greater than 0", r));
  else if (lecture && termsValid && attenuationAt(a, r) >= 1.0f) {
    fail("range", fmt::format("{:g} ends the light where its attenuation is still 1 (the clamp); "
                              "the range must lie beyond it", r));
  }
}

void checkCone(const Light& light, Fail fail) {
  if (light.type != LightType::Spot) return;
  const float outer = light.outerAngle;
  if (!std::isfinite(outer)) fail("outerAngle", fmt::format("{:g} is not finite", outer));
  else if (!(outer > 0 && outer <= 90)) fail("outerAngle", fmt::format("{:g}° is outside (0°, 90°]", outer));
  if (!light.innerAngle) return;
  const float inner = *light.innerAngle;
  if (!std::isfinite(inner)) fail("innerAngle", fmt::format("{:g} is not finite", inner));
  else if (inner < 0) fail("innerAngle", fmt::format("{:g}° is negative", inner));
  else if (inner > outer) fail("innerAngle", fmt::format("{:g}° is larger than outerAngle {:g}°", inner, outer));
}

void checkShadow(const Light& light, Fail fail) {
  if (!light.shadow) return;
  const ShadowSettings& s = *light.shadow;
  if (s.resolution < kMinShadowResolution || s.resolution > kMaxShadowResolution) {
    fail("shadow.resolution", fmt::format("{} is outside [{}, {}] texels", s.resolution, kMinShadowResolution,
                                          kMaxShadowResolution));
  }
  for (const auto& [field, texels] : {std::pair{"shadow.normalOffset", s.normalOffset}, std::pair{"shadow.bias", s.bias}}) {
    if (!(texels >= 0 && texels <= kMaxShadowBias)) {
      fail(field, fmt::format("{:g} is outside [0, {:g}] texels", texels, kMaxShadowBias));
    }
  }
}

}  // namespace

std::vector<Problem> validate(const Light& light, LightFalloff falloff) {
  std::vector<Problem> problems;
  const auto fail = [&](const char* field, std::string detail) { problems.push_back({field, std::move(detail)}); };
  checkGeometry(light, fail);
  checkColor(light, fail);
  checkFalloff(light, falloff, fail);
  checkCone(light, fail);
  checkShadow(light, fail);
  return problems;
}

std::string describe(int lightIndex, const Problem& problem) {
  return fmt::format("light {}: {} {}", lightIndex, problem.field, problem.detail);
}

void requireValid(const Light& light, int lightIndex, LightFalloff falloff) {
  const auto problems = validate(light, falloff);
  if (!problems.empty()) throw Error(describe(lightIndex, problems.front()));
}

std::vector<Problem> likelyMistakes(const Light& light) {
  std::vector<Problem> out;
  const glm::vec3 c = light.color;
  if (c.x > 1 || c.y > 1 || c.z > 1) {
    out.push_back({"color", fmt::format("({:g}, {:g}, {:g}) has components above 1; colours are 0-1 (0-255? divide by "
                                        "255 and set intensity for brightness)", c.x, c.y, c.z)});
  }
  if (light.type != LightType::Spot) return out;
  for (const auto& [name, angle] : {std::pair{"outerAngle", std::optional(light.outerAngle)},
                                    std::pair{"innerAngle", light.innerAngle}}) {
    if (angle && *angle > 0 && *angle < 2) {
      out.push_back({name, fmt::format("{:g}° is a very narrow cone; angles are degrees (radians? {:g} rad = {:.3g}°)",
                                       *angle, *angle, *angle * 180 / 3.14159265)});
    }
  }
  return out;
}

}  // namespace lightpack
