// GPU = CPU: the shipped GLSL (lighting.glsl, pbr.glsl, and the two layouts' loops) against the
// CPU reference (src/lights/shading.cpp, src/lights/pbr.cpp) on llvmpipe, over 200 random light sets of every
// type and option, for each layout (uniform arrays, texel tables), falloff (the lecture's,
// glTF's) and model (Blinn-Phong, PBR with random materials).
#include "gl_test.hpp"

#include "lightpack/gl/light_uniforms.hpp"
#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/program.hpp"
#include "lightpack/gl/testing.hpp"
#include "lightpack/light_manager.hpp"
#include "lightpack/pbr.hpp"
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

Light randomLight(Rng& rng, LightFalloff falloff) {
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
  if (!light.isPositional()) return light;
  if (falloff == LightFalloff::ConstantLinearQuadratic) {
    light.attenuation = {rng.uniform(0.2f, 1.5f), rng.uniform(0, 0.5f), rng.uniform(0, 0.3f)};
  }
  if (rng.integer(0, 1)) {
    const float range = rng.uniform(falloff == LightFalloff::Gltf ? 0.5f : 2, 15);
    if (falloff == LightFalloff::Gltf || attenuationAt(light.attenuation, range) < 0.99f) light.range = range;
  }
  return light;
}

// True where the model itself is discontinuous or nearly so, so that a 1-ulp difference in an
// input flips the output: the specular gate at N.L = 0, the 1e-4 cosine band of a hard edge
// (slope 1e4), the inverse square law within the glTF falloff's 1e-2 floor on d, and the GGX peak
// of a smooth PBR surface (where d ln D / d(N.H) = 4 N.H (1 − α²) / f exceeds 30). Such fragments are drawn again;
// the unit tests cover those cases exactly.
bool illConditioned(const SurfacePoint& p, glm::vec3 eye, std::span<const PackedLight> lights, float roughness) {
  const glm::vec3 N = safeNormalize(p.normal), V = safeNormalize(eye - p.position);
  const float a2 = roughness * roughness * roughness * roughness;
  for (const PackedLight& light : lights) {
    const glm::vec3 toLight = glm::vec3(light.position) - light.position.w * p.position;
    const glm::vec3 L = safeNormalize(toLight);
    if (std::abs(glm::dot(N, L)) < 1e-3f) return true;
    const float band = light.color.w - light.spotDirection.w;
    const float spotDot = glm::dot(-L, glm::vec3(light.spotDirection));
    if (band < 1e-2f && spotDot > light.spotDirection.w - 1e-3f && spotDot < light.color.w + 1e-3f) return true;
    if (light.position.w > 0 && glm::length(toLight) < 0.02f) return true;
    const float NdotH = std::clamp(glm::dot(N, safeNormalize(L + V)), 0.0f, 1.0f);
    const float f = (1 - NdotH) * (1 + NdotH) + NdotH * NdotH * a2;
    if (4 * NdotH * (1 - a2) / std::max(f, 1e-30f) > 30) return true;
  }
  return false;
}

struct Variant {
  bool buffer;           // the buffer-texture layout (else the classic arrays)
  LightFalloff falloff;
  ShadingModel model;
};

std::string nameOf(const Variant& v) {
  return std::string(v.buffer ? "texeltables" : "uniformarrays") + "_" +
         (v.falloff == LightFalloff::Gltf ? "gltf" : "constlinquad") + "_" +
         (v.model == ShadingModel::Pbr ? "pbr" : "blinnphong");
}

class ParityGLTest : public GLTest, public ::testing::WithParamInterface<Variant> {};

