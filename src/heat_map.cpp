#include "lightpack/heat_map.hpp"

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>

namespace lightpack {

Image heatMap(const Image& counts, float maxCountValue) {
  // Ramp stops, as linear RGB: black, blue, green, yellow, red.
  const glm::vec3 stops[] = {{0, 0, 0}, {0, 0.1f, 1}, {0, 0.8f, 0.1f}, {1, 0.9f, 0}, {1, 0, 0}};
  constexpr int last = 4;
  Image out{counts.width, counts.height, std::vector<float>(counts.rgba.size(), 1.0f)};
  for (std::size_t p = 0; p < counts.rgba.size(); p += 4) {
    const float t = maxCountValue > 0 ? std::clamp(counts.rgba[p] / maxCountValue, 0.0f, 1.0f) * last : 0;
    const int i = std::min(static_cast<int>(std::floor(t)), last - 1);
    const glm::vec3 c = glm::mix(stops[i], stops[i + 1], t - static_cast<float>(i));
    out.rgba[p] = c.x;
    out.rgba[p + 1] = c.y;
    out.rgba[p + 2] = c.z;
  }
  return out;
}

float maxCount(const Image& counts) {
  float m = 0;
  for (std::size_t p = 0; p < counts.rgba.size(); p += 4) m = std::max(m, counts.rgba[p]);
  return m;
}

}  // namespace lightpack
