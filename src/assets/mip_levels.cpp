#include "lightpack/image_io.hpp"
#include "lightpack/parallel.hpp"
#include "lightpack/texture.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace lightpack {

namespace {

// sRGB bytes to 16-bit linear light and back: the 2×2 mean is taken in linear light, exactly
// enough that a flat colour keeps its byte (a mean of four equal values is that value).
struct SrgbTables {
  std::array<std::uint16_t, 256> toLinear{};
  std::vector<std::uint8_t> fromLinear = std::vector<std::uint8_t>(65536);
  SrgbTables() {
    for (int i = 0; i < 256; ++i) {
      const double c = i / 255.0;
      const double linear = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);  // IEC 61966-2-1
      toLinear[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(std::lround(linear * 65535));
    }
    for (int v = 0; v < 65536; ++v) fromLinear[static_cast<std::size_t>(v)] = linearToSrgb8(static_cast<float>(v) / 65535.0f);
  }
};

const SrgbTables& srgbTables() {
  static const SrgbTables tables;
  return tables;
}

// One level from the one above: (w, h) → (max(1, w / 2), max(1, h / 2)).
void halve(const std::uint8_t* above, int w, int h, std::uint8_t* below, bool srgb) {
  const int bw = std::max(1, w / 2), bh = std::max(1, h / 2);
  const SrgbTables& t = srgbTables();
  for (int y = 0; y < bh; ++y) {
    const int y0 = std::min(2 * y, h - 1), y1 = std::min(2 * y + 1, h - 1);
    for (int x = 0; x < bw; ++x) {
      const int x0 = std::min(2 * x, w - 1), x1 = std::min(2 * x + 1, w - 1);
      const std::uint8_t* texels[4] = {above + (static_cast<std::size_t>(y0) * w + x0) * 4, above + (static_cast<std::size_t>(y0) * w + x1) * 4,
                                       above + (static_cast<std::size_t>(y1) * w + x0) * 4, above + (static_cast<std::size_t>(y1) * w + x1) * 4};
      std::uint8_t* out = below + (static_cast<std::size_t>(y) * bw + x) * 4;
      for (int c = 0; c < 4; ++c) {
        if (srgb && c < 3) {
          unsigned sum = 0;
          for (const std::uint8_t* texel : texels) sum += t.toLinear[texel[c]];
          out[c] = t.fromLinear[(sum + 2) / 4];
        } else {
          unsigned sum = 0;
          for (const std::uint8_t* texel : texels) sum += texel[c];
          out[c] = static_cast<std::uint8_t>((sum + 2) / 4);
        }
      }
    }
  }
}

}  // namespace

std::vector<std::vector<std::uint8_t>> mipLevels(const TextureArrayData& array, bool srgb) {
  std::vector<std::vector<std::uint8_t>> levels;
  std::vector<std::pair<int, int>> sizes{{array.width, array.height}};
  while (sizes.back().first > 1 || sizes.back().second > 1) {
    const auto [w, h] = sizes.back();
    sizes.emplace_back(std::max(1, w / 2), std::max(1, h / 2));
    levels.emplace_back(static_cast<std::size_t>(sizes.back().first) * sizes.back().second * 4 * array.layers);
  }
  if (levels.empty()) return levels;
  srgbTables();  // made once, before the threads read it
  parallelFor(static_cast<std::size_t>(array.layers), [&](std::size_t layer) {
    for (std::size_t l = 0; l < levels.size(); ++l) {
      const auto [w, h] = sizes[l];
      const std::size_t aboveBytes = static_cast<std::size_t>(w) * h * 4;
      const std::size_t belowBytes = static_cast<std::size_t>(sizes[l + 1].first) * sizes[l + 1].second * 4;
      const std::uint8_t* above = (l == 0 ? array.rgba.data() : levels[l - 1].data()) + aboveBytes * layer;
      halve(above, w, h, levels[l].data() + belowBytes * layer, srgb);
    }
  });
  return levels;
}

}  // namespace lightpack
