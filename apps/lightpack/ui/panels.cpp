#include "ui/panels.hpp"

#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>

namespace lightpack::ui {

void beginSidePanel(const char* title, float width, glm::ivec2 window) {
  ImGui::SetNextWindowPos({0, 0});
  ImGui::SetNextWindowSize({width, static_cast<float>(window.y)});
  ImGui::Begin(title, nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
}

glm::ivec4 viewRectRightOf(float panelWidth, glm::ivec2 window) {
  const int panel = static_cast<int>(panelWidth);
  return {panel, 0, std::max(window.x - panel, 1), window.y};
}

void showPackedLight(const PackedLight& p) {
  ImGui::Text("What the shader receives (uniform arrays):");
  for (const LightArrayField& f : kLightArrayFields) {  // the names the shader declares
    const glm::vec4 v = p.*f.member;
    ImGui::Text("%-22s = (%.3g, %.3g, %.3g, %.5g)", fmt::format("{}[0]", f.uniformName).c_str(), v.x, v.y, v.z, v.w);
  }
}

}  // namespace lightpack::ui
