#include "explore/explorers.hpp"

namespace lightpack::explore {

void finishExplorerFrame(ui::ToolWindow& window, ui::SceneView& view, gl::Renderer& renderer, Scene& scene,
                         const Light& light, float panelWidth, const ui::ScriptOptions& script, bool& printed) {
  scene.lights = {light};
  renderer.setLights(scene.lights);
  const glm::ivec2 size = window.framebufferSize();
  const glm::ivec4 rect = ui::viewRectRightOf(panelWidth, size);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  view.draw(renderer, scene.camera, rect);
  if (script.printView && !printed) {
    ui::printView(rect, size, scene.camera);
    printed = true;
  }
  window.endFrame();
}

}  // namespace lightpack::explore
