// lightpack view SCENE: the scene in a window with an orbit camera, every light and material
// editable live (view/viewer_panels.cpp), gizmos for the lights, and the scene saved back to
// its file (only the bytes of what changed) or to another. Quitting with unsaved changes asks
// first; a scripted run says what it did not save.
#include "view/viewer_state.hpp"

#include "ui/environment_light.hpp"
#include "ui/exit_codes.hpp"
#include "ui/shadow_sheet.hpp"

#include "lightpack/error.hpp"
#include "lightpack/file_io.hpp"
#include "lightpack/gltf.hpp"
#include "lightpack/scene_io.hpp"

#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace lightpack::view {

void Viewer::ensureRenderer(std::unique_ptr<gl::Renderer>& renderer) {
  const gl::RendererKind wanted = gl::rendererKindFor(options.renderer, scene.lights.size());
  if (!renderer || wanted != kind) {
    renderer = gl::makeRenderer(wanted, scene, assets);
    kind = wanted;
  }
}

void Viewer::showEnvironment(gl::Renderer& renderer, std::optional<SceneEnvironment>& wanted) {
  if (!wanted) {
    renderer.setEnvironment(nullptr);
    return;
  }
  if (!environment || environmentFile != wanted->file) {
    try {
      environment = ui::environmentMaps(*wanted, scene.baseDir);
      environmentFile = wanted->file;
    } catch (const Error& e) {
      status = e.what();  // a panorama that cannot be read: say so, and go back to what was shown
      if (environment) {
        wanted->file = environmentFile;
      } else {
        wanted.reset();
        renderer.setEnvironment(nullptr);
        return;
      }
    }
  }
  renderer.setEnvironment(environment, wanted->intensity, wanted->rotation, wanted->background);
}

void Viewer::save(const std::string& target) {
  if (isGltfPath(path())) {  // its meshes live in the glTF file; lightpack writes scene JSON only
    status = "glTF scenes are shown read-only here; use lightpack convert to write glTF";
    return;
  }
  try {
    const std::filesystem::path folder = std::filesystem::path(target).parent_path();
    const Scene written = std::filesystem::equivalent(folder.empty() ? "." : folder, saved.baseDir.empty() ? "." : saved.baseDir)
                              ? scene
                              : rebased(scene, folder);
    const std::string text = updateSceneJson(savedText, saved, written);
    writeText(target, text);
    if (target == path()) savedText = text, saved = scene;
    status = "saved " + target;
  } catch (const Error& e) {
    status = fmt::format("not saved: {}", e.what());
  }
}

void Viewer::showVariant(const std::string& name) {
  for (Scene* s : {&scene, &saved}) {
    for (std::size_t i = 0; i < s->objects.size() && i < fileMaterials.size(); ++i) s->objects[i].material = fileMaterials[i];
    if (!name.empty()) ui::applyVariant(*s, name);
  }
  variant = name;
  objectsChanged = true;
}

void Viewer::select(int index) {
  selected = index;
  if (index >= 0) draft = scene.lights[static_cast<std::size_t>(index)];
  draftProblem.clear();
}

namespace {

// Orbit (left drag), pan (right or middle drag), zoom (wheel), unless ImGui has the mouse.
void handleMouse(Viewer& v) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse) return;
  // 0.01 radian a pixel; a pan moves the target 1/500 of the distance a pixel.
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) v.orbit.turn(-io.MouseDelta.x * 0.01f, io.MouseDelta.y * 0.01f);
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle)) {
    v.orbit.pan(glm::vec2(-io.MouseDelta.x, io.MouseDelta.y) * 0.002f);
  }
  v.orbit.zoom(std::pow(0.9f, io.MouseWheel));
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
    ImGui::Text("%s has unsaved changes.", v.path().c_str());
    if (ImGui::Button("save and quit")) v.save(v.path()), quit = true;
    ImGui::SameLine();
    if (ImGui::Button("quit without saving")) quit = true;
    ImGui::SameLine();
    if (ImGui::Button("cancel")) asking = false, ImGui::CloseCurrentPopup();
    if (quit) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  return quit;
}

// The last frame's shadow maps over the 3D view (ui::shadowMapSheet) of `lights`, the renderer's.
void drawShadowMaps(Viewer& v, const gl::Renderer& renderer, std::span<const Light> lights, gl::SceneView& view,
                    glm::ivec4 rect) {
  const ShadowPlan* plan = renderer.shadowPlan();
  if (!plan || plan->maps.empty()) {
    v.shadowSummary = "(no light casts a shadow)";
    return;
  }
  v.shadowSummary = fmt::format("{} maps, {} layers of {}²", plan->maps.size(), plan->layers, plan->layerSize);
  view.drawPicture(ui::shadowMapSheet(renderer, lights), rect);
}

