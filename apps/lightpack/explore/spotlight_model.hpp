// The spotlight explorer without its window: its settings, the spot light they make, the curves
// of the CPU reference it plots and the scene it lights (the desktop explorer and apps/web).
#pragma once

#include "ui/settings.hpp"

#include "lightpack/light.hpp"
#include "lightpack/light_design.hpp"
#include "lightpack/scene.hpp"

#include <string>
#include <utility>
#include <vector>

namespace lightpack::explore::spotlight {

struct State {
  float outerAngle = 30;
  float innerAngle = 20;
  bool hardEdge = false;
  glm::vec3 position{0, 4, 0};
  glm::vec3 direction{0, -1, 0};
  glm::vec3 color{1, 0.95f, 0.85f};
  float intensity = 1;
  /// The last design solved (useDesign); the angles may have moved on since.
  std::optional<SpotGoal> design{};
};

/// The spot light `state` describes; a hard edge leaves innerAngle unset (= outerAngle).
Light lightOf(const State& state);
/// Sets the angles from "half at Y°, dark beyond Z°" (designSpotAngles, the lecture's linear
/// ramp); throws lightpack::Error when no inner angle can.
void useDesign(State& state, const SpotGoal& goal);
/// The state's design while its angles are still the design's solution, else nullptr.
const SpotGoal* currentDesign(const State& state);
/// The current design's half angle, for the plot (beside the inner and outer angles).
std::vector<ui::Marker> designMarkers(const State& state);
/// The controls' names, as --set and the web page's URL take them.
const std::vector<std::string>& controlNames();
/// Sets one control by name (controlNames()); throws ui::UsageError for an unknown name (naming
/// the closest) or a bad value.
void apply(State& state, const std::string& name, const std::string& value);
/// Every control as NAME=VALUE text that apply() reads back to the same state.
std::vector<std::pair<std::string, std::string>> settingsOf(const State& state);

/// spotF at each angle (degrees from the axis), from the CPU reference: the lecture's linear ramp
/// first ("spotF"), then KHR_lights_punctual's square of it ("gltf").
std::vector<ui::Series> curvesFor(const Light& light, const std::vector<float>& angles);
/// The explorer's stage: a plane and a ball at the cone's edge (the fade shows on a curved surface).
Scene stageScene(const Light& light);

}  // namespace lightpack::explore::spotlight
