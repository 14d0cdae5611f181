// lightpack explore spotlight: the lecture's spotlight explorer. Sliders for the outer angle,
// the inner (fade) angle, the spot's direction and position; the plot of
// spotF = clamp((spotDot - cosOuter) / (cosInner - cosOuter), 0, 1) against the angle from the
// axis with both angles marked; a lit plane and sphere through the library's renderer; the
// packed values; and the hard-edge switch that shows the lecture's two forms are one formula.
#include "ui/exit_codes.hpp"
#include "explore/explorers.hpp"
#include "explore/spotlight_model.hpp"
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

using namespace spotlight;

std::vector<ui::Curve> coloured(const std::vector<ui::Series>& series) {
  std::vector<ui::Curve> curves;
  for (const ui::Series& s : series) {
    curves.push_back({s.name, s.name == "spotF" ? IM_COL32(255, 200, 80, 255) : IM_COL32(230, 110, 230, 255), s.values, s.dashed});
  }
  return curves;
}

// What the design panel's fields hold between frames.
struct DesignInput {
  float halfAt = 25, darkBeyond = 30;
  std::string error;
};

// "Half at Y°, dark beyond Z°" → the angles, with the solver's message when it cannot.
void designPanel(State& state, DesignInput& input) {
  if (!ImGui::CollapsingHeader("Design by angle", state.design ? ImGuiTreeNodeFlags_DefaultOpen : 0)) return;
  ImGui::TextWrapped("spotF = 1/2 at Y and 0 beyond Z: outer = Z, and as the ramp is linear in the cosine, "
                     "cos inner = 2 cos Y - cos Z.");
  ImGui::InputFloat("half at Y (deg)", &input.halfAt, 0, 0, "%.4g");
  ImGui::InputFloat("dark beyond Z (deg)", &input.darkBeyond, 0, 0, "%.4g");
  solveButton([&] { useDesign(state, {.halfAt = input.halfAt, .darkBeyond = input.darkBeyond}); }, input.error);
  showDesignStatus(input.error, state.design && !currentDesign(state));
}

}  // namespace

int runSpotlightExplorer(const ui::ScriptOptions& script) {
  State state;
  for (const auto& [name, value] : ui::parseSets(script.sets)) apply(state, name, value);
  Light shown = requireValidStart(lightOf(state));

  const std::vector<float> angles = ui::samples(0, 90, 361);  // every quarter degree
  if (!script.plotCsv.empty()) ui::writeCsv(script.plotCsv, "angle", angles, coloured(curvesFor(shown, angles)));

  ui::ToolWindow window("lightpack: spotlight explorer", {1280, 720}, script);
  ExplorerStage stage(stageScene(shown));
  constexpr float kPanel = 460;
  DesignInput designInput;
  if (state.design) designInput = {state.design->halfAt, state.design->darkBeyond, ""};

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
    designPanel(state, designInput);
    state.innerAngle = std::min(state.innerAngle, state.outerAngle);  // clamp, never crash

    showIfValid(lightOf(state), shown);

    const PackedLight packed = pack(shown);
    const float inner = shown.effectiveInnerAngle();
    std::vector<ui::Marker> markers{{inner, fmt::format("inner {:.3g} deg, cos {:.4f}", inner, packed.color.w)},
                                    {shown.outerAngle, fmt::format("outer {:.3g} deg, cos {:.4f}", shown.outerAngle, packed.spotDirection.w)}};
    for (const ui::Marker& m : designMarkers(state)) markers.push_back(m);
    ui::plot("spotF", angles, coloured(curvesFor(shown, angles)), 1.1f, markers, {kPanel - 20, 200}, "deg from axis");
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
