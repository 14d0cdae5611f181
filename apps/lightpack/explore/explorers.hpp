// The lecture's two interactive tools and the scene viewer.
#pragma once

#include "ui/tool_window.hpp"

#include <string>

namespace lightpack::explore {

/// The end of an explorer's frame: `light` alone lights `scene` in the 3D view right of the
/// control panel (through the library's renderer), --print-view prints once, the frame ends.
void finishExplorerFrame(ui::ToolWindow& window, ui::SceneView& view, gl::Renderer& renderer, Scene& scene,
                         const Light& light, float panelWidth, const ui::ScriptOptions& script, bool& printed);

int runAttenuationExplorer(const ui::ScriptOptions& script);
int runSpotlightExplorer(const ui::ScriptOptions& script);
int runViewer(const std::string& scenePath, const std::string& renderer, const ui::ScriptOptions& script,
              const std::string& saveAs, bool save);

}  // namespace lightpack::explore
