// Image-based lighting on the CPU (docs/environment.md): the split-sum table against a float64
// quadrature, Fdez-Agüera's Fresnel by hand, the panorama's orientation and the neutral studio.
#include "test_support.hpp"
#include "lightpack/ibl.hpp"
#include "lightpack/panorama.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace lightpack {
namespace {

constexpr double kPi = 3.14159265358979323846;

// (A, B) by a float64 midpoint rule over L's hemisphere (θ, φ), with no importance sampling:
// A = ∫ (1 − Fc) Vis D (N·L) dω, B = ∫ Fc Vis D (N·L) dω, from the formulas of docs/lighting-model.md.
glm::dvec2 splitSumByQuadrature(double NdotV, double roughness) {
  const double alpha = roughness * roughness, a2 = alpha * alpha;
  const glm::dvec3 V{std::sqrt(1 - NdotV * NdotV), 0, NdotV};
  const int nTheta = 1500, nPhi = 3000;
  glm::dvec2 sum(0);
  for (int i = 0; i < nTheta; ++i) {
    const double theta = (i + 0.5) * (kPi / 2) / nTheta;
    for (int j = 0; j < nPhi; ++j) {
      const double phi = (j + 0.5) * 2 * kPi / nPhi;
      const glm::dvec3 L{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
      const glm::dvec3 H = glm::normalize(L + V);
      const double NdotL = L.z, NdotH = H.z, VdotH = glm::dot(V, H);
      const double d = NdotH * NdotH * (a2 - 1) + 1;
      const double D = a2 / (kPi * d * d);
      const double vis = 0.5 / (NdotL * std::sqrt(NdotV * NdotV * (1 - a2) + a2) + NdotV * std::sqrt(NdotL * NdotL * (1 - a2) + a2));
      const double fc = std::pow(1 - VdotH, 5);
      const double w = vis * D * NdotL * std::sin(theta) * (kPi / 2 / nTheta) * (2 * kPi / nPhi);
      sum += glm::dvec2((1 - fc) * w, fc * w);
    }
  }
  return sum;
}

TEST(Ibl, SplitSumEqualsAFloat64QuadratureWithin1e3) {
  for (const double roughness : {0.25, 0.5, 1.0}) {
    for (const double NdotV : {0.2, 0.5, 0.9}) {
      const glm::vec2 sampled = ggxSplitSum(static_cast<float>(NdotV), static_cast<float>(roughness), kGgxLutSamples);
      const glm::dvec2 exact = splitSumByQuadrature(NdotV, roughness);
      EXPECT_NEAR(sampled.x, exact.x, 1e-3) << "A at roughness " << roughness << ", N.V " << NdotV;
      EXPECT_NEAR(sampled.y, exact.y, 1e-3) << "B at roughness " << roughness << ", N.V " << NdotV;
    }
  }
}

TEST(Ibl, TheShippedTableIsTheComputedOne) {
  const std::vector<glm::vec2> computed = ggxLut(kGgxLutSize, kGgxLutSamples);
  const std::span<const glm::vec2> shipped = shippedGgxLut();
  ASSERT_EQ(shipped.size(), computed.size()) << "rewrite it: build/release/tests/make_ggx_lut src/lights/ggx_lut_table.cpp";
  for (std::size_t i = 0; i < computed.size(); ++i) {
    ASSERT_NEAR(shipped[i].x, computed[i].x, 1e-6) << i;
    ASSERT_NEAR(shipped[i].y, computed[i].y, 1e-6) << i;
  }
}

TEST(Ibl, AMirrorSeenHeadOnReflectsEverything) {
  // α at its floor, N·V = 1: H = N, V·H = 1, Fc = 0, Vis = 0.5 / (1 + 1) = 1/4, G = 4 Vis = 1: (A, B) = (1, 0).
  const glm::vec2 ab = ggxSplitSum(1, 0, 256);
  EXPECT_NEAR(ab.x, 1, 1e-4);
  EXPECT_NEAR(ab.y, 0, 1e-4);
}

TEST(Ibl, FresnelWithMultipleScatteringByHand) {
  // f0 = 0.04, roughness 0.5, N·V = 0.5, (A, B) = (0.6, 0.1):
  // k_S = 0.04 + (0.5 − 0.04) 0.5⁵ = 0.054375; FssEss = 0.054375 · 0.6 + 0.1 = 0.132625;
  // Ems = 0.3; F_avg = 0.04 + 0.96 / 21 = 0.0857143; FmsEms = 0.3 · 0.132625 · 0.0857143 / (1 − 0.0257143) = 0.0035004.
  const glm::vec3 f = iblGgxFresnel({0.6f, 0.1f}, 0.5f, 0.5f, glm::vec3(0.04f));
  EXPECT_NEAR(f.x, 0.132625 + 0.0035004, 1e-6);
}

TEST(Ibl, PanoramaOrientationIsTheKhronosRenderers) {
  // +X at the centre column, +Z three quarters across, −Z a quarter, up at the top row.
  EXPECT_NEAR(panoramaUv({1, 0, 0}).x, 0.5f, 1e-6);
  EXPECT_NEAR(panoramaUv({0, 0, 1}).x, 0.75f, 1e-6);
  EXPECT_NEAR(panoramaUv({0, 0, -1}).x, 0.25f, 1e-6);
  EXPECT_NEAR(panoramaUv({0, 1, 0}).y, 0.0f, 1e-6);
  EXPECT_NEAR(panoramaUv({0, -1, 0}).y, 1.0f, 1e-6);
  for (const glm::vec3 d : {glm::vec3(0.3f, 0.5f, -0.8f), glm::vec3(-0.6f, -0.2f, 0.1f)}) {
    const glm::vec3 back = panoramaDirection(panoramaUv(glm::normalize(d)));
    EXPECT_NEAR(glm::distance(back, glm::normalize(d)), 0.0f, 1e-5f);
  }
  // Turned by 90° about +Y (counter-clockwise from above), what was at +X is seen towards −Z.
  const glm::vec3 seen = environmentLookup({0, 0, -1}, 90);
  EXPECT_NEAR(seen.x, 1, 1e-6);
  EXPECT_NEAR(seen.z, 0, 1e-6);
}

TEST(Ibl, TheNeutralStudioIsBrightAboveAndDarkBelow) {
  const Image neutral = neutralPanorama(256);
  ASSERT_EQ(neutral.height, 128);
  EXPECT_NEAR(samplePanorama(neutral, {0, 1, 0}).g, 3.0f, 1e-3f);     // the overhead box light
  EXPECT_NEAR(samplePanorama(neutral, {0, -1, 0}).g, 0.12f, 1e-3f);   // the floor
  EXPECT_NEAR(samplePanorama(neutral, glm::normalize(glm::vec3(1, 0.087f, 0))).g, 0.8f, 0.01f);  // the horizon band, 5° up
  const glm::vec3 key = samplePanorama(neutral, glm::normalize(glm::vec3(0.612f, 0.5f, 0.612f)));  // azimuth 45°, elevation 30°
  EXPECT_NEAR(key.r, 2.5f, 1e-3f);
  EXPECT_GT(key.r, key.b);  // warm
}

// Radiance files both ways stb_image reads them: flat RGBE pixels, and the run-length scanlines
// of width 8 to 32767; cut short, each is refused with where its pixels end (stb_image alone
// reads the missing pixels as zeros).
TEST(Panorama, FlatAndRunLengthHdrDecodeAndTruncatedOnesAreRefused) {
  const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n";
  std::string flat = header + "-Y 1 +X 2\n";
  for (int x = 0; x < 2; ++x) flat += std::string{char(128), char(64), char(32), char(129)};  // (1, 0.5, 0.25)
  std::string rle = header + "-Y 1 +X 8\n" + std::string{2, 2, 0, 8};
  for (const char mantissa : {char(128), char(128), char(128)}) rle += std::string{char(128 + 8), mantissa};
  rle += std::string{char(128 + 8), char(130)};  // exponent 130: 0.5 × 2^(130 − 128) = 2
  const auto bytes = [](const std::string& s) { return std::span(reinterpret_cast<const unsigned char*>(s.data()), s.size()); };
  const Image a = decodePanorama(bytes(flat), ".hdr", "flat.hdr");
  ASSERT_EQ(a.width, 2);
  EXPECT_NEAR(a.pixel(1, 0)[1], 0.5f, 1e-6f);
  const Image b = decodePanorama(bytes(rle), ".HDR", "rle.hdr");
  ASSERT_EQ(b.width, 8);
  EXPECT_NEAR(b.pixel(7, 0)[0], 2.0f, 1e-6f);
  EXPECT_EQ(test_support::errorOf([&] { decodePanorama(bytes(flat.substr(0, flat.size() - 3)), ".hdr", "cut.hdr"); }),
            "cut.hdr: corrupt or truncated Radiance HDR (the pixels end in row 1 of 1)");
  EXPECT_EQ(test_support::errorOf([&] { decodePanorama(bytes(rle.substr(0, rle.size() - 1)), ".hdr", "cut.hdr"); }),
            "cut.hdr: corrupt or truncated Radiance HDR (the pixels end in row 1 of 1)");
  EXPECT_EQ(test_support::errorOf([&] { decodePanorama(bytes(flat), ".png", "sky.png"); }),
            "sky.png: an environment is a .hdr or .exr panorama, not \".png\"");
}

}  // namespace
}  // namespace lightpack
