// The lecture's two interactive tools: the attenuation and spotlight explorers.
#pragma once

#include "ui/panels.hpp"
#include "lightpack/gl/scene_view.hpp"
#include "ui/show_options.hpp"
#include "ui/tool_window.hpp"

#include <functional>
#include <memory>
#include <string>

namespace lightpack::explore {

/// An explorer's 3D view: a small scene of built-in meshes lit by the one light being explored,
/// drawn right of the control panel through the library's forward renderer.
class ExplorerStage {
 public:
  explicit ExplorerStage(Scene scene);
  /// The end of a frame: `light` alone lights the scene, --print-view prints once, the frame ends.
  void finishFrame(ui::ToolWindow& window, const Light& light, float panelWidth, const ui::ScriptOptions& script);

 private:
  Scene scene_;
  SceneAssets assets_;
  std::unique_ptr<gl::Renderer> renderer_;
  gl::SceneView view_;
  bool printed_ = false;
};

/// The light the explorer starts with: `light`, or lightpack::Error (bad input) naming the
/// broken rule when the --set values made it invalid.
const Light& requireValidStart(const Light& light);

/// Sliders may pass through invalid values (all attenuation terms 0, a range inside the clamp):
/// `candidate` replaces `shown` only when valid; otherwise the message shows under the controls.
void showIfValid(const Light& candidate, Light& shown);

/// A design panel's "solve" button: runs `solve` when pressed; its lightpack::Error's message
/// (or "" when it succeeds) goes to `error`.
void solveButton(const std::function<void()>& solve, std::string& error);
/// Under a design panel: the solver's message in red, or a note that the sliders have moved since.
void showDesignStatus(const std::string& error, bool changedSince);

int runAttenuationExplorer(const ui::ScriptOptions& script);
int runSpotlightExplorer(const ui::ScriptOptions& script);
}  // namespace lightpack::explore
