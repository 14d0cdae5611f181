// Prints the packed vec4s the shader receives for the lecture's assignment: four lights of
// different colours, each with attenuation.
#include "lightpack/light_manager.hpp"

#include <cstdio>

int main() {
  using lightpack::Light;
  lightpack::LightManager lights;
  lights.add(Light::point({-3, 1.5f, -3}).withColor({1, 0.15f, 0.1f}).withIntensity(3).withAttenuation(1, 0.22f, 0.2f));
  lights.add(Light::point({3, 1.5f, -3}).withColor({0.1f, 1, 0.2f}).withIntensity(3).withAttenuation(1, 0.22f, 0.2f));
  lights.add(Light::point({3, 1.5f, 3}).withColor({0.15f, 0.3f, 1}).withIntensity(3).withAttenuation(1, 0.22f, 0.2f));
  lights.add(Light::point({-3, 1.5f, 3}).withColor({1, 0.8f, 0.1f}).withIntensity(3).withAttenuation(1, 0.22f, 0.2f));
  std::printf("MAX_LIGHTS %d, lightCount %d\n", lights.capacity(), lights.lightCount());
  const char* names[] = {"lightPositions", "lightColors", "spotlightDirections", "lightAttenuations"};
  for (int a = 0; a < lightpack::kLightArrayCount; ++a) {
    const auto values = lights.array(static_cast<lightpack::LightArray>(a));
    for (int i = 0; i < lights.lightCount(); ++i) {
      const auto& v = values[static_cast<std::size_t>(i)];
      std::printf("%s[%d] = (%g, %g, %g, %g)\n", names[a], i, v.x, v.y, v.z, v.w);
    }
  }
}
