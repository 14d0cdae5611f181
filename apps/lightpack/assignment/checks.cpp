#include "assignment/checks.hpp"

#include "assignment/surfaces.hpp"

#include "lightpack/packing.hpp"
#include "lightpack/shading.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace lightpack::assignment {

namespace {

// Hue in degrees [0, 360) of an RGB colour (the HSV hexcone), or none when it is neutral.
std::optional<float> hueOf(glm::vec3 c, const Thresholds& limits) {
  const float hi = std::max({c.r, c.g, c.b}), lo = std::min({c.r, c.g, c.b});
  if (hi <= 0 || (hi - lo) / hi < limits.neutralSaturation) return std::nullopt;
  const float span = hi - lo;
  const float sextant = hi == c.r ? (c.g - c.b) / span : hi == c.g ? 2 + (c.b - c.r) / span : 4 + (c.r - c.g) / span;
  return std::fmod(sextant * 60 + 360, 360.0f);
}

float hueDistance(float a, float b) {
  const float d = std::abs(a - b);
  return std::min(d, 360 - d);
}

std::string joined(const std::vector<std::string>& parts, const char* separator = "; ") {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : separator) + p;
  return out;
}

// "0.31" for a distance, "1" for a factor: three significant digits read well in feedback.
std::string number(float v) { return fmt::format("{:.3g}", v); }

// The falloff of one light over the scene's surfaces: "" when it falls off, else why not;
// `summary` gets its factor at the nearest and farthest surface.
std::string falloffProblem(const Light& light, int index, const Scene& scene, const SceneAssets& assets,
                           const Thresholds& limits, std::string& summary) {
  if (!light.isPositional()) {
    return fmt::format("light {} is directional: sunlight has no distance, so it cannot be attenuated", index);
  }
  const SurfaceReach reach = surfaceReach(scene, assets, light.position);
  if (!std::isfinite(reach.nearest)) return fmt::format("light {}: the scene has no surfaces to light", index);
  const PackedLight packed = pack(light, 0, scene.lightFalloff);
  const float nearF = distanceFactor(packed, reach.nearest, scene.lightFalloff);
  const float farF = distanceFactor(packed, reach.farthest, scene.lightFalloff);
  summary = fmt::format("light {}: f {} at its nearest surface ({} away), {} at its farthest ({})", index, number(nearF),
                        number(reach.nearest), number(farF), number(reach.farthest));
  const Attenuation& a = light.attenuation;
  if (scene.lightFalloff == LightFalloff::ConstantLinearQuadratic && a.linear == 0 && a.quadratic == 0) {
    // With a range, the rebase subtracts f's own (constant) value: 0 everywhere.
    return fmt::format("light {} has constant attenuation ({}, 0, 0: no linear or quadratic term): f = {} at every "
                       "distance{}", index, number(a.constant), number(light.range ? 0.0f : std::min(1.0f, 1 / a.constant)),
                       light.range ? " (its range's rebase subtracts that same value)" : "");
  }
  if (nearF <= 0) {
    return fmt::format("light {}: its range {} ends before the nearest surface, {} away: it lights nothing", index,
                       number(light.range.value_or(0)), number(reach.nearest));
  }
  if (farF > limits.maxFalloffRatio * nearF) {
    return fmt::format("light {} hardly falls off over the scene: f {} at its nearest surface ({} away), {} at its farthest "
                       "({}); the farthest should get at most {:g} × the nearest", index, number(nearF), number(reach.nearest),
                       number(farF), number(reach.farthest), limits.maxFalloffRatio);
  }
  return "";
}

}  // namespace

std::string colourName(glm::vec3 color, const Thresholds& limits) {
  if (std::max({color.r, color.g, color.b}) <= 0) return "black";
  const std::optional<float> hue = hueOf(color, limits);
  if (!hue) return "white or grey";
  struct Band { float upTo; const char* name; };
  constexpr Band kBands[] = {{15, "red"}, {40, "orange"}, {70, "yellow"}, {165, "green"}, {195, "cyan"},
                             {255, "blue"}, {290, "purple"}, {345, "magenta"}, {360, "red"}};
  for (const Band& band : kBands) {
    if (*hue < band.upTo) return band.name;
  }
  return "red";
}

