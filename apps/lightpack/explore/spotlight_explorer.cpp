// lightpack explore spotlight: the lecture's spotlight explorer. Sliders for the outer angle,
// the inner (fade) angle, the spot's direction and position; the plot of
// spotF = clamp((spotDot - cosOuter) / (cosInner - cosOuter), 0, 1) against the angle from the
// axis with both angles marked; a lit plane and sphere through the library's renderer; the
// packed values; and the hard-edge switch that shows the lecture's two forms are one formula.
#include "ui/exit_codes.hpp"
#include "explore/explorers.hpp"
#include "ui/plot.hpp"
#include "ui/tool_window.hpp"

#include "lightpack/error.hpp"
#include "lightpack/gl/renderer.hpp"
#include "lightpack/packing.hpp"
#include "lightpack/shading.hpp"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <imgui.h>

#include <cmath>

namespace lightpack::explore {

namespace {

struct State {
  float outerAngle = 30;
  float innerAngle = 20;
  bool hardEdge = false;
  glm::vec3 position{0, 4, 0};
  glm::vec3 direction{0, -1, 0};
  glm::vec3 color{1, 0.95f, 0.85f};
  float intensity = 1;
};

Light lightOf(const State& s) {
  Light light = Light::spot(s.position, s.direction).withColor(s.color).withIntensity(s.intensity)
                    .withOuterAngle(s.outerAngle);
  if (!s.hardEdge) light.innerAngle = s.innerAngle;  // hard edge: inner unset, i.e. = outer
  return light;
}

void apply(State& s, const std::string& name, const std::string& value) {
  if (name == "outerAngle") s.outerAngle = ui::parseFloat(name, value);
  else if (name == "innerAngle") s.innerAngle = ui::parseFloat(name, value);
  else if (name == "hardEdge") s.hardEdge = ui::parseFloat(name, value) != 0;
  else if (name == "position") s.position = ui::parseVec3(name, value);
  else if (name == "direction") s.direction = ui::parseVec3(name, value);
  else if (name == "color") s.color = ui::parseVec3(name, value);
  else if (name == "intensity") s.intensity = ui::parseFloat(name, value);
  else {
    throw ui::UsageError(fmt::format("--set {}: unknown control (outerAngle, innerAngle, hardEdge, position, "
                                      "direction, color, intensity)", name));
  }
}

// spotF at each angle (degrees from the axis), from the CPU reference: the lecture's linear ramp
// first, then KHR_lights_punctual's square of it.
std::vector<ui::Curve> curvesFor(const Light& light, const std::vector<float>& angles) {
  const PackedLight packed = pack(light);
  const glm::vec3 axis = glm::normalize(light.direction);
  const glm::vec3 side = glm::normalize(glm::cross(axis, std::abs(axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
  ui::Curve spotF{"spotF", IM_COL32(255, 200, 80, 255), {}};
  ui::Curve gltf{"gltf", IM_COL32(230, 110, 230, 255), {}, true};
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

}  // namespace

int runSpotlightExplorer(const ui::ScriptOptions& script) {
  State state;
  for (const auto& [name, value] : ui::parseSets(script.sets)) apply(state, name, value);
  Light shown = requireValidStart(lightOf(state));

  const std::vector<float> angles = ui::samples(0, 90, 361);  // every quarter degree
  if (!script.plotCsv.empty()) ui::writeCsv(script.plotCsv, "angle", angles, curvesFor(shown, angles));

  ui::ToolWindow window("lightpack: spotlight explorer", {1280, 720}, script);
  ExplorerStage stage(stageScene(shown));
  constexpr float kPanel = 460;

  while (window.beginFrame()) {
    const glm::ivec2 size = window.framebufferSize();
    ui::beginSidePanel("Spotlight", kPanel, size);
    ImGui::TextWrapped("spotF = clamp((spotDot - cosOuter) / (cosInner - cosOuter), 0, 1), spotDot = dot(-L, axis); "
                       "gltf: KHR_lights_punctual squares it.");
    ImGui::SliderFloat("outerAngle", &state.outerAngle, 0.5f, 90.0f, "%.3g deg");
    // A hard edge is innerAngle = outerAngle: the disabled slider shows the angle the plot uses.
    float shownInner = state.hardEdge ? state.outerAngle : state.innerAngle;
    ImGui::BeginDisabled(state.hardEdge);
    if (ImGui::SliderFloat("innerAngle", &shownInner, 0.0f, state.outerAngle, "%.3g deg") && !state.hardEdge) {
      state.innerAngle = shownInner;
    }
    ImGui::EndDisabled();
    ImGui::Checkbox("hard edge (innerAngle = outerAngle)", &state.hardEdge);
    ImGui::SliderFloat3("position", &state.position.x, -6, 6, "%.2f");
    ImGui::SliderFloat3("direction", &state.direction.x, -1, 1, "%.2f");
    ImGui::ColorEdit3("color", &state.color.x);
    ImGui::SliderFloat("intensity", &state.intensity, 0.0f, 10.0f, "%.3g");
    state.innerAngle = std::min(state.innerAngle, state.outerAngle);  // clamp, never crash

    showIfValid(lightOf(state), shown);

    const PackedLight packed = pack(shown);
    const float inner = shown.effectiveInnerAngle();
    ui::plot("spotF", angles, curvesFor(shown, angles), 1.1f,
             {{inner, fmt::format("inner {:.3g} deg, cos {:.4f}", inner, packed.color.w)},
              {shown.outerAngle, fmt::format("outer {:.3g} deg, cos {:.4f}", shown.outerAngle, packed.spotDirection.w)}},
             {kPanel - 20, 200}, "deg from axis");
    if (state.hardEdge) {
      ImGui::TextWrapped("Hard edge: the packer keeps cosInner - cosOuter = 1e-4, so the same clamp is a step at the "
                         "outer angle: the lecture's spotF = float(spotDot >= cosineMaxSpotAngle).");
    } else {
      ImGui::TextWrapped("Fade: spotF falls linearly in cosine from 1 at the inner angle to 0 at the outer angle.");
    }
    ImGui::Separator();
    ui::showPackedLight(packed);
    ImGui::End();

    stage.finishFrame(window, shown, kPanel, script);
  }
  return ui::kSuccess;
}

}  // namespace lightpack::explore
