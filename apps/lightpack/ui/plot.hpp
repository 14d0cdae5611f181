// Curves drawn with ImGui's draw list (Debian's ImGui 1.86 has no ImPlot), and their CSV.
#pragma once

#include "ui/settings.hpp"

#include <imgui.h>

#include <string>
#include <vector>

namespace lightpack::ui {

struct Curve {
  std::string name;  ///< legend and CSV header
  ImU32 color;
  std::vector<float> values;  ///< one per sample of x
  bool dashed = false;
};

/// The smallest of 1, 2, 2.5 and 5 times a power of ten that is at least `rough`: grid steps a
/// reader can add up (0.25, 0.5, 1; never 0.375).
float niceStep(float rough);


/// Draws `curves` over `xs` in a box `size` pixels large, y over [0, yMax], with vertical markers.
void plot(const char* id, const std::vector<float>& xs, const std::vector<Curve>& curves, float yMax,
          const std::vector<Marker>& markers, ImVec2 size, const char* xLabel);

/// Header "xName,curve1,curve2,..." then one row per sample; written atomically.
void writeCsv(const std::string& path, const std::string& xName, const std::vector<float>& xs,
              const std::vector<Curve>& curves);

}  // namespace lightpack::ui