Check countCheck(const Scene& scene, const Thresholds& limits) {
  const int n = static_cast<int>(scene.lights.size());
  return {"lights", n >= limits.minLights,
          fmt::format("{} light{} (the assignment asks for at least {})", n, n == 1 ? "" : "s", limits.minLights)};
}

Check colourCheck(const Scene& scene, const Thresholds& limits) {
  std::vector<std::string> named, clashes;
  std::optional<float> closest;
  std::string closestPair;
  const auto& lights = scene.lights;
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const std::optional<float> hue = hueOf(lights[i].color, limits);
    named.push_back(fmt::format("light {} {}{}", i, colourName(lights[i].color, limits), hue ? fmt::format(" (hue {:.0f}°)", *hue) : ""));
    for (std::size_t j = 0; j < i; ++j) {
      const std::optional<float> other = hueOf(lights[j].color, limits);
      if (!hue && !other) {
        clashes.push_back(fmt::format("lights {} and {} both have no hue (white, grey and black count as one colour)", j, i));
      } else if (hue && other) {
        const float apart = hueDistance(*hue, *other);
        if (!closest || apart < *closest) closest = apart, closestPair = fmt::format("lights {} and {}", j, i);
        if (apart < limits.minHueApart) {
          clashes.push_back(fmt::format("lights {} and {} are too alike: {} (hue {:.0f}°) and {} (hue {:.0f}°) are {:.1f}° "
                                        "apart, at least {:g}° needed", j, i, colourName(lights[j].color, limits), *other,
                                        colourName(lights[i].color, limits), *hue, apart, limits.minHueApart));
        }
      }
    }
  }
  std::string detail = joined(named, ", ");
  if (!clashes.empty()) return {"colours", false, joined(clashes) + ". Colours: " + detail};
  if (closest) detail += fmt::format("; the closest, {}, are {:.0f}° of hue apart (at least {:g}°)", closestPair, *closest, limits.minHueApart);
  return {"colours", true, detail};
}

Check falloffCheck(const Scene& scene, const SceneAssets& assets, const Thresholds& limits) {
  std::vector<std::string> problems, summaries;
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    std::string summary;
    const std::string problem = falloffProblem(scene.lights[i], static_cast<int>(i), scene, assets, limits, summary);
    if (!summary.empty()) summaries.push_back(summary);
    if (!problem.empty()) problems.push_back(problem);
  }
  if (scene.lights.empty()) return {"falloff", false, "no lights"};
  if (!problems.empty()) return {"falloff", false, joined(problems)};
  return {"falloff", true, joined(summaries)};
}

Check visibilityCheck(const std::vector<float>& litShares, const Thresholds& limits) {
  if (litShares.empty()) return {"visible", false, "no lights"};
  std::vector<std::string> shares, dark;
  for (std::size_t i = 0; i < litShares.size(); ++i) {
    shares.push_back(fmt::format("light {} {:.1f} %", i, 100 * litShares[i]));
    if (litShares[i] < limits.minLitShare) dark.push_back(shares.back());
  }
  const std::string rule = fmt::format("the share of the picture each light alone brightens by at least {}/255, at least {:g} % "
                                       "needed", limits.minLitStep, 100 * limits.minLitShare);
  if (!dark.empty()) return {"visible", false, fmt::format("too little of the picture lit: {} ({})", joined(dark, ", "), rule)};
  return {"visible", true, fmt::format("{} ({})", joined(shares, ", "), rule)};
}

Check placementCheck(const Scene& scene, const SceneAssets& assets) {
  std::vector<std::string> hidden;
  const std::vector<int> aroundCamera = enclosingObjects(scene, assets, scene.camera.position);
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    if (!scene.lights[i].isPositional()) continue;
    for (const int object : enclosingObjects(scene, assets, scene.lights[i].position)) {
      if (std::find(aroundCamera.begin(), aroundCamera.end(), object) != aroundCamera.end()) continue;  // a room
      const SceneObject& o = scene.objects[static_cast<std::size_t>(object)];
      hidden.push_back(fmt::format("light {} is inside objects[{}] ({}{}), a closed mesh the camera is outside of", i,
                                   object, o.name.empty() ? "" : o.name + ", ", o.mesh));
    }
  }
  if (!hidden.empty()) return {"placement", false, joined(hidden)};
  return {"placement", true, "no light is inside a closed object"};
}

}  // namespace lightpack::assignment
