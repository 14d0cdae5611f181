// Text drawn into an Image (the heat map's legend, the shadow maps' labels): stb_easy_font's
// 7-pixel glyphs, scaled up.
#pragma once

#include "lightpack/image_io.hpp"

#include <string>

namespace lightpack::ui {

inline constexpr int kTextScale = 2;               // stb_easy_font's glyphs drawn at 2×
inline constexpr int kTextHeight = 9 * kTextScale;  // 7 units high, 9 with descenders

/// Writes `text` in white with its top-left corner at (x, y) (image pixels, y down), clipped to the image.
void drawText(Image& image, int x, int y, std::string text);
/// Pixels `text` takes across.
int textWidth(std::string text);

}  // namespace lightpack::ui
