// The shadow-map debug view (render --debug shadow-maps, the viewer's "shadow maps"): every layer
// of a renderer's last frame as a contact sheet, one row per shadowed light, each labelled.
#pragma once

#include "lightpack/gl/renderer.hpp"
#include "lightpack/image_io.hpp"
#include "lightpack/shadows.hpp"

#include <span>
#include <string>

namespace lightpack::ui {

/// A layer's cell: at most this many pixels on a side (less for smaller maps) unless asked.
inline constexpr int kSheetCellSide = 256;
/// Pixels between cells and around the sheet.
inline constexpr int kSheetBorder = 4;

/// A row's label, over its cells: "light 2 point, 1024 px".
std::string shadowRowLabel(const ShadowMap& map, LightType type);
/// A cell's label, under its row's: "+X" … "-Z" (a cube face), "cascade 1" …, "" (a spot's one layer).
std::string shadowLayerLabel(const ShadowMap& map, int layer);

/// The last frame's shadow maps as one picture: a row per map (a spot's one layer, a point
/// light's six faces +X −X +Y −Y +Z −Z, a directional light's cascades nearest first), each
/// layer's used square in a cell `cellSide` pixels on a side (0: min(its resolution,
/// kSheetCellSide)) under two labels (shadowRowLabel, shadowLayerLabel), kSheetBorder pixels apart on a dark grey
/// sheet; grey from black (the layer's nearest depth) to white (its farthest; what nothing covers
/// is white too). `lights` are the renderer's. Empty (0 × 0) while no light casts a shadow.
Image shadowMapSheet(const gl::Renderer& renderer, std::span<const Light> lights, int cellSide = 0);

}  // namespace lightpack::ui
