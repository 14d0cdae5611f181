#include "ui/image_text.hpp"

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace lightpack::ui {

// stb_easy_font gives the glyphs as axis-aligned quads, which are filled at kTextScale.
void drawText(Image& image, int x, int y, std::string text) {
  std::vector<char> quads(text.size() * 1024 + 1024);  // stb: about 270 bytes a character on average
  const int count = stb_easy_font_print(0, 0, text.data(), nullptr, quads.data(), static_cast<int>(quads.size()));
  for (int q = 0; q < count; ++q) {
    float corner[4][4];  // x, y, z, colour: four vertices, the first and third opposite corners
    std::memcpy(corner, quads.data() + static_cast<std::size_t>(q) * sizeof corner, sizeof corner);
    const int x0 = x + static_cast<int>(corner[0][0] * kTextScale), y0 = y + static_cast<int>(corner[0][1] * kTextScale);
    const int x1 = x + static_cast<int>(corner[2][0] * kTextScale), y1 = y + static_cast<int>(corner[2][1] * kTextScale);
    for (int py = std::max(y0, 0); py < std::min(y1, image.height); ++py) {
      for (int px = std::max(x0, 0); px < std::min(x1, image.width); ++px) std::fill_n(image.pixel(px, py), 3, 1.0f);
    }
  }
}

int textWidth(std::string text) { return stb_easy_font_width(text.data()) * kTextScale; }

}  // namespace lightpack::ui
