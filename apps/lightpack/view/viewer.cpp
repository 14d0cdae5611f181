// lightpack view SCENE: the scene in a window with an orbit camera and every light editable
// live. Edits are validated before they are applied (the message shows inline instead), lights
// can be added, duplicated, removed and soloed, gizmos show positions, directions and cones,
// and the scene saves back to its file (only what changed) or to another. Quitting with unsaved
// changes asks first; a scripted run says what it did not save.
#include "ui/exit_codes.hpp"
#include "explore/explorers.hpp"
#include "ui/tool_window.hpp"

#include "lightpack/error.hpp"
#include "lightpack/gltf.hpp"
#include "lightpack/gl/renderer.hpp"
#include "lightpack/scene_assets.hpp"
#include "lightpack/file_io.hpp"
#include "lightpack/scene_io.hpp"

#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

namespace lightpack::explore {

namespace {

// Orbit camera: yaw and pitch around a target at a distance; the scene camera's lens.
struct Orbit {
  glm::vec3 target{0};
  float distance = 10, yaw = 0, pitch = 0.4f;

  static Orbit from(const Camera& c) {
    Orbit o;
    o.target = c.target;
    const glm::vec3 offset = c.position - c.target;
    o.distance = glm::length(offset);
    o.pitch = std::asin(std::clamp(offset.y / o.distance, -1.0f, 1.0f));
    o.yaw = std::atan2(offset.x, offset.z);
    return o;
  }
  Camera apply(Camera c) const {
    c.target = target;
    c.position = target + distance * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    c.up = {0, 1, 0};
    if (c.type == Camera::Type::Orthographic) c.height = std::max(0.01f, c.height);
    return c;
  }
};

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* kTypes[] = {"directional", "point", "spot"};

// Edits `light` with widgets; returns true when a widget changed it.
bool editLight(Light& light) {
  bool changed = false;
  int type = static_cast<int>(light.type);
  if (ImGui::Combo("type", &type, kTypes, 3)) {
    light.type = static_cast<LightType>(type);
    if (light.type == LightType::Directional) light.attenuation = {}, light.range.reset();
    changed = true;
  }
  if (light.isPositional()) changed |= ImGui::DragFloat3("position", &light.position.x, 0.05f);
  if (light.type != LightType::Point) changed |= ImGui::DragFloat3("direction", &light.direction.x, 0.01f);
  changed |= ImGui::ColorEdit3("color", &light.color.x, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR);
  changed |= ImGui::DragFloat("intensity", &light.intensity, 0.01f, 0.0f, 1000.0f);
  if (light.isPositional()) {
    changed |= ImGui::DragFloat3("attenuation", &light.attenuation.constant, 0.001f, 0.0f, 100.0f, "%.4g");
    bool ranged = light.range.has_value();
    if (ImGui::Checkbox("range", &ranged)) {
      light.range = ranged ? std::optional<float>(10.0f) : std::nullopt;
      changed = true;
    }
    if (light.range) {
      ImGui::SameLine();
      changed |= ImGui::DragFloat("##range", &*light.range, 0.05f, 0.01f, 10000.0f);
    }
  }
  if (light.type == LightType::Spot) {
    changed |= ImGui::DragFloat("outerAngle", &light.outerAngle, 0.1f, 0.1f, 90.0f, "%.3g deg");
    bool fade = light.innerAngle.has_value();
    if (ImGui::Checkbox("fade", &fade)) {
      light.innerAngle = fade ? std::optional<float>(light.outerAngle * 0.75f) : std::nullopt;
      changed = true;
    }
    if (light.innerAngle) {
      ImGui::SameLine();
      changed |= ImGui::DragFloat("innerAngle", &*light.innerAngle, 0.1f, 0.0f, 90.0f, "%.3g deg");
    }
  }
  return changed;
}

struct Viewer {
  std::string path;
  std::string rendererName;
  Scene saved;          // as last loaded or saved
  std::string savedText;
  Scene scene;          // what is shown and edited
  SceneAssets assets;
  gl::RendererKind kind{};
  Orbit orbit;
  int selected = -1;
  Light draft;          // the selected light being edited
  std::string draftProblem;
  bool solo = false;
  bool heatMap = false;
  std::string saveAsPath;
  std::string status;

