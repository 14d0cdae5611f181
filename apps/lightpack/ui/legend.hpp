// A legend for light-count heat maps: what the colours of `lightpack render --debug
// light-count --legend` mean, drawn into the picture itself.
#pragma once

#include "lightpack/image_io.hpp"

namespace lightpack::ui {

/// The legend's layout (docs/command-line.md): a dark box `kLegendMargin` pixels in from the
/// bottom-left corner holding a title, a colour bar of the heat map's own ramp (0 lights at its
/// left end, `maxCount` at its right) and the two counts under the bar's ends.
inline constexpr int kLegendMargin = 8;
inline constexpr int kLegendPadding = 6;
inline constexpr int kLegendBarWidth = 256;
inline constexpr int kLegendBarHeight = 12;

/// The smallest image a legend fits in.
inline constexpr int kLegendMinWidth = kLegendBarWidth + 2 * (kLegendMargin + kLegendPadding);
inline constexpr int kLegendMinHeight = 80;

/// Throws UsageError when an image of `size` is too small for the legend (checked before a render).
void checkLegendFits(int width, int height);

/// Draws the legend into `heatMap` (linear RGB, as Renderer::renderHeatMap returns it); needs a
/// current GL context (the bar is drawn by the heat map's shader). Throws UsageError when the
/// image is smaller than kLegendMinWidth × kLegendMinHeight.
void addHeatMapLegend(Image& heatMap, float maxCount);

}  // namespace lightpack::ui
