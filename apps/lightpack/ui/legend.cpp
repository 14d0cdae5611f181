#include "legend.hpp"

#include "exit_codes.hpp"

#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/presenter.hpp"

#include <fmt/format.h>
#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

namespace lightpack::ui {

namespace {

// stb_easy_font's glyphs are 7 units high (with descenders, 9).
constexpr int kTextHeight = 9 * kLegendTextScale;

// Writes `text` in white with its top-left corner at (x, y) (image pixels, y down): stb_easy_font
// gives the glyphs as axis-aligned quads, which are filled at kLegendTextScale.
void drawText(Image& image, int x, int y, std::string text) {
  std::vector<char> quads(text.size() * 1024 + 1024);  // stb: about 270 bytes a character on average
  const int count = stb_easy_font_print(0, 0, text.data(), nullptr, quads.data(), static_cast<int>(quads.size()));
  for (int q = 0; q < count; ++q) {
    float corner[4][4];  // x, y, z, colour: four vertices, the first and third opposite corners
    std::memcpy(corner, quads.data() + static_cast<std::size_t>(q) * sizeof corner, sizeof corner);
    const int x0 = x + static_cast<int>(corner[0][0] * kLegendTextScale), y0 = y + static_cast<int>(corner[0][1] * kLegendTextScale);
    const int x1 = x + static_cast<int>(corner[2][0] * kLegendTextScale), y1 = y + static_cast<int>(corner[2][1] * kLegendTextScale);
    for (int py = std::max(y0, 0); py < std::min(y1, image.height); ++py) {
      for (int px = std::max(x0, 0); px < std::min(x1, image.width); ++px) std::fill_n(image.pixel(px, py), 3, 1.0f);
    }
  }
}

int textWidth(std::string text) { return stb_easy_font_width(text.data()) * kLegendTextScale; }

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