  bool dirty() const { return scene.lights != saved.lights || scene.ambient != saved.ambient; }

  // The renderer for the current light count (auto: forward up to 8 lights, clustered above).
  void ensureRenderer(std::unique_ptr<gl::Renderer>& renderer) {
    const gl::RendererKind wanted = gl::rendererKindFor(rendererName, scene.lights.size());
    if (!renderer || wanted != kind) {
      renderer = gl::makeRenderer(wanted, scene, assets);
      kind = wanted;
    }
  }

  void save(const std::string& target) {
    if (isGltfPath(path)) {  // its meshes live in the glTF file; lightpack writes scene JSON only
      status = "glTF scenes are shown read-only here; use lightpack convert to write glTF";
      return;
    }
    const std::string text = updateSceneJson(savedText, saved, scene);
    writeText(target, text);
    if (target == path) {
      savedText = text;
      saved = scene;
    }
    status = "saved " + target;
  }

  void select(int index) {
    selected = index;
    if (index >= 0) draft = scene.lights[static_cast<std::size_t>(index)];
    draftProblem.clear();
  }
};

void drawGizmos(const Viewer& v, const Camera& camera, glm::ivec4 rect, glm::ivec2 window) {
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const float aspect = static_cast<float>(rect.z) / static_cast<float>(std::max(rect.w, 1));
  const glm::mat4 viewProj = camera.projection(aspect) * camera.view();
  auto screen = [&](glm::vec3 p, ImVec2& out) {
    const glm::vec4 clip = viewProj * glm::vec4(p, 1);
    if (clip.w <= 1e-4f) return false;
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    out = {static_cast<float>(rect.x) + (ndc.x * 0.5f + 0.5f) * static_cast<float>(rect.z),
           static_cast<float>(window.y - rect.y - rect.w) + (0.5f - ndc.y * 0.5f) * static_cast<float>(rect.w)};
    return true;
  };
  for (std::size_t i = 0; i < v.scene.lights.size(); ++i) {
    const Light& l = v.scene.lights[i];
    const glm::vec3 c = glm::clamp(l.color, 0.0f, 1.0f);
    const ImU32 colour = ImGui::ColorConvertFloat4ToU32({c.x, c.y, c.z, 1});
    const bool chosen = static_cast<int>(i) == v.selected;
    if (l.type == LightType::Directional) {
      // An arrow along the sun's rays, ending at the orbit target.
      ImVec2 a, b;
      const glm::vec3 d = glm::normalize(l.direction);
      if (screen(v.orbit.target - 2.0f * d, a) && screen(v.orbit.target, b)) {
        draw->AddLine(a, b, colour, chosen ? 3.0f : 1.5f);
        draw->AddCircleFilled(b, 4, colour);
      }
      continue;
    }
    ImVec2 p;
    if (!screen(l.position, p)) continue;
    draw->AddCircleFilled(p, chosen ? 8.0f : 5.0f, colour);
    draw->AddCircle(p, chosen ? 10.0f : 6.0f, IM_COL32(255, 255, 255, 200));
    draw->AddText({p.x + 8, p.y - 8}, IM_COL32(255, 255, 255, 220), std::to_string(i).c_str());
    if (l.type == LightType::Spot) {
      // The cone: the axis, and the outer circle one unit along it.
      const glm::vec3 axis = glm::normalize(l.direction);
      const glm::vec3 side = glm::normalize(glm::cross(axis, std::abs(axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
      const glm::vec3 up = glm::cross(side, axis);
      const float r = std::tan(glm::radians(std::min(l.outerAngle, 89.0f)));
      ImVec2 tip;
      if (screen(l.position + axis, tip)) draw->AddLine(p, tip, colour, 1.5f);
      ImVec2 previous{};
      for (int k = 0; k <= 32; ++k) {
        const float a = glm::two_pi<float>() * static_cast<float>(k) / 32;
        ImVec2 q;
        if (!screen(l.position + axis + r * (std::cos(a) * side + std::sin(a) * up), q)) continue;
        if (k > 0) draw->AddLine(previous, q, colour, 1.0f);
        if (k % 8 == 0) draw->AddLine(p, q, colour, 1.0f);
        previous = q;
      }
    }
  }
}

void lightPanel(Viewer& v) {
  ImGui::Text("%s%s", v.path.c_str(), v.dirty() ? " (unsaved changes)" : "");
  ImGui::Text("%zu lights, %s renderer", v.scene.lights.size(), gl::toString(v.kind));
  ImGui::DragFloat3("ambient", &v.scene.ambient.x, 0.001f, 0.0f, 10.0f);
  v.scene.ambient = glm::max(v.scene.ambient, glm::vec3(0));  // clamp, never invalid
  ImGui::Checkbox("solo selected", &v.solo);
  ImGui::SameLine();
  ImGui::Checkbox("light-count heat map", &v.heatMap);
  ImGui::Separator();
  for (std::size_t i = 0; i < v.scene.lights.size(); ++i) {
    const Light& l = v.scene.lights[i];
    const std::string label = fmt::format("{}: {} ({:.2g}, {:.2g}, {:.2g}) x {:.3g}", i, toString(l.type), l.color.x,
                                          l.color.y, l.color.z, l.intensity);
    if (ImGui::Selectable(label.c_str(), v.selected == static_cast<int>(i))) v.select(static_cast<int>(i));
  }
  if (ImGui::Button("add point light")) {
    v.scene.lights.push_back(Light::point(v.orbit.target + glm::vec3(0, 2, 0)).withAttenuation(1, 0.09f, 0.032f));
    v.select(static_cast<int>(v.scene.lights.size()) - 1);
  }
  if (v.selected >= 0) {
    ImGui::SameLine();
    if (ImGui::Button("duplicate")) {
      v.scene.lights.push_back(v.scene.lights[static_cast<std::size_t>(v.selected)]);
      v.select(static_cast<int>(v.scene.lights.size()) - 1);
    }
    ImGui::SameLine();
    if (ImGui::Button("remove")) {
      v.scene.lights.erase(v.scene.lights.begin() + v.selected);
      v.select(-1);
    }
  }
  if (v.selected >= 0) {
    ImGui::Separator();
    ImGui::Text("light %d", v.selected);
    if (editLight(v.draft)) {
      // Applied only when valid; otherwise the message shows and the scene keeps its light.
      const auto problems = validate(v.draft);
      v.draftProblem = problems.empty() ? "" : describe(v.selected, problems.front());
      if (problems.empty()) v.scene.lights[static_cast<std::size_t>(v.selected)] = v.draft;
    }
    if (!v.draftProblem.empty()) ImGui::TextColored({1, 0.4f, 0.4f, 1}, "%s (not applied)", v.draftProblem.c_str());
  }
  ImGui::Separator();
  if (ImGui::Button("save")) v.save(v.path);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(200);
  ImGui::InputText("##saveas", &v.saveAsPath);
  ImGui::SameLine();
  if (ImGui::Button("save as") && !v.saveAsPath.empty()) v.save(v.saveAsPath);
  if (!v.status.empty()) ImGui::TextUnformatted(v.status.c_str());
}

// Orbit (left drag), pan (right or middle drag), zoom (wheel), unless ImGui has the mouse.
void handleMouse(Viewer& v) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse) return;
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    v.orbit.yaw -= io.MouseDelta.x * 0.01f;
    v.orbit.pitch = std::clamp(v.orbit.pitch + io.MouseDelta.y * 0.01f, -1.5f, 1.5f);
  }
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle)) {
    const Camera c = v.orbit.apply(v.scene.camera);
    const glm::vec3 forward = glm::normalize(c.target - c.position);
    const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
    const glm::vec3 up = glm::cross(right, forward);
    const float scale = v.orbit.distance * 0.002f;
    v.orbit.target += (-io.MouseDelta.x * right + io.MouseDelta.y * up) * scale;
  }
  v.orbit.distance = std::clamp(v.orbit.distance * std::pow(0.9f, io.MouseWheel), 0.05f, 1e4f);
}

