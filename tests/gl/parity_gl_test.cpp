// GPU = CPU: the shipped GLSL (lights.glsl + lighting.glsl) against the CPU reference
// (src/shading.cpp) on llvmpipe, over 200 random light sets of every type and option.
#include "gl_test.hpp"

#include "lightpack/gl/testing.hpp"

#include "lightpack/gl/light_uniforms.hpp"
#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/program.hpp"
#include "lightpack/light_manager.hpp"
#include "lightpack/shading.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace lightpack::testing {
namespace {

constexpr int kSize = 32;  // 32 x 32 fragments per light set
constexpr int kLightSets = 200;

struct Rng {
  std::mt19937 engine{1234567};
  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(engine); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine); }
  glm::vec3 vec(float lo, float hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
  glm::vec3 direction() {
    glm::vec3 v;
    do v = vec(-1, 1); while (glm::length(v) < 0.1f);
    return v;
  }
};

Light randomLight(Rng& rng) {
  Light light;
  switch (rng.integer(0, 2)) {
    case 0: light = Light::directional(rng.direction()); break;
    case 1: light = Light::point(rng.vec(-6, 6)); break;
    default:
      light = Light::spot(rng.vec(-6, 6), rng.direction()).withOuterAngle(rng.uniform(5, 90));
      if (rng.integer(0, 1)) light.innerAngle = rng.uniform(0, light.outerAngle);  // fade; else hard edge
  }
  light.color = rng.vec(0, 1);
  light.intensity = rng.uniform(0.5f, 4);
  if (light.isPositional()) {
    light.attenuation = {rng.uniform(0.2f, 1.5f), rng.uniform(0, 0.5f), rng.uniform(0, 0.3f)};
    if (rng.integer(0, 1)) {
      const float range = rng.uniform(2, 15);
      if (attenuationAt(light.attenuation, range) < 0.99f) light.range = range;
    }
  }
  return light;
}

// True where the lighting model itself is discontinuous or nearly so, so that a 1-ulp difference in an
// input flips the output: the specular gate at N.L = 0, and the 1e-4 cosine band of a hard
// edge (slope 1e4). Such fragments are regenerated; the unit tests cover those cases exactly.
bool illConditioned(const SurfacePoint& p, glm::vec3 eye, std::span<const PackedLight> lights) {
  const glm::vec3 N = safeNormalize(p.normal);
  for (const PackedLight& light : lights) {
    const glm::vec3 L = safeNormalize(glm::vec3(light.position) - light.position.w * p.position);
    if (std::abs(glm::dot(N, L)) < 1e-3f) return true;
    const float band = light.color.w - light.spotDirection.w;
    const float spotDot = glm::dot(-L, glm::vec3(light.spotDirection));
    if (band < 1e-2f && spotDot > light.spotDirection.w - 1e-3f && spotDot < light.color.w + 1e-3f) return true;
  }
  (void)eye;
  return false;
}

TEST_F(GLTest, ParityGpuEqualsCpuReference) {
  Rng rng;
  LightManager manager;  // capacity 8: MAX_LIGHTS
  gl::Program program(gl::ProgramSources{"fullscreen.vert", "parity.frag", gl::lightDefines(manager), &testShaders()});
  gl::Framebuffer target({kSize, kSize});
  gl::VertexArray empty;
  double maxRelativeError = 0;
  long compared = 0;

  for (int set = 0; set < kLightSets; ++set) {
    // Cover 1..MAX_LIGHTS lights, in order first, then at random.
    const int count = set < manager.capacity() ? set + 1 : rng.integer(1, manager.capacity());
    LightManager lights(manager.capacity());
    std::vector<Light> scene;
    for (int i = 0; i < count; ++i) scene.push_back(randomLight(rng));
    for (const Light& l : scene) lights.add(l);
    const std::vector<PackedLight> packed = pack(scene);
    const glm::vec3 eye = rng.vec(-10, 10);
    const Material material = blinnPhong(rng.vec(0.2f, 1), rng.vec(0, 1), rng.uniform(1, 128));
    const glm::vec3 ambient = rng.vec(0, 0.2f);

    std::vector<float> positions, normals, texels;
    std::vector<SurfacePoint> points;
    for (int i = 0; i < kSize * kSize; ++i) {
      SurfacePoint p;
      do {
        p = SurfacePoint{rng.vec(-8, 8), rng.direction() * rng.uniform(0.5f, 2), rng.vec(0, 1)};
        if (i == 0 && scene[0].isPositional()) p.position = scene[0].position;  // exactly at a light
      } while (illConditioned(p, eye, packed) && !(i == 0 && scene[0].isPositional()));
      points.push_back(p);
      positions.insert(positions.end(), {p.position.x, p.position.y, p.position.z, 1});
      normals.insert(normals.end(), {p.normal.x, p.normal.y, p.normal.z, 0});
      texels.insert(texels.end(), {p.texel.x, p.texel.y, p.texel.z, 1});
    }
    gl::testing::FloatTexture2D positionTexture({kSize, kSize}, positions);
    gl::testing::FloatTexture2D normalTexture({kSize, kSize}, normals);
    gl::testing::FloatTexture2D texelTexture({kSize, kSize}, texels);
    positionTexture.bind(0);
    normalTexture.bind(1);
    texelTexture.bind(2);

    program.setUniform("positions", 0);
    program.setUniform("normals", 1);
    program.setUniform("texels", 2);
    program.setUniform("eyePos", eye);
    program.setUniform("ambient", ambient);
    program.setUniform("baseColor", material.baseColor);
    program.setUniform("specularColor", material.specularColor);
    program.setUniform("shininess", material.shininess);
    gl::setLightUniforms(lights, program);
    program.updateUniforms();

    target.bind();
    empty.bind();
    glDisable(GL_DEPTH_TEST);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    const std::vector<float> gpu = target.readRgba();

    for (int i = 0; i < kSize * kSize; ++i) {
      const glm::vec3 cpu = shade(points[static_cast<std::size_t>(i)], eye, material, ambient, packed);
      for (int c = 0; c < 3; ++c) {
        const float g = gpu[static_cast<std::size_t>(i * 4 + c)];
        const double scale = std::max(1.0, std::abs(double(cpu[c])));
        const double error = std::abs(double(g) - double(cpu[c])) / scale;
        maxRelativeError = std::max(maxRelativeError, error);
        ++compared;
        ASSERT_LE(error, 1e-4) << "light set " << set << ", fragment " << i << ", channel " << c << ": GPU " << g
                               << ", CPU " << cpu[c] << "; light 0: " << scene[0];
      }
    }
  }
  std::printf("parity: %ld channel values, %d light sets, max relative error %.3g\n", compared, kLightSets,
              maxRelativeError);
  RecordProperty("max_relative_error", std::to_string(maxRelativeError));
}

}  // namespace
}  // namespace lightpack::testing
