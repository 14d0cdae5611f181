#include "explore/explorers.hpp"

#include "lightpack/error.hpp"
#include "lightpack/scene_assets.hpp"

#include <imgui.h>

namespace lightpack::explore {

ExplorerStage::ExplorerStage(Scene scene)
    : scene_(std::move(scene)),
      assets_(loadAssets(scene_, "explorer")),
      renderer_(gl::makeRenderer(gl::RendererKind::Forward, scene_, assets_)) {}

void ExplorerStage::finishFrame(ui::ToolWindow& window, const Light& light, float panelWidth,
                                const ui::ScriptOptions& script) {
  scene_.lights = {light};
  renderer_->setLights(scene_.lights);
  const glm::ivec2 size = window.framebufferSize();
  const glm::ivec4 rect = ui::viewRectRightOf(panelWidth, size);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  view_.draw(*renderer_, scene_.camera, rect);
  if (script.printView && !printed_) {
    ui::printView(rect, size, scene_.camera);
    printed_ = true;
  }
  window.endFrame();
}

const Light& requireValidStart(const Light& light) {
  if (const auto problems = validate(light); !problems.empty()) throw Error(describe(0, problems.front()));
  return light;
}

void showIfValid(const Light& candidate, Light& shown) {
  const auto problems = validate(candidate);
  if (problems.empty()) shown = candidate;
  else ImGui::TextColored({1, 0.4f, 0.4f, 1}, "%s (not applied)", describe(0, problems.front()).c_str());
}

void solveButton(const std::function<void()>& solve, std::string& error) {
  if (!ImGui::Button("solve")) return;
  try {
    solve();
    error.clear();
  } catch (const Error& e) {
    error = e.what();
  }
}

void showDesignStatus(const std::string& error, bool changedSince) {
  if (!error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4{1, 0.4f, 0.4f, 1});
    ImGui::TextWrapped("%s", error.c_str());
    ImGui::PopStyleColor();
  } else if (changedSince) {
    ImGui::TextUnformatted("(the sliders have moved since the design)");
  }
}

}  // namespace lightpack::explore
