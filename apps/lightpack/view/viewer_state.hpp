// The viewer's state (lightpack view): the scene as saved and as edited, the orbit camera, the
// selection, and what saving writes. Shared by the viewer's loop and its panels.
#pragma once

#include "view/viewer.hpp"

#include "ui/panels.hpp"
#include "lightpack/gl/scene_view.hpp"
#include "ui/settings.hpp"
#include "ui/tool_window.hpp"

#include "lightpack/gl/renderer.hpp"
#include "lightpack/orbit.hpp"
#include "lightpack/scene_assets.hpp"

#include <memory>
#include <optional>
#include <string>

namespace lightpack::view {

struct Viewer {
  ViewerOptions options;
  Scene saved;             // as last loaded or saved
  std::string savedText;   // the file's text then: saving edits its bytes, nothing else
  Scene scene;             // what is shown and edited
  SceneAssets assets;
  std::vector<Light> rigLights;  // the default rig, shown (never saved) while the scene has no light
  glm::vec3 rigAmbient{0};
  std::optional<SceneEnvironment> rigEnvironment;  // a glTF file's neutral studio, while it has no light
  std::shared_ptr<const gl::EnvironmentMaps> environment;  // the maps of environmentFile
  std::string environmentFile;
  std::string environmentDraft;  // the panorama typed into the environment panel
  gl::RendererKind kind{};
  Orbit orbit;
  int selected = -1;
  Light draft;             // the selected light being edited
  std::string draftProblem;
  std::string material;    // the material being edited ("": none)
  bool solo = false;
  bool heatMap = false;
  bool shadowMaps = false;    // the debug view of the shadow maps instead of the scene
  std::string shadowSummary;  // what that view shows ("3 maps, 11 layers")
  bool materialsChanged = false;
  std::vector<std::string> fileMaterials;  // each object's material as the file has it
  std::string variant;                     // the material variant shown ("": the file's defaults)
  bool objectsChanged = false;             // the objects' materials changed: the renderer is made again
  std::string saveAsPath;
  std::string status;

  const std::string& path() const { return options.scene; }
  bool dirty() const { return !(scene == saved); }
  /// The renderer for the current light count (auto: forward up to 8 lights, clustered above).
  void ensureRenderer(std::unique_ptr<gl::Renderer>& renderer);
  /// Lights `renderer` with `wanted` (the scene's environment or the rig's), prefiltering a
  /// panorama only when its file changes; one that cannot be read is named in the status line and
  /// `wanted` goes back to the file shown before (or to none).
  void showEnvironment(gl::Renderer& renderer, std::optional<SceneEnvironment>& wanted);
  /// Writes the edits into `target`'s text (only their bytes change); another folder gets its
  /// relative paths rebased. Failures become the status line.
  void save(const std::string& target);
  void select(int index);
  /// Shows the material variant `name` ("": the file's own materials), in `scene` and `saved`
  /// alike (a view choice, not an edit); an unknown name is a usage error.
  void showVariant(const std::string& name);
};

/// The side panel: the file, ambient, the light list and the selected light's editor, the
/// material editor, save and save-as.
void viewerPanel(Viewer& v);

/// Positions, directions and cones of the lights over the 3D view.
void drawGizmos(const Viewer& v, const Camera& camera, glm::ivec4 rect, glm::ivec2 window);

}  // namespace lightpack::view
