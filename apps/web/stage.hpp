// One canvas showing one scene through the library's renderer: what every web page draws with.
// The picture is the desktop's: the renderer draws linear values into an RGBA32F target, and the
// presenter scales by the scene's exposure, tone-maps and sRGB-encodes them into the canvas.
#pragma once

#include "lightpack/gl/context.hpp"
#include "lightpack/gl/environment_maps.hpp"
#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/renderer.hpp"
#include "lightpack/gl/scene_view.hpp"
#include "lightpack/scene.hpp"
#include "lightpack/scene_assets.hpp"

#include <vector>
#include <memory>
#include <optional>
#include <span>
#include <string>

namespace lightpack::web {

class Stage {
 public:
  /// A WebGL 2 context on the canvas `selector` names (throws gl::ContextError without one).
  explicit Stage(const std::string& selector);

  /// Samples per pixel from now on: 1 or 4 (the default, as `lightpack render`'s), drawn as
  /// passes (gl::SampleMethod::Passes). Throws lightpack::Error for another count.
  void setSamples(int samples);
  static constexpr int kDefaultSamples = 4;
  /// Shows `scene` with `assets` through `renderer` ("auto", "forward", "clustered").
  void show(Scene scene, SceneAssets assets, const std::string& renderer = "auto");
  bool hasScene() const { return renderer_ != nullptr; }
  const Scene& scene() const { return scene_; }
  /// Replaces the scene's lights (validated by the renderer: throws lightpack::Error).
  void setLights(std::span<const Light> lights);
  /// Replaces the scene with `edited`, which differs only in its lights, camera, ambient, exposure,
  /// tone mapper or environment (what the pages edit): no reload, no recompile.
  void update(const Scene& edited);
  /// Turns the camera about its target: yaw about the up axis, pitch towards it (degrees, kept
  /// short of the poles), and the distance scaled by `zoom`.
  void orbit(float yawDegrees, float pitchDegrees, float zoom);
  /// Draws a frame into the whole canvas (`size` pixels).
  void draw(glm::ivec2 size);
  const char* rendererName() const;
  /// How long the environment the last show() filtered took on the GPU (0: none filtered, or
  /// one filtered before).
  double lastPrefilterMs() const { return lastPrefilterMs_; }
  /// Reads the environment's panorama again (a file of that name was replaced) and shows it.
  void reloadEnvironment();
  /// Why the scene's environment is not shown (a file that cannot be read, a browser without
  /// filtered float textures), or "".
  const std::string& environmentProblem() const { return environmentProblem_; }

 private:
  /// Lights the renderer with the scene's environment (none: the ambient light alone).
  void applyEnvironment();

  std::unique_ptr<gl::Context> context_;
  /// The maps shown and the panorama they are of (its path, or "neutral"): a slider's edit keeps
  /// them; another panorama gets its maps from ui::environmentMaps (by content).
  std::shared_ptr<const gl::EnvironmentMaps> shownMaps_;
  std::string shownPath_;
  /// The last few panoramas' maps, held so that switching back to one does not filter it again.
  static constexpr std::size_t kKeptEnvironments = 4;
  std::vector<std::shared_ptr<const gl::EnvironmentMaps>> recentMaps_;
  Scene scene_;
  SceneAssets assets_;
  std::unique_ptr<gl::Renderer> renderer_;
  gl::SceneView view_;
  double lastPrefilterMs_ = 0;
  std::string environmentProblem_;
};

}  // namespace lightpack::web