// A random material of the variant's model; the PBR surface is its factors (the texel is the
// base colour's texture).
Material randomMaterial(Rng& rng, ShadingModel model) {
  if (model == ShadingModel::BlinnPhong) return blinnPhong(rng.vec(0.2f, 1), rng.vec(0, 1), rng.uniform(1, 128));
  const float metallic = rng.integer(0, 2) == 0 ? static_cast<float>(rng.integer(0, 1)) : rng.uniform(0, 1);
  Material m = pbr(rng.vec(0.05f, 1), metallic, rng.uniform(0.05f, 1));
  m.emissive = rng.vec(0, 0.2f);
  m.occlusionStrength = rng.uniform(0.2f, 1);  // used as the surface's occlusion here
  if (rng.integer(0, 1) == 1) {  // KHR_materials_ior and _specular half the time
    m.ior = rng.uniform(1, 3);
    m.specularWeight = rng.uniform(0, 1);
    m.specularTint = rng.vec(0, 2);
  }
  if (rng.integer(0, 1) == 1) {  // KHR_materials_clearcoat half the time
    m.clearcoat = rng.uniform(0, 1);
    m.clearcoatRoughness = rng.uniform(0.05f, 1);
  }
  return m;
}

// `coatNormal`: the clear coat's own normal (0: the fragment's).
glm::vec3 cpuShade(const Variant& v, const SurfacePoint& p, glm::vec3 eye, const Material& m, glm::vec3 coatNormal,
                   glm::vec3 ambient, std::span<const PackedLight> lights) {
  if (v.model == ShadingModel::BlinnPhong) return shade(p, eye, m, ambient, lights, v.falloff);
  PbrSurface s = untexturedSurface(m);
  s.baseColor *= p.texel;
  s.occlusion = m.occlusionStrength;
  s.clearcoatNormal = coatNormal;
  return shadePbr(p.position, p.normal, eye, s, ambient, lights, v.falloff);
}

void setMaterial(gl::Program& program, const Material& m) {
  program.setUniform("shadingModel", m.model == ShadingModel::Pbr ? 1 : 0);
  program.setUniform("baseColor", m.baseColor);
  program.setUniform("specularColor", m.specularColor);
  program.setUniform("shininess", m.shininess);
  program.setUniform("metallic", m.metallic);
  program.setUniform("roughness", m.roughness);
  program.setUniform("occlusion", m.occlusionStrength);
  program.setUniform("emissive", m.emissive);
  program.setUniform("f0Dielectric", glm::min(dielectricF0(m), glm::vec3(1)));
  program.setUniform("specularWeight", m.specularWeight);
  program.setUniform("clearcoat", glm::vec2(m.clearcoat, m.clearcoatRoughness));
}

