#include "ui/shadow_sheet.hpp"

#include "ui/image_text.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace lightpack::ui {

namespace {

constexpr float kBackground = 0.12f;  // the borders and the label strips
// Above each row its light, above each cell its layer: two lines of text.
constexpr int kLabelHeight = 2 * kTextHeight + 3 * kSheetBorder;

// Copies the used square of `layer` (its bottom-left `used` texels) into `sheet` with its
// top-left corner at `at`, resampled to `cell` pixels and stretched between its nearest and
// farthest depth.
void placeLayer(const Image& layer, int used, Image& sheet, glm::ivec2 at, int cell) {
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
      float* out = sheet.pixel(at.x + x, at.y + y);
      out[0] = out[1] = out[2] = grey;
    }
  }
}

}  // namespace

std::string shadowRowLabel(const ShadowMap& map, LightType type) {
  return fmt::format("light {} {}, {} px", map.light, toString(type), map.resolution);  // stb_easy_font is ASCII
}

std::string shadowLayerLabel(const ShadowMap& map, int layer) {
  static const char* kFaces[] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
  if (map.kind == ShadowKind::Cube) return kFaces[layer];
  if (map.kind == ShadowKind::Cascades) return fmt::format("cascade {}", layer + 1);
  return "";
}

Image shadowMapSheet(const gl::Renderer& renderer, std::span<const Light> lights, int cellSide) {
  const ShadowPlan* plan = renderer.shadowPlan();
  if (!plan || plan->maps.empty()) return Image{0, 0, {}};
  const std::vector<Image> layers = renderer.shadowMapLayers();
  int columns = 0, largest = 0;
  for (const ShadowMap& map : plan->maps) {
    columns = std::max(columns, static_cast<int>(map.viewProjections.size()));
    largest = std::max(largest, map.resolution);
  }
  const int cell = cellSide > 0 ? cellSide : std::min(largest, kSheetCellSide);
  const int rows = static_cast<int>(plan->maps.size());
  const glm::ivec2 step{cell + kSheetBorder, kLabelHeight + cell};
  Image sheet{columns * step.x + kSheetBorder, rows * step.y + kSheetBorder, {}};
  sheet.rgba.assign(static_cast<std::size_t>(sheet.width) * static_cast<std::size_t>(sheet.height) * 4, kBackground);
  for (std::size_t p = 3; p < sheet.rgba.size(); p += 4) sheet.rgba[p] = 1;
  for (int row = 0; row < rows; ++row) {
    const ShadowMap& map = plan->maps[static_cast<std::size_t>(row)];
    drawText(sheet, kSheetBorder, row * step.y + kSheetBorder, shadowRowLabel(map, lights[static_cast<std::size_t>(map.light)].type));
    for (int i = 0; i < static_cast<int>(map.viewProjections.size()); ++i) {
      const glm::ivec2 corner{kSheetBorder + i * step.x, row * step.y};
      drawText(sheet, corner.x, corner.y + 2 * kSheetBorder + kTextHeight, shadowLayerLabel(map, i));
      const Image& layer = layers.at(static_cast<std::size_t>(map.firstLayer + i));
      placeLayer(layer, map.resolution, sheet, corner + glm::ivec2(0, kLabelHeight), cell);
    }
  }
  return sheet;
}

}  // namespace lightpack::ui
