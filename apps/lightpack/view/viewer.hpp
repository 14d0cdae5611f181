// `lightpack view`: a scene in a window with an orbit camera, every light and material editable,
// saved back byte for byte (docs/command-line.md#windowed-tools).
#pragma once

#include "ui/script_options.hpp"
#include "ui/show_options.hpp"

#include <string>

namespace lightpack::view {

/// What `lightpack view` was asked to do.
/// What `lightpack view` was asked to do.
struct ViewerOptions {
  std::string scene;             ///< the scene or glTF file
  std::string renderer = "auto"; ///< a renderer name or "auto"
  std::string saveAs;            ///< --save-as: save the edited scene here when the window closes
  bool save = false;             ///< --save: save back to `scene` when the window closes
  int select = -1;               ///< --select N: light N starts selected (its editor open)
  ui::ShowOptions show;
  bool shadowMaps = false;       ///< --shadow-maps: start with the shadow maps' debug view
};
/// Opens the window and runs until it closes (or the script's frames are drawn); the exit code.
int runViewer(const ViewerOptions& options, const ui::ScriptOptions& script);

}  // namespace lightpack::view
