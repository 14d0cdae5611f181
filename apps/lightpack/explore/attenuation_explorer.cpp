// lightpack explore attenuation: the lecture's attenuation explorer. Sliders for A0, A1, A2, the
// light's colour, intensity, height and range; the plot of f(d) = min(1, 1 / (d (d A2 + A1) + A0))
// with the clamp visible and the range-rebased curve; where the light falls below 1/256 and
// 1/1024; presets by range; a lit plane through the library's renderer; the packed vec4s.
#include "ui/exit_codes.hpp"
#include "explore/attenuation_model.hpp"
#include "explore/explorers.hpp"
#include "ui/plot.hpp"
#include "ui/tool_window.hpp"

#include "lightpack/clustering.hpp"
#include "lightpack/error.hpp"
#include "lightpack/gl/renderer.hpp"
#include "lightpack/packing.hpp"
#include "lightpack/shading.hpp"

#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

namespace lightpack::explore {

namespace {

using namespace attenuation;

// The model's curves with the explorer's colours.
std::vector<ui::Curve> coloured(const std::vector<ui::Series>& series) {
  std::vector<ui::Curve> curves;
  for (const ui::Series& s : series) {
    const ImU32 color = s.name == "f"           ? IM_COL32(255, 200, 80, 255)
                        : s.name == "unclamped" ? IM_COL32(150, 150, 150, 255)
                        : s.name == "rebased"   ? IM_COL32(90, 200, 255, 255)
                                                : IM_COL32(230, 110, 230, 255);
    curves.push_back({s.name, color, s.values, s.dashed});
  }
  return curves;
}

// What the design panel's fields hold between frames.
struct DesignInput {
  float fullUntil = 2, halfAt = 5, darkBy = 0;  // darkBy 0: none
  std::string error;
};

// "Full until d1, half at d2 [, dark by d3]" → the terms, with the solver's message when it cannot.
void designPanel(State& state, DesignInput& input) {
  if (!ImGui::CollapsingHeader("Design by distance", state.design ? ImGuiTreeNodeFlags_DefaultOpen : 0)) return;
  ImGui::TextWrapped("f = 1 (the clamp) until d1 and 1/2 at d2; with d3 (0: none), 1/256 at d3 and the range there "
                     "(the half point solved for the range's rebase); without it, A1 = 0.");
  ImGui::InputFloat("full until d1", &input.fullUntil, 0, 0, "%.4g");
  ImGui::InputFloat("half at d2", &input.halfAt, 0, 0, "%.4g");
  ImGui::InputFloat("dark by d3", &input.darkBy, 0, 0, "%.4g");
  AttenuationGoal goal{.fullUntil = input.fullUntil, .halfAt = input.halfAt};
  if (input.darkBy > 0) goal.darkBy = input.darkBy;
  solveButton([&] { useDesign(state, goal); }, input.error);
  showDesignStatus(input.error, state.design && !currentDesign(state));
}

}  // namespace

int runAttenuationExplorer(const ui::ScriptOptions& script) {
  State state;
  for (const auto& [name, value] : ui::parseSets(script.sets)) apply(state, name, value);
  Light shown = requireValidStart(lightOf(state));

  const std::vector<float> distances = ui::samples(0, state.maxDistance, 257);
  if (!script.plotCsv.empty()) ui::writeCsv(script.plotCsv, "distance", distances, coloured(curvesFor(shown, distances)));

  ui::ToolWindow window("lightpack: attenuation explorer", {1280, 720}, script);
  ExplorerStage stage(planeScene(shown));
  constexpr float kPanel = 460;
  DesignInput designInput;
  if (state.design) designInput = {state.design->fullUntil, state.design->halfAt, state.design->darkBy.value_or(0), ""};

  while (window.beginFrame()) {
    const glm::ivec2 size = window.framebufferSize();
    ui::beginSidePanel("Attenuation", kPanel, size);
    ImGui::TextWrapped("f = min(1, 1 / (d (d A2 + A1) + A0)): Horner's rule, clamped to at most 1. "
                       "gltf: KHR_lights_punctual's 1 / d² with its range window, for comparison.");
    const Preset* preset = currentPreset(state);
    const std::string label = preset ? fmt::format("range {}", preset->range) : "custom";
    if (ImGui::BeginCombo("preset", label.c_str())) {
      for (const Preset& p : presets()) {
        if (ImGui::Selectable(fmt::format("range {} : ({:g}, {:g}, {:g})", p.range, p.a0, p.a1, p.a2).c_str(), &p == preset)) {
          usePreset(state, p);
        }
      }
      ImGui::EndCombo();
    }
    ImGui::SliderFloat("A0 constant", &state.a0, 0.0f, 10.0f, "%.4g", ImGuiSliderFlags_Logarithmic);
    ImGui::SliderFloat("A1 linear", &state.a1, 0.0f, 2.0f, "%.4g", ImGuiSliderFlags_Logarithmic);
    ImGui::SliderFloat("A2 quadratic", &state.a2, 0.0f, 2.0f, "%.5g", ImGuiSliderFlags_Logarithmic);
    ImGui::ColorEdit3("color", &state.color.x);
    ImGui::SliderFloat("intensity", &state.intensity, 0.0f, 20.0f, "%.3g");
    ImGui::SliderFloat("height", &state.height, 0.05f, 10.0f, "%.3g");
    ImGui::SliderFloat("range (0 = none)", &state.range, 0.0f, 200.0f, "%.3g");
    ImGui::SliderFloat("plot to", &state.maxDistance, 1.0f, 500.0f, "%.3g", ImGuiSliderFlags_Logarithmic);
    designPanel(state, designInput);

    showIfValid(lightOf(state), shown);

    const std::vector<float> xs = ui::samples(0, std::max(state.maxDistance, 1e-3f), 257);
    ui::plot("f(d)", xs, coloured(curvesFor(shown, xs)), 1.5f, designMarkers(state), {kPanel - 20, 220}, "distance");
    const float below256 = fallsBelow(shown, 1.0f / 256), below1024 = fallsBelow(shown, 1.0f / 1024);
    ImGui::Text("f x max(color x intensity) < 1/256  beyond d = %.4g", below256);
    ImGui::Text("f x max(color x intensity) < 1/1024 beyond d = %.4g", below1024);
    ImGui::Separator();
    ui::showPackedLight(pack(shown));
    ImGui::End();

    stage.finishFrame(window, shown, kPanel, script);
  }
  return ui::kSuccess;
}

}  // namespace lightpack::explore
