#include "legend.hpp"

#include "exit_codes.hpp"
#include "image_text.hpp"

#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/presenter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

namespace lightpack::ui {

namespace {

// The heat map's ramp as an image: drawn by the same shader as the map, so the bar cannot
// disagree with the colours it explains.
Image rampImage(float maxCount) {
  gl::Framebuffer target({kLegendBarWidth, kLegendBarHeight});
  target.bind();
  gl::ImagePresenter presenter;
  presenter.drawHeatMapRamp({0, 0, kLegendBarWidth, kLegendBarHeight}, maxCount, /*linear=*/true);
  Image ramp = target.readImage();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return ramp;
}

}  // namespace

void checkLegendFits(int width, int height) {
  if (width < kLegendMinWidth || height < kLegendMinHeight) {
    throw UsageError(fmt::format("--legend needs an image of at least {}x{} (this one is {}x{})", kLegendMinWidth,
                                 kLegendMinHeight, width, height));
  }
}

void addHeatMapLegend(Image& heatMap, float maxCount) {
  checkLegendFits(heatMap.width, heatMap.height);
  const int boxWidth = kLegendBarWidth + 2 * kLegendPadding;
  const int boxHeight = 2 * kLegendPadding + kTextHeight + 4 + kLegendBarHeight + 4 + kTextHeight;
  const int left = kLegendMargin, top = heatMap.height - kLegendMargin - boxHeight;
  for (int y = top; y < top + boxHeight; ++y) {
    for (int x = left; x < left + boxWidth; ++x) {
      float* p = heatMap.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] *= 0.15f;  // dimmed, so the text reads on any colour
    }
  }
  const int barLeft = left + kLegendPadding, barTop = top + kLegendPadding + kTextHeight + 4;
  drawText(heatMap, barLeft, top + kLegendPadding, "lights evaluated per pixel");
  const Image ramp = rampImage(maxCount);
  for (int y = 0; y < kLegendBarHeight; ++y) {
    std::memcpy(heatMap.pixel(barLeft, barTop + y), ramp.pixel(0, y), sizeof(float) * 4 * kLegendBarWidth);
  }
  const int labelTop = barTop + kLegendBarHeight + 4;
  const std::string most = fmt::format("{:g}", static_cast<double>(std::max(maxCount, 1.0f)));
  drawText(heatMap, barLeft, labelTop, "0");
  drawText(heatMap, barLeft + kLegendBarWidth - textWidth(most), labelTop, most);
}

}  // namespace lightpack::ui
