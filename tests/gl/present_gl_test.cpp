// The GLSL of 8-bit output against the C++: tone mappers (tone_mapping.glsl = tone_mapping.hpp,
// whose published values tests/unit checks) and the heat map's ramp, against hand values.
#include "gl_test.hpp"

#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/program.hpp"
#include "lightpack/gl/testing.hpp"
#include "lightpack/tone_mapping.hpp"

#include <cmath>

namespace lightpack::testing {
namespace {

// Runs tone_map.frag over `colors` (one row) and returns what it wrote.
std::vector<glm::vec3> runShader(const std::vector<glm::vec3>& colors, int mapper, float exposure, float heatMax,
                                 const gl::ShaderLibrary& shaders) {
  std::vector<float> texels;
  for (const glm::vec3 c : colors) texels.insert(texels.end(), {c.r, c.g, c.b, 1});
  const glm::ivec2 size{static_cast<int>(colors.size()), 1};
  gl::testing::FloatTexture2D input(size, texels);
  gl::Program program(gl::ProgramSources{"fullscreen.vert", "tone_map.frag", {}, &shaders, false});
  gl::Framebuffer target(size);
  gl::VertexArray empty;
  input.bind(0);
  program.setUniform("colors", 0);
  program.setUniform("exposure", exposure);
  program.setUniform("mapper", mapper);
  program.setUniform("heatMax", heatMax);
  program.updateUniforms();
  target.bind();
  empty.bind();
  glDisable(GL_DEPTH_TEST);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  const Image out = target.readImage();
  std::vector<glm::vec3> result;
  for (int x = 0; x < size.x; ++x) result.emplace_back(out.pixel(x, 0)[0], out.pixel(x, 0)[1], out.pixel(x, 0)[2]);
  return result;
}

TEST_F(GLTest, ToneMappersInGlslEqualTheCpuReference) {
  const std::vector<glm::vec3> colors{glm::vec3(0), glm::vec3(0.18f), glm::vec3(1), glm::vec3(10), {2, 0.5f, 0.1f},
                                      {0.03f, 0.07f, 0.9f}, {40, 3, 0.2f}};
  for (const ToneMapper mapper : {ToneMapper::None, ToneMapper::PbrNeutral, ToneMapper::Aces}) {
    for (const float exposure : {0.0f, 1.5f, -2.0f}) {
      const auto gpu = runShader(colors, static_cast<int>(mapper), exposure, 0, testShaders());
      for (std::size_t i = 0; i < colors.size(); ++i) {
        const glm::vec3 cpu = toneMap(colors[i], exposure, mapper);
        for (int c = 0; c < 3; ++c) {
          EXPECT_NEAR(gpu[i][c], cpu[c], 1e-5f * std::max(1.0f, std::abs(cpu[c])))
              << toString(mapper) << ", exposure " << exposure << ", colour " << i << ", channel " << c;
        }
      }
    }
  }
}

TEST_F(GLTest, HeatMapRampHasItsStopsAQuarterApart) {
  // maxCount 8: 0 black, 2 blue (0, 0.1, 1), 4 green (0, 0.8, 0.1), 6 yellow (1, 0.9, 0), 8 and
  // beyond red; 3 halfway between blue and green. A largest count of 0 stays black (max(0, 1)).
  const auto gpu = runShader({glm::vec3(0), glm::vec3(2), glm::vec3(3), glm::vec3(4), glm::vec3(6), glm::vec3(8),
                                     glm::vec3(20)}, -1, 0, 8, testShaders());
  const glm::vec3 expected[] = {{0, 0, 0}, {0, 0.1f, 1}, {0, 0.45f, 0.55f}, {0, 0.8f, 0.1f}, {1, 0.9f, 0}, {1, 0, 0}, {1, 0, 0}};
  for (std::size_t i = 0; i < gpu.size(); ++i) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(gpu[i][c], expected[i][c], 1e-6f) << "sample " << i << ", channel " << c;
  }
  const auto zeroMax = runShader({glm::vec3(0)}, -1, 0, 0, testShaders());
  EXPECT_EQ(zeroMax[0], glm::vec3(0));
}

}  // namespace
}  // namespace lightpack::testing
