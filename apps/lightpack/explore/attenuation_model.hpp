// The attenuation explorer without its window: its settings, the light they make, the curves of
// the CPU reference it plots and the scene it lights. The desktop explorer (ImGui) and the web
// page (apps/web) are two faces of this one model.
#pragma once

#include "ui/settings.hpp"

#include "lightpack/light.hpp"
#include "lightpack/light_design.hpp"
#include "lightpack/scene.hpp"

#include <span>
#include <string>
#include <utility>
#include <vector>

namespace lightpack::explore::attenuation {

// The widely used constant / linear / quadratic table by range (Ogre3D's point light
// attenuation table, as LearnOpenGL reprints it). "Range" is the distance the table's authors
// chose for each row; the readouts show where each row really falls below 1/256 and 1/1024.
struct Preset {
  const char* range;
  float a0, a1, a2;
};
std::span<const Preset> presets();

struct State {
  float a0 = 1, a1 = 0.09f, a2 = 0.032f;  // the "50" preset
  glm::vec3 color{1, 0.9f, 0.75f};
  float intensity = 1;
  float height = 1.0f;
  float range = 0;  // 0: no range
  float maxDistance = 60;
  /// The last design by distance solved (useDesign); the terms may have moved on since.
  std::optional<AttenuationGoal> design{};
};

/// The point light `state` describes (it may be invalid: validate() says why).
Light lightOf(const State& state);
/// The preset whose terms the state has, or nullptr.
const Preset* currentPreset(const State& state);
/// A preset's terms, and a plot that reaches its range (so the curve never hugs the axis).
void usePreset(State& state, const Preset& preset);
/// Sets A0, A1, A2 and the range from "full until d1, half at d2 [, 1/256 and the range at d3]"
/// (designAttenuation, A1 = 0 without d3); throws lightpack::Error when no terms ≥ 0 can.
void useDesign(State& state, const AttenuationGoal& goal);
/// The state's design while its terms are still the design's solution, else nullptr.
const AttenuationGoal* currentDesign(const State& state);
/// The current design's distances, for the plot.
std::vector<ui::Marker> designMarkers(const State& state);
/// The controls' names, as --set and the web page's URL take them.
const std::vector<std::string>& controlNames();
/// Sets one control by name (controlNames()); throws ui::UsageError for an unknown name (naming
/// the closest) or a bad value.
void apply(State& state, const std::string& name, const std::string& value);
/// Every control as NAME=VALUE text that apply() reads back to the same state.
std::vector<std::pair<std::string, std::string>> settingsOf(const State& state);

/// The plotted curves at `distances`, from the CPU reference: f (the lecture's clamped factor),
/// its unclamped form, the range-rebased curve when the light has a range, and glTF's falloff of
/// the same range (KHR_lights_punctual: 1 / d² with its range window, no clamp).
std::vector<ui::Series> curvesFor(const Light& light, const std::vector<float>& distances);
/// Where the light as the shader applies it times its brightest channel falls below `fraction`.
float fallsBelow(const Light& light, float fraction);
/// The explorer's stage: a wide plane under the light, seen from above and to the side.
Scene planeScene(const Light& light);

}  // namespace lightpack::explore::attenuation
