// The shadow-map debug view (render --debug shadow-maps, the viewer's "shadow maps"): every layer
// of a renderer's last frame, one row per shadowed light.
#pragma once

#include "lightpack/gl/renderer.hpp"
#include "lightpack/image_io.hpp"

namespace lightpack::ui {

/// The last frame's shadow maps as one picture: a row per map (a spot's one layer, a point
/// light's six faces +X −X +Y −Y +Z −Z, a directional light's cascades nearest first), each
/// layer's used square `cellSide` pixels on a side (0: its own resolution), grey from black
/// (the layer's nearest depth) to white (its farthest; what nothing covers is white too).
/// Empty (0 × 0) while no light casts a shadow.
Image shadowMapSheet(const gl::Renderer& renderer, int cellSide = 0);

}  // namespace lightpack::ui
