#include "bench/grid_scene.hpp"

#include <cmath>
#include <random>

namespace lightpack {

Scene makeGridScene(int lightCount, const GridOptions& options, std::uint32_t seed) {
  Scene scene;
  scene.camera.position = {0, 14, 22};
  scene.camera.target = {0, 0, 0};
  scene.camera.up = {0, 1, 0};
  scene.camera.fovY = 45;
  scene.camera.near = 0.1f;
  scene.camera.far = 200;
  scene.materials["ground"] = SceneMaterial{.material = options.shading == ShadingModel::Pbr
                                                           ? pbr(glm::vec3(0.8f), 0, 0.5f)
                                                           : blinnPhong(glm::vec3(0.8f), glm::vec3(0.2f), 32)};
  scene.lightFalloff = options.falloff;
  SceneObject ground;
  ground.mesh = "plane";
  ground.material = "ground";
  ground.scale = {60, 1, 60};
  scene.objects.push_back(ground);

  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(lightCount))));
  const float spacing = 60.0f / static_cast<float>(side);
  const float range = 1.5f * spacing;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> colour(0.3f, 1.0f);
  for (int k = 0; k < lightCount; ++k) {
    const float x = -30 + spacing * (static_cast<float>(k % side) + 0.5f);
    const float z = -30 + spacing * (static_cast<float>(k / side) + 0.5f);
    const float r = colour(rng), g = colour(rng), b = colour(rng);
    Light light = Light::point({x, 0.5f, z}).withColor({r, g, b}).withRange(range);
    if (options.falloff == LightFalloff::ConstantLinearQuadratic) light.withAttenuation(1, 0, 25 / (range * range));
    else light.withIntensity(range * range / 25);
    scene.lights.push_back(light);
  }
  return scene;
}

void animateGridLights(Scene& scene, const Scene& original, int frame) {
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(original.lights.size()))));
  const float radius = 0.05f * 60.0f / static_cast<float>(std::max(side, 1));
  for (std::size_t i = 0; i < original.lights.size(); ++i) {
    const float phase = static_cast<float>(frame) * 0.7f + static_cast<float>(i) * 0.37f;
    scene.lights[i].position = original.lights[i].position + radius * glm::vec3(std::cos(phase), 0, std::sin(phase));
  }
}

}  // namespace lightpack