TEST_P(ParityGLTest, GpuEqualsCpuReference) {
  const Variant variant = GetParam();
  Rng rng;
  LightManager manager(kDefaultMaxLights, variant.falloff);  // capacity 8: MAX_LIGHTS
  auto defines = gl::lightDefines(manager);
  if (variant.buffer) defines.emplace_back("LP_BUFFER_LAYOUT", "1");
  // Two programs: the one of every uncoated material, and (LP_CLEARCOAT) the coated materials' one.
  gl::Program plainProgram(gl::ProgramSources{"fullscreen.vert", "parity.frag", defines, &testShaders(), false});
  defines.emplace_back("LP_CLEARCOAT", "1");
  gl::Program coatedProgram(gl::ProgramSources{"fullscreen.vert", "parity.frag", defines, &testShaders(), false});
  gl::Framebuffer target({kSize, kSize});
  gl::TexelTable lightBuffer(GL_RGBA32F);
  gl::VertexArray empty;
  double maxRelativeError = 0;
  long compared = 0;

  for (int set = 0; set < kLightSets; ++set) {
    // Cover 1..MAX_LIGHTS lights, in order first, then at random.
    const int count = set < manager.capacity() ? set + 1 : rng.integer(1, manager.capacity());
    LightManager lights(manager.capacity(), variant.falloff);
    std::vector<Light> scene;
    for (int i = 0; i < count; ++i) scene.push_back(randomLight(rng, variant.falloff));
    for (const Light& l : scene) lights.add(l);
    const std::vector<PackedLight> packed = pack(scene, variant.falloff);
    const glm::vec3 eye = rng.vec(-10, 10);
    const Material material = randomMaterial(rng, variant.model);
    gl::Program& program = material.clearcoat > 0 ? coatedProgram : plainProgram;
    // The sharpest lobe decides which points sit too close to a highlight to compare.
    const float coatRoughness = material.clearcoat > 0 ? material.clearcoatRoughness : 1.0f;
    const float roughness = variant.model == ShadingModel::Pbr ? std::min(material.roughness, coatRoughness) : 1.0f;
    const glm::vec3 ambient = rng.vec(0, 0.2f);

    std::vector<float> positions, normals, texels;
    std::vector<SurfacePoint> points;
    for (int i = 0; i < kSize * kSize; ++i) {
      const bool atLight = i == 0 && scene[0].isPositional() && variant.falloff == LightFalloff::ConstantLinearQuadratic;
      SurfacePoint p;
      do {
        p = SurfacePoint{rng.vec(-8, 8), rng.direction() * rng.uniform(0.5f, 2), rng.vec(0, 1)};
        if (atLight) p.position = scene[0].position;  // exactly at a light
      } while (illConditioned(p, eye, packed, roughness) && !atLight);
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
    setMaterial(program, material);
    // Half the coats have a normal of their own (a clearcoat normal map's), anywhere on the sphere.
    const glm::vec3 coatNormal = material.clearcoat > 0 && rng.integer(0, 1) == 1 ? rng.direction() : glm::vec3(0);
    program.setUniform("clearcoatNormal", coatNormal);
    if (variant.buffer) {
      lightBuffer.upload(std::as_bytes(std::span(packed)));
      lightBuffer.bind(3);
      program.setUniform("lp_lightTexels", 3);
      program.setUniform("lightTotal", static_cast<int>(packed.size()));
    } else {
      gl::setLightUniforms(lights, program);
    }
    program.updateUniforms();

    target.bind();
    empty.bind();
    glDisable(GL_DEPTH_TEST);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    const std::vector<float> gpu = target.readRgba();

    // PBR's bound is wider: GGX's D from |N × H|² (float64-accurate at the peak, where 1 − (N·H)²
    // rounded GPU and CPU to the same wrong value) follows the 1e-7 differences of the two
    // sides' directions; near a roughness-0.1 highlight of 10 that is 6e-5 (1.1e-4 seen on
    // another compiler's draw of the random scenes).
    const double bound = variant.model == ShadingModel::Pbr ? 2e-4 : 1e-4;
    for (int i = 0; i < kSize * kSize; ++i) {
      const glm::vec3 cpu = cpuShade(variant, points[static_cast<std::size_t>(i)], eye, material, coatNormal, ambient, packed);
      for (int c = 0; c < 3; ++c) {
        const float g = gpu[static_cast<std::size_t>(i * 4 + c)];
        const double scale = std::max(1.0, std::abs(double(cpu[c])));
        const double error = std::abs(double(g) - double(cpu[c])) / scale;
        maxRelativeError = std::max(maxRelativeError, error);
        ++compared;
        ASSERT_LE(error, bound) << "light set " << set << ", fragment " << i << ", channel " << c << ": GPU " << g
                               << ", CPU " << cpu[c] << "; light 0: " << scene[0];
      }
    }
  }
  std::printf("parity %s: %ld channel values, %d light sets, max relative error %.3g\n", nameOf(variant).c_str(),
              compared, kLightSets, maxRelativeError);
  RecordProperty("max_relative_error", std::to_string(maxRelativeError));
}

INSTANTIATE_TEST_SUITE_P(
    LayoutsFalloffsModels, ParityGLTest,
    ::testing::Values(Variant{false, LightFalloff::ConstantLinearQuadratic, ShadingModel::BlinnPhong},
                      Variant{false, LightFalloff::Gltf, ShadingModel::BlinnPhong},
                      Variant{false, LightFalloff::ConstantLinearQuadratic, ShadingModel::Pbr},
                      Variant{false, LightFalloff::Gltf, ShadingModel::Pbr},
                      Variant{true, LightFalloff::ConstantLinearQuadratic, ShadingModel::BlinnPhong},
                      Variant{true, LightFalloff::Gltf, ShadingModel::BlinnPhong},
                      Variant{true, LightFalloff::ConstantLinearQuadratic, ShadingModel::Pbr},
                      Variant{true, LightFalloff::Gltf, ShadingModel::Pbr}),
    [](const ::testing::TestParamInfo<Variant>& p) { return nameOf(p.param); });

}  // namespace
}  // namespace lightpack::testing