// Quitting with unsaved changes asks first (a scripted run reports them instead). True once the
// person chose to quit.
bool unsavedChangesDialog(Viewer& v, ui::ToolWindow& window, bool scripted, bool& asking) {
  if (window.closeRequested() && !scripted && v.dirty()) {
    window.cancelClose();
    asking = true;
  }
  if (asking) ImGui::OpenPopup("Unsaved changes");
  bool quit = false;
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s has unsaved changes.", v.path.c_str());
    if (ImGui::Button("save and quit")) v.save(v.path), quit = true;
    ImGui::SameLine();
    if (ImGui::Button("quit without saving")) quit = true;
    ImGui::SameLine();
    if (ImGui::Button("cancel")) asking = false, ImGui::CloseCurrentPopup();
    if (quit) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  return quit;
}

// The 3D view right of the panel: the scene (or its heat map) with the shown lights, and gizmos.
void drawView(Viewer& v, std::unique_ptr<gl::Renderer>& renderer, ui::SceneView& view, glm::ivec4 rect,
              glm::ivec2 window) {
  std::vector<Light> shown = v.scene.lights;
  if (v.solo && v.selected >= 0) shown = {v.scene.lights[static_cast<std::size_t>(v.selected)]};
  v.ensureRenderer(renderer);
  renderer->setLights(shown);
  renderer->setAmbient(v.scene.ambient);
  const Camera camera = v.orbit.apply(v.scene.camera);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  if (v.heatMap) view.drawLightCounts(*renderer, camera, rect, 16);
  else view.draw(*renderer, camera, rect);
  drawGizmos(v, camera, rect, window);
}

