// The tools' window layout and the widgets they share: a fixed control panel at the left, the
// 3D view right of it, and what the shader receives for a light.
#pragma once

#include "lightpack/packing.hpp"

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

namespace lightpack::ui {

/// Begins the tools' fixed control panel: an ImGui window at the left edge, full height (pair it
/// with ImGui::End()).
void beginSidePanel(const char* title, float width, glm::ivec2 window);

/// The window right of a control panel `panelWidth` pixels wide: where the tools' 3D view goes.
glm::ivec4 viewRectRightOf(float panelWidth, glm::ivec2 window);

/// The four vec4 of the uniform arrays the shader receives for `light`, as ImGui text.
void showPackedLight(const PackedLight& light);

}  // namespace lightpack::ui