// The 3D view right of the panel: the scene (or its heat map) with the shown lights, and gizmos.
void drawView(Viewer& v, std::unique_ptr<gl::Renderer>& renderer, gl::SceneView& view, glm::ivec4 rect,
              glm::ivec2 window) {
  std::vector<Light> shown = v.scene.lights;
  if (v.solo && v.selected >= 0) shown = {v.scene.lights[static_cast<std::size_t>(v.selected)]};
  const bool rig = isUnlit(v.scene) && (!v.rigLights.empty() || v.rigEnvironment);
  if (v.objectsChanged) renderer.reset(), v.objectsChanged = false;  // objects keep their materials in the renderer
  v.ensureRenderer(renderer);
  v.showEnvironment(*renderer, rig ? v.rigEnvironment : v.scene.environment);
  if (v.materialsChanged) renderer->setMaterials(v.scene.materials), v.materialsChanged = false;
  const std::vector<Light>& lit = rig ? v.rigLights : shown;
  renderer->setLights(lit);
  renderer->setAmbient(rig ? v.rigAmbient : v.scene.ambient);
  const Camera camera = v.orbit.apply(v.scene.camera);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  if (v.heatMap) view.drawLightCounts(*renderer, camera, rect, 16);
  else view.draw(*renderer, camera, rect, v.scene.exposure, v.scene.toneMap);
  if (v.shadowMaps) drawShadowMaps(v, *renderer, lit, view, rect);
  drawGizmos(v, camera, rect, window);
}

// Each --set NAME=VALUE of the script, applied through the scene reader: a NAME the scene does
// not have is a usage error (exit 2), a value that breaks a rule is bad input (exit 1).
void applySets(Viewer& v, const ui::ScriptOptions& script) {
  for (const auto& [name, value] : ui::parseSets(script.sets)) {
    try {
      v.scene = applySetting(v.scene, name, value);
    } catch (const UnknownSettingError& e) {
      throw ui::UsageError(fmt::format("--set {}", e.what()));
    } catch (const SceneError& e) {
      std::string message = "--set " + e.problems().front();
      for (std::size_t i = 1; i < e.problems().size(); ++i) message += "\n--set " + e.problems()[i];
      throw Error(message);
    }
  }
}

// The scene file with the script's --set edits applied; the default rig ready for an unlit scene.
Viewer loadViewer(const ViewerOptions& options, const ui::ScriptOptions& script) {
  Viewer v;
  v.options = options;
  v.shadowMaps = options.shadowMaps;
  ui::ShowOptions show = options.show;
  show.variant.reset();  // shown below, over the file's own materials, which the viewer keeps
  LoadedScene loaded = ui::loadToShow(options.scene, show);
  v.saved = std::move(loaded.scene);
  for (const SceneObject& object : v.saved.objects) v.fileMaterials.push_back(object.material);
  v.savedText = readFileCapped({options.scene, std::max(kMaxSceneFileBytes, kMaxGltfFileBytes), "scene file"});  // it just loaded
  v.assets = std::move(loaded.assets);
  v.scene = v.saved;
  if (options.show.variant) v.showVariant(*options.show.variant);
  applySets(v, script);
  Scene rig = v.scene;
  if (ui::lightWithDefaultRig(rig, options.show, options.scene, "lightpack view")) {
    v.rigLights = rig.lights;
    v.rigAmbient = rig.ambient;
    v.rigEnvironment = rig.environment;
  }
  if (options.select >= 0) {
    if (options.select >= static_cast<int>(v.scene.lights.size())) {
      throw ui::UsageError(fmt::format("--select {}: the scene has {} light{}", options.select, v.scene.lights.size(),
                                       v.scene.lights.size() == 1 ? "" : "s"));
    }
    v.select(options.select);
  }
  v.orbit = Orbit::from(v.scene.camera);
  return v;
}

// What a scripted run leaves: --save, --save-as, and a word about edits that were not saved.
void finish(Viewer& v, const ui::ScriptOptions& script) {
  if (v.options.save) v.save(v.path());
  if (!v.options.saveAs.empty()) v.save(v.options.saveAs);
  if (v.dirty() && v.options.saveAs.empty()) {
    std::fprintf(stderr, "lightpack view: %s has changes that were not saved (use --save or --save-as)\n",
                 v.path().c_str());
  }
  if (!v.status.empty() && script.frames > 0) std::printf("%s\n", v.status.c_str());
  if (v.status.rfind("not saved", 0) == 0) throw Error(v.status);
}

}  // namespace

int runViewer(const ViewerOptions& options, const ui::ScriptOptions& script) {
  Viewer v = loadViewer(options, script);
  ui::ToolWindow window("lightpack view: " + options.scene, {1280, 720}, script);
  // GL objects live inside the window's lifetime: declared after it, destroyed before it.
  std::unique_ptr<gl::Renderer> renderer;
  gl::SceneView view;
  // The environment's maps go with the other GL objects, before the window's context.
  struct ReleaseEnvironment {
    Viewer& viewer;
    ~ReleaseEnvironment() { viewer.environment.reset(); }
  } releaseEnvironment{v};
  ui::checkSamples(options.show.samples);
  view.setSamples(options.show.samples);
  constexpr float kPanel = 420;
  bool printed = false, asking = false, quit = false;

  while (!quit && window.beginFrame()) {
    const glm::ivec2 size = window.framebufferSize();
    handleMouse(v);
    // ImGui 1.86 indexes keys by the backend's key codes (GLFW here).
    if (ImGui::GetIO().KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_S)) v.save(v.path());
    ui::beginSidePanel("Lights", kPanel, size);
    viewerPanel(v);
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
  finish(v, script);
  return ui::kSuccess;
}

}  // namespace lightpack::view
