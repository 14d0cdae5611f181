// The lecture's two interactive tools and the scene viewer.
#pragma once

#include "ui/tool_window.hpp"

#include <string>

namespace lightpack::explore {

int runAttenuationExplorer(const ui::ScriptOptions& script);
int runSpotlightExplorer(const ui::ScriptOptions& script);
int runViewer(const std::string& scenePath, const std::string& renderer, const ui::ScriptOptions& script,
              const std::string& saveAs, bool save);

}  // namespace lightpack::explore
