#include "lightpack/tone_mapping.hpp"

#include <glm/common.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace lightpack {

glm::vec3 toneMapPbrNeutral(glm::vec3 color) {
  constexpr float startCompression = 0.8f - 0.04f;
  constexpr float desaturation = 0.15f;
  const float x = std::min({color.r, color.g, color.b});
  const float offset = x < 0.08f ? x - 6.25f * x * x : 0.04f;
  color -= offset;
  const float peak = std::max({color.r, color.g, color.b});
  if (peak < startCompression) return color;
  constexpr float d = 1.0f - startCompression;
  const float newPeak = 1.0f - d * d / (peak + d - startCompression);
  color *= newPeak / peak;
  const float g = 1.0f - 1.0f / (desaturation * (peak - newPeak) + 1.0f);
  return glm::mix(color, glm::vec3(newPeak), g);
}

glm::vec3 toneMapAcesHill(glm::vec3 color) {
  // Columns, as GLSL's mat3 constructor takes them (the sample renderer's ACESInputMat / OutputMat).
  const glm::mat3 input(0.59719f, 0.07600f, 0.02840f, 0.35458f, 0.90834f, 0.13383f, 0.04823f, 0.01566f, 0.83777f);
  const glm::mat3 output(1.60475f, -0.10208f, -0.00327f, -0.53108f, 1.10813f, -0.07276f, -0.07367f, -0.00605f,
                         1.07602f);
  const glm::vec3 v = input * color;
  const glm::vec3 a = v * (v + 0.0245786f) - 0.000090537f;
  const glm::vec3 b = v * (0.983729f * v + 0.4329510f) + 0.238081f;
  return glm::clamp(output * (a / b), 0.0f, 1.0f);
}

glm::vec3 toneMap(glm::vec3 color, float exposureEV, ToneMapper mapper) {
  color *= std::exp2(exposureEV);
  switch (mapper) {
    case ToneMapper::None: return color;
    case ToneMapper::PbrNeutral: return toneMapPbrNeutral(color);
    case ToneMapper::Aces: return toneMapAcesHill(color);
  }
  return color;
}

Image toneMapped(Image linear, float exposureEV, ToneMapper mapper) {
  Image out = std::move(linear);
  if (exposureEV == 0 && mapper == ToneMapper::None) return out;
  for (std::size_t p = 0; p + 3 < out.rgba.size(); p += 4) {
    const glm::vec3 c = toneMap({out.rgba[p], out.rgba[p + 1], out.rgba[p + 2]}, exposureEV, mapper);
    out.rgba[p] = c.r;
    out.rgba[p + 1] = c.g;
    out.rgba[p + 2] = c.b;
  }
  return out;
}

}  // namespace lightpack
