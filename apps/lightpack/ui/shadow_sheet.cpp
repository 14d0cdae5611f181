#include "ui/shadow_sheet.hpp"

#include <algorithm>

namespace lightpack::ui {

namespace {

// Copies the used square of `layer` (its bottom-left `used` texels) into `sheet` at cell
// (column, row), resampled to `cell` pixels and stretched between its nearest and farthest depth.
void placeLayer(const Image& layer, int used, Image& sheet, int column, int row, int cell) {
  float nearest = 1, farthest = 0;
  for (int y = layer.height - used; y < layer.height; ++y) {
    for (int x = 0; x < used; ++x) {
      const float d = layer.pixel(x, y)[0];
      if (d < 1) nearest = std::min(nearest, d), farthest = std::max(farthest, d);
    }
  }
  const float span = farthest > nearest ? farthest - nearest : 1;
  for (int y = 0; y < cell; ++y) {
    for (int x = 0; x < cell; ++x) {
      const int sx = x * used / cell, sy = layer.height - used + y * used / cell;  // image rows: top first
      const float d = layer.pixel(sx, sy)[0];
      const float grey = d >= 1 ? 1 : std::clamp((d - nearest) / span, 0.0f, 1.0f);
      float* out = sheet.pixel(column * cell + x, row * cell + y);
      out[0] = out[1] = out[2] = grey;
      out[3] = 1;
    }
  }
}

}  // namespace

Image shadowMapSheet(const gl::Renderer& renderer, int cellSide) {
  const ShadowPlan* plan = renderer.shadowPlan();
  if (!plan || plan->maps.empty()) return Image{0, 0, {}};
  const std::vector<Image> layers = renderer.shadowMapLayers();
  std::size_t columns = 0;
  int largest = 0;
  for (const ShadowMap& map : plan->maps) {
    columns = std::max(columns, map.viewProjections.size());
    largest = std::max(largest, map.resolution);
  }
  const int cell = cellSide > 0 ? cellSide : largest;
  const int rows = static_cast<int>(plan->maps.size());
  Image sheet{static_cast<int>(columns) * cell, rows * cell,
              std::vector<float>(columns * static_cast<std::size_t>(cell) * static_cast<std::size_t>(rows * cell) * 4, 0.0f)};
  for (int row = 0; row < rows; ++row) {
    const ShadowMap& map = plan->maps[static_cast<std::size_t>(row)];
    for (std::size_t i = 0; i < map.viewProjections.size(); ++i) {
      const Image& layer = layers.at(static_cast<std::size_t>(map.firstLayer) + i);
      placeLayer(layer, map.resolution, sheet, static_cast<int>(i), row, cell);
    }
  }
  return sheet;
}

}  // namespace lightpack::ui
