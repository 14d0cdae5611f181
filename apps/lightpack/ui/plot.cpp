#include "ui/plot.hpp"

#include "lightpack/file_io.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace lightpack::ui {

float niceStep(float rough) {
  const float magnitude = std::pow(10.0f, std::floor(std::log10(rough)));
  for (const float m : {1.0f, 2.0f, 2.5f, 5.0f}) {
    if (m * magnitude >= rough) return m * magnitude;
  }
  return 10 * magnitude;
}

void plot(const char* id, const std::vector<float>& xs, const std::vector<Curve>& curves, float yMax,
          const std::vector<Marker>& markers, ImVec2 size, const char* xLabel) {
  ImGui::PushID(id);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float left = 34, bottom = 18;
  const ImVec2 lo{origin.x + left, origin.y + size.y - bottom}, hi{origin.x + size.x - 6, origin.y + 6};
  draw->AddRectFilled(origin, {origin.x + size.x, origin.y + size.y}, IM_COL32(25, 25, 30, 255));
  const float x0 = xs.front(), x1 = xs.back();
  auto at = [&](float x, float y) {
    return ImVec2{lo.x + (x - x0) / (x1 - x0) * (hi.x - lo.x), lo.y + std::clamp(y / yMax, 0.0f, 1.0f) * (hi.y - lo.y)};
  };
  const float step = niceStep(yMax / 4);
  for (float y = 0; y <= yMax * 1.0001f; y += step) {  // horizontal grid at round numbers
    draw->AddLine(at(x0, y), at(x1, y), IM_COL32(60, 60, 70, 255));
    draw->AddText({origin.x + 2, at(x0, y).y - 7}, IM_COL32(160, 160, 160, 255), fmt::format("{:g}", y).c_str());
  }
  for (std::size_t i = 0; i < markers.size(); ++i) {  // labels stacked so that they never overlap
    const Marker& m = markers[i];
    draw->AddLine(at(m.x, 0), at(m.x, yMax), IM_COL32(200, 200, 90, 200));
    draw->AddText({at(m.x, yMax).x + 3, hi.y + 14.0f * static_cast<float>(i)}, IM_COL32(200, 200, 90, 255), m.label.c_str());
  }
  for (const Curve& c : curves) {
    for (std::size_t i = 1; i < xs.size(); ++i) {
      if (c.dashed && i % 4 < 2) continue;
      draw->AddLine(at(xs[i - 1], c.values[i - 1]), at(xs[i], c.values[i]), c.color, 2.0f);
    }
  }
  draw->AddText({lo.x, lo.y + 2}, IM_COL32(160, 160, 160, 255), fmt::format("{:g}", x0).c_str());
  const std::string end = fmt::format("{:g} {}", x1, xLabel);
  draw->AddText({hi.x - ImGui::CalcTextSize(end.c_str()).x, lo.y + 2}, IM_COL32(160, 160, 160, 255), end.c_str());
  ImGui::Dummy(size);
  for (const Curve& c : curves) {  // legend
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(c.color), "%s %s", c.dashed ? "- -" : "---", c.name.c_str());
    ImGui::SameLine();
  }
  ImGui::NewLine();
  ImGui::PopID();
}

void writeCsv(const std::string& path, const std::string& xName, const std::vector<float>& xs,
              const std::vector<Curve>& curves) {
  std::string text = xName;
  for (const Curve& c : curves) text += "," + c.name;
  text += "\n";
  for (std::size_t i = 0; i < xs.size(); ++i) {
    text += fmt::format("{}", xs[i]);  // shortest form that reads back to the same float
    for (const Curve& c : curves) text += fmt::format(",{}", c.values[i]);
    text += "\n";
  }
  writeText(path, text);
}

}  // namespace lightpack::ui
