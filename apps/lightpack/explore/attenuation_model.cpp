#include "explore/attenuation_model.hpp"

#include "ui/exit_codes.hpp"

#include "lightpack/clustering.hpp"
#include "lightpack/error.hpp"
#include "lightpack/material.hpp"
#include "lightpack/packing.hpp"
#include "lightpack/shading.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>

namespace lightpack::explore::attenuation {

namespace {
constexpr Preset kPresets[] = {
    {"7", 1, 0.7f, 1.8f},         {"13", 1, 0.35f, 0.44f},      {"20", 1, 0.22f, 0.20f},
    {"32", 1, 0.14f, 0.07f},      {"50", 1, 0.09f, 0.032f},     {"65", 1, 0.07f, 0.017f},
    {"100", 1, 0.045f, 0.0075f},  {"160", 1, 0.027f, 0.0028f},  {"200", 1, 0.022f, 0.0019f},
    {"325", 1, 0.014f, 0.0007f},  {"600", 1, 0.007f, 0.0002f},  {"3250", 1, 0.0014f, 0.000007f}};
}  // namespace

std::span<const Preset> presets() { return kPresets; }

Light lightOf(const State& s) {
  Light light = Light::point({0, s.height, 0}).withColor(s.color).withIntensity(s.intensity).withAttenuation(s.a0, s.a1, s.a2);
  if (s.range > 0) light.range = s.range;
  return light;
}
const Preset* currentPreset(const State& s) {
  for (const Preset& p : presets()) {
    if (p.a0 == s.a0 && p.a1 == s.a1 && p.a2 == s.a2) return &p;
  }
  return nullptr;
}
void usePreset(State& s, const Preset& p) {
  s.a0 = p.a0, s.a1 = p.a1, s.a2 = p.a2;
  s.maxDistance = std::stof(p.range);
}
void useDesign(State& s, const AttenuationGoal& goal) {
  const AttenuationDesign design = designAttenuation(goal);
  s.a0 = design.attenuation.constant, s.a1 = design.attenuation.linear, s.a2 = design.attenuation.quadratic;
  s.range = design.range.value_or(0.0f);
  s.design = goal;
}
const AttenuationGoal* currentDesign(const State& s) {
  if (!s.design) return nullptr;
  State solved = s;
  useDesign(solved, *s.design);
  return solved.a0 == s.a0 && solved.a1 == s.a1 && solved.a2 == s.a2 && solved.range == s.range ? &*s.design : nullptr;
}
std::vector<ui::Marker> designMarkers(const State& s) {
  const AttenuationGoal* goal = currentDesign(s);
  if (!goal) return {};
  std::vector<ui::Marker> markers{{goal->fullUntil, fmt::format("full until {:g}", goal->fullUntil)},
                                  {goal->halfAt, fmt::format("half at {:g}", goal->halfAt)}};
  if (goal->darkBy) markers.push_back({*goal->darkBy, fmt::format("range {:g}", *goal->darkBy)});
  return markers;
}

namespace {
// "d1,d2[,d3]" to a goal; "" to none.
void applyDesign(State& s, const std::string& value) {
  if (value.empty()) {
    s.design.reset();
    return;
  }
  const std::vector<float> d = ui::parseFloatList("design", value, 2, 3, "2,5 (full until 2, half at 5) or 2,5,40");
  AttenuationGoal goal{.fullUntil = d[0], .halfAt = d[1]};
  if (d.size() == 3) goal.darkBy = d[2];
  try {
    useDesign(s, goal);
  } catch (const Error& e) {
    throw ui::UsageError(fmt::format("--set design={}: {}", value, e.what()));
  }
}
std::string designText(const State& s) {
  if (!s.design) return "";
  const AttenuationGoal& g = *s.design;
  std::string text = ui::formatFloat(g.fullUntil) + "," + ui::formatFloat(g.halfAt);
  return g.darkBy ? text + "," + ui::formatFloat(*g.darkBy) : text;
}
}  // namespace

const std::vector<std::string>& controlNames() {
  static const std::vector<std::string> names{"design", "A0", "A1", "A2", "color", "intensity", "height", "range", "maxDistance", "preset"};
  return names;
}

void apply(State& s, const std::string& name, const std::string& value) {
  if (name == "design") applyDesign(s, value);
  else if (name == "A0") s.a0 = ui::parseFloat(name, value);
  else if (name == "A1") s.a1 = ui::parseFloat(name, value);
  else if (name == "A2") s.a2 = ui::parseFloat(name, value);
  else if (name == "color") s.color = ui::parseVec3(name, value);
  else if (name == "intensity") s.intensity = ui::parseFloat(name, value);
  else if (name == "height") s.height = ui::parseFloat(name, value);
  else if (name == "range") s.range = ui::parseFloat(name, value);
  else if (name == "maxDistance") s.maxDistance = ui::parseFloat(name, value);
  else if (name == "preset") {
    for (const Preset& p : presets()) {
      if (value == p.range) {
        usePreset(s, p);
        return;
      }
    }
    throw ui::UsageError(fmt::format("--set preset={}: presets are 7, 13, 20, 32, 50, 65, 100, 160, 200, 325, 600, 3250", value));
  } else {
    ui::throwUnknownControl(name, controlNames());
  }
  if (!(s.maxDistance > 0)) throw ui::UsageError("--set maxDistance must be greater than 0");
}

std::vector<std::pair<std::string, std::string>> settingsOf(const State& s) {
  using ui::formatFloat;
  // The design first: read back, it solves, and the terms after it restore any edit made since.
  return {{"design", designText(s)}, {"A0", formatFloat(s.a0)}, {"A1", formatFloat(s.a1)}, {"A2", formatFloat(s.a2)},
          {"color", ui::formatVec3(s.color)}, {"intensity", formatFloat(s.intensity)},
          {"height", formatFloat(s.height)}, {"range", formatFloat(s.range)},
          {"maxDistance", formatFloat(s.maxDistance)}};
}

std::vector<ui::Series> curvesFor(const Light& light, const std::vector<float>& distances) {
  ui::Series f{"f", {}}, unclamped{"unclamped", {}, true}, rebased{"rebased", {}}, gltf{"gltf", {}, true};
  const PackedLight packed = pack(light);
  const Light inverseSquare = Light::point(light.position).withIntensity(light.intensity);
  Light windowed = inverseSquare;
  windowed.range = light.range;
  const PackedLight packedGltf = pack(windowed, 0, LightFalloff::Gltf);
  const Attenuation& a = light.attenuation;
  for (float d : distances) {
    f.values.push_back(attenuationAt(a, d));
    unclamped.values.push_back(1.0f / std::max(d * (d * a.quadratic + a.linear) + a.constant, 1e-30f));
    rebased.values.push_back(distanceFactor(packed, d));
    gltf.values.push_back(distanceFactor(packedGltf, d, LightFalloff::Gltf));
  }
  std::vector<ui::Series> curves{f, unclamped};
  if (light.range) curves.push_back(rebased);
  curves.push_back(gltf);
  return curves;
}

// Closed form without a range, bisection within it.
float fallsBelow(const Light& light, float fraction) {
  if (!light.range) return distanceWhereBelow(light, fraction);
  const PackedLight packed = pack(light);
  const glm::vec3 radiance = light.color * light.intensity;
  const float brightest = std::max({radiance.x, radiance.y, radiance.z});
  if (brightest * distanceFactor(packed, 0) < fraction) return 0;
  float lo = 0, hi = *light.range;  // the rebased factor is 0 at the range, and decreasing
  for (int i = 0; i < 60; ++i) {
    const float mid = (lo + hi) / 2;
    (brightest * distanceFactor(packed, mid) < fraction ? hi : lo) = mid;
  }
  return hi;
}
Scene planeScene(const Light& light) {
  Scene scene;
  scene.camera.position = {0, 7, 11};
  scene.camera.target = {0, 0, 0};
  scene.camera.fovY = 45;
  scene.ambient = glm::vec3(0.02f);
  scene.materials["floor"] = SceneMaterial{.material = blinnPhong(glm::vec3(0.85f), glm::vec3(0.25f), 32)};
  SceneObject plane;
  plane.mesh = "plane";
  plane.material = "floor";
  plane.scale = {30, 1, 30};
  scene.objects.push_back(plane);
  scene.lights = {light};
  return scene;
}

}  // namespace lightpack::explore::attenuation