// The scene file with the script's --set edits applied; the messages name the --set.
Viewer loadViewer(const std::string& scenePath, const std::string& rendererName, const ui::ScriptOptions& script) {
  Viewer v;
  v.path = scenePath;
  v.rendererName = rendererName;
  LoadedScene loaded = loadSceneFile(scenePath);
  v.saved = std::move(loaded.scene);
  v.savedText = readText(scenePath);
  v.assets = std::move(loaded.assets);
  v.scene = v.saved;
  for (const auto& [name, value] : ui::parseSets(script.sets)) {
    try {
      v.scene = applySetting(v.scene, name, value);
    } catch (const SceneError& e) {
      std::vector<std::string> problems;
      for (const std::string& problem : e.problems()) problems.push_back("--set " + problem);
      throw SceneError(problems);
    }
  }
  v.orbit = Orbit::from(v.scene.camera);
  return v;
}

// What a scripted run leaves: --save, --save-as, and a word about edits that were not saved.
void finish(Viewer& v, const ui::ScriptOptions& script, const std::string& saveAs, bool saveBack) {
  if (saveBack) v.save(v.path);
  if (!saveAs.empty()) v.save(saveAs);
  if (v.dirty() && saveAs.empty()) {
    std::fprintf(stderr, "lightpack view: %s has changes that were not saved (use --save or --save-as)\n",
                 v.path.c_str());
  }
  if (!v.status.empty() && script.frames > 0) std::printf("%s\n", v.status.c_str());
}

}  // namespace

int runViewer(const std::string& scenePath, const std::string& rendererName, const ui::ScriptOptions& script,
              const std::string& saveAs, bool saveBack) {
  Viewer v = loadViewer(scenePath, rendererName, script);
  ui::ToolWindow window("lightpack view: " + scenePath, {1280, 720}, script);
  // GL objects live inside the window's lifetime: declared after it, destroyed before it.
  std::unique_ptr<gl::Renderer> renderer;
  ui::SceneView view;
  constexpr float kPanel = 420;
  bool printed = false, asking = false, quit = false;

  while (!quit && window.beginFrame()) {
    const glm::ivec2 size = window.framebufferSize();
    handleMouse(v);
    // ImGui 1.86 indexes keys by the backend's key codes (GLFW here).
    if (ImGui::GetIO().KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_S)) v.save(v.path);
    ui::beginSidePanel("Lights", kPanel, size);
    lightPanel(v);
    ImGui::End();
    quit = unsavedChangesDialog(v, window, script.frames > 0, asking);
    const glm::ivec4 rect = ui::viewRectRightOf(kPanel, size);
    drawView(v, renderer, view, rect, size);
    if (script.printView && !printed) {
      ui::printView(rect, size, v.orbit.apply(v.scene.camera));
      printed = true;
    }
    window.endFrame();
  }
  finish(v, script, saveAs, saveBack);
  return ui::kSuccess;
}

}  // namespace lightpack::explore
