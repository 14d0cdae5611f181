#include "explore/spotlight_model.hpp"

#include "ui/exit_codes.hpp"

#include "lightpack/error.hpp"
#include "lightpack/material.hpp"
#include "lightpack/packing.hpp"
#include "lightpack/shading.hpp"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace lightpack::explore::spotlight {

Light lightOf(const State& s) {
  Light light = Light::spot(s.position, s.direction).withColor(s.color).withIntensity(s.intensity)
                    .withOuterAngle(s.outerAngle);
  if (!s.hardEdge) light.innerAngle = s.innerAngle;  // hard edge: inner unset, i.e. = outer
  return light;
}
void useDesign(State& s, const SpotGoal& goal) {
  const SpotAngles angles = designSpotAngles(goal);
  s.innerAngle = angles.innerAngle, s.outerAngle = angles.outerAngle, s.hardEdge = false;
  s.design = goal;
}
const SpotGoal* currentDesign(const State& s) {
  if (!s.design) return nullptr;
  State solved = s;
  useDesign(solved, *s.design);
  return solved.innerAngle == s.innerAngle && solved.outerAngle == s.outerAngle && !s.hardEdge ? &*s.design : nullptr;
}
std::vector<ui::Marker> designMarkers(const State& s) {
  const SpotGoal* goal = currentDesign(s);
  if (!goal) return {};
  return {{goal->halfAt, fmt::format("half at {:g} deg", goal->halfAt)}};
}

namespace {
// "Y,Z" to a goal; "" to none.
void applyDesign(State& s, const std::string& value) {
  if (value.empty()) {
    s.design.reset();
    return;
  }
  const std::vector<float> angles = ui::parseFloatList("design", value, 2, 2, "25,30 (half at 25°, dark beyond 30°)");
  try {
    useDesign(s, {.halfAt = angles[0], .darkBeyond = angles[1]});
  } catch (const Error& e) {
    throw ui::UsageError(fmt::format("--set design={}: {}", value, e.what()));
  }
}
}  // namespace

const std::vector<std::string>& controlNames() {
  static const std::vector<std::string> names{"design", "outerAngle", "innerAngle", "hardEdge", "position", "direction", "color", "intensity"};
  return names;
}

void apply(State& s, const std::string& name, const std::string& value) {
  if (name == "design") applyDesign(s, value);
  else if (name == "outerAngle") s.outerAngle = ui::parseFloat(name, value);
  else if (name == "innerAngle") s.innerAngle = ui::parseFloat(name, value);
  else if (name == "hardEdge") s.hardEdge = ui::parseBool(name, value);
  else if (name == "position") s.position = ui::parseVec3(name, value);
  else if (name == "direction") s.direction = ui::parseVec3(name, value);
  else if (name == "color") s.color = ui::parseVec3(name, value);
  else if (name == "intensity") s.intensity = ui::parseFloat(name, value);
  else {
    ui::throwUnknownControl(name, controlNames());
  }
}

std::vector<std::pair<std::string, std::string>> settingsOf(const State& s) {
  using ui::formatFloat;
  // The design first: read back, it solves, and the angles after it restore any edit made since.
  const std::string design = s.design ? formatFloat(s.design->halfAt) + "," + formatFloat(s.design->darkBeyond) : "";
  return {{"design", design}, {"outerAngle", formatFloat(s.outerAngle)}, {"innerAngle", formatFloat(s.innerAngle)},
          {"hardEdge", s.hardEdge ? "1" : "0"}, {"position", ui::formatVec3(s.position)},
          {"direction", ui::formatVec3(s.direction)}, {"color", ui::formatVec3(s.color)},
          {"intensity", formatFloat(s.intensity)}};
}

std::vector<ui::Series> curvesFor(const Light& light, const std::vector<float>& angles) {
  const PackedLight packed = pack(light);
  const glm::vec3 axis = glm::normalize(light.direction);
  const glm::vec3 side = glm::normalize(glm::cross(axis, std::abs(axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
  ui::Series spotF{"spotF", {}};
  ui::Series gltf{"gltf", {}, true};
  for (float degrees : angles) {
    const float a = glm::radians(degrees);
    const glm::vec3 fromLight = std::cos(a) * axis + std::sin(a) * side;  // -L
    spotF.values.push_back(spotFactor(packed, -fromLight));
    gltf.values.push_back(spotFactor(packed, -fromLight, LightFalloff::Gltf));
  }
  return {spotF, gltf};
}
Scene stageScene(const Light& light) {
  Scene scene;
  scene.camera.position = {0, 8, 9};
  scene.camera.target = {0, 0, 0};
  scene.camera.fovY = 45;
  scene.ambient = glm::vec3(0.02f);
  scene.materials["floor"] = SceneMaterial{.material = blinnPhong(glm::vec3(0.85f), glm::vec3(0.2f), 32)};
  scene.materials["ball"] = SceneMaterial{.material = blinnPhong(glm::vec3(0.9f, 0.5f, 0.4f), glm::vec3(0.5f), 64)};
  SceneObject plane;
  plane.mesh = "plane";
  plane.material = "floor";
  plane.scale = {20, 1, 20};
  SceneObject ball;
  ball.mesh = "sphere";
  ball.material = "ball";
  ball.position = {1.6f, 0.6f, -0.6f};  // at the cone's edge: the fade shows on a curved surface
  ball.scale = glm::vec3(1.2f);
  scene.objects = {plane, ball};
  scene.lights = {light};
  return scene;
}

}  // namespace lightpack::explore::spotlight
