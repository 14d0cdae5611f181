// The PBR model's CPU reference (src/lights/pbr.cpp) against values worked out by hand from
// docs/lighting-model.md#the-pbr-model; the glTF falloff and its squared spot ramp; the tone
// mappers against their published formulas.
#include "lightpack/clustering.hpp"
#include "lightpack/pbr.hpp"
#include "lightpack/shading.hpp"
#include "lightpack/tone_mapping.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace lightpack {
namespace {

constexpr double kPiD = 3.14159265358979323846;

void expectRelative(glm::vec3 got, glm::vec3 want, double tolerance, const std::string& what) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(got[i], want[i], tolerance * std::max(1.0, std::abs(double(want[i])))) << what << "[" << i << "]";
  }
}

PbrSurface surface(glm::vec3 base, float metallic, float roughness) { return {base, metallic, roughness, 1.0f, {}}; }

const glm::vec3 kN{0, 0, 1};
// 80° from the normal in the xz plane; with V = N the half vector is at 40°.
const glm::vec3 kGrazing{std::sin(glm::radians(80.0f)), 0, std::cos(glm::radians(80.0f))};

// At normal incidence (L = V = N) every dot product is 1 and (1 − V·H)⁵ = 0, so
// F_dielectric = 0.04, F_metal = base, D = 1 / (π α²), Vis = 0.5 / (1 + 1) = 0.25:
//   f = mix(mix(base / π, 1 / (4 π α²), 0.04), base / (4 π α²), metallic).
TEST(PbrBrdf, AVanishingRoughnessAtAGrazingViewStaysFinite) {
  // fuzz/regressions/lights/denormal-roughness-grazing-view: roughness 9e-41 underflowed α to 0 and
  // a denormal N·V made Vis = 0.5 / 3e-44 = inf, so Vis · D = inf · 0 = NaN.
  PbrSurface s;
  s.roughness = 9.11166e-41f;
  const glm::vec3 N = glm::normalize(glm::vec3(8.96831e-44f, 1, 1.00031f)), V(1, 0, 0), L(-0.282216f, 0.940721f, -0.188144f);
  ASSERT_GT(glm::dot(N, V), 0.0f) << "a denormal N·V, as the fuzzer found";
  const glm::vec3 f = pbrBrdf(N, V, L, s);
  EXPECT_TRUE(std::isfinite(f.x) && std::isfinite(f.y) && std::isfinite(f.z)) << f.x;
  // Below the floor every roughness is the floor's: α = max(roughness², 1e-4), roughness 0.01.
  PbrSurface floor = s;
  floor.roughness = 0.01f;
  const glm::vec3 head = glm::normalize(glm::vec3(0.1f, 1, 0));
  EXPECT_EQ(pbrBrdf({0, 1, 0}, head, {0, 1, 0}, s), pbrBrdf({0, 1, 0}, head, {0, 1, 0}, floor));
}

TEST(PbrBrdf, NormalIncidenceDielectricRoughness05) {
  // α = 0.25: Vis·D = 0.25 · 16 / π = 4 / π; f = 0.96 · 0.5 / π + 0.04 · 4 / π = 0.64 / π.
  expectRelative(pbrBrdf(kN, kN, kN, surface(glm::vec3(0.5f), 0, 0.5f)), glm::vec3(float(0.64 / kPiD)), 1e-6, "f");
}

TEST(PbrBrdf, NormalIncidenceMetalRoughness05IsTheBaseColourTimesTheLobe) {
  // f = base · 4 / π, channel by channel.
  const glm::vec3 base{1, 0.5f, 0.25f};
  expectRelative(pbrBrdf(kN, kN, kN, surface(base, 1, 0.5f)), base * float(4 / kPiD), 1e-6, "f");
}

TEST(PbrBrdf, NormalIncidenceRoughness1) {
  // α = 1: D = 1 / π, Vis = 0.25. Dielectric: 0.96 · 0.5 / π + 0.04 · 0.25 / π = 0.49 / π.
  expectRelative(pbrBrdf(kN, kN, kN, surface(glm::vec3(0.5f), 0, 1)), glm::vec3(float(0.49 / kPiD)), 1e-6, "dielectric");
  // Metal, white: 0.25 / π.
  expectRelative(pbrBrdf(kN, kN, kN, surface(glm::vec3(1), 1, 1)), glm::vec3(float(0.25 / kPiD)), 1e-6, "metal");
}

TEST(PbrBrdf, NormalIncidenceRoughness005IsANarrowBrightLobe) {
  // α = 0.0025, α² = 6.25e-6: Vis·D = 1 / (4 π 6.25e-6) = 12732.395.
  expectRelative(pbrBrdf(kN, kN, kN, surface(glm::vec3(1), 1, 0.05f)), glm::vec3(12732.395f), 1e-4, "metal");
  // Dielectric: 0.96 · 0.5 / π + 0.04 · 12732.395 = 509.44861.
  expectRelative(pbrBrdf(kN, kN, kN, surface(glm::vec3(0.5f), 0, 0.05f)), glm::vec3(509.44861f), 1e-4, "dielectric");
}

// Grazing light, 80° from the normal, V = N: N·L = cos 80° = 0.173648, N·H = V·H = cos 40° =
// 0.766044, (1 − V·H)⁵ = 0.233956⁵ = 7.0091e-4, F_dielectric = 0.040673.
TEST(PbrBrdf, GrazingDielectricRoughness1) {
  // D = 1 / π, Vis = 0.5 / (N·L + N·V) = 0.426023;
  // f = (0.5 / π)(1 − 0.040673) + (0.426023 / π) 0.040673 = 0.158197.
  expectRelative(pbrBrdf(kN, kN, kGrazing, surface(glm::vec3(0.5f), 0, 1)), glm::vec3(0.158197f), 1e-5, "f");
}

TEST(PbrBrdf, GrazingMetalRoughness05) {
  // α² = 0.0625: D = 0.0625 / (π (0.586824 (−0.9375) + 1)²) = 0.098308;
  // Vis = 0.5 / (0.173648 · 1 + 1 · √(0.030154 · 0.9375 + 0.0625)) = 1.052793; white metal: f = Vis·D = 0.103498.
  expectRelative(pbrBrdf(kN, kN, kGrazing, surface(glm::vec3(1), 1, 0.5f)), glm::vec3(0.103498f), 1e-5, "f");
}

TEST(PbrBrdf, GrazingDielectricRoughness005IsAlmostOnlyDiffuse) {
  // Far from the lobe D ≈ 6.7e-6 / π: f ≈ (0.5 / π)(1 − 0.040673) = 0.152682.
  expectRelative(pbrBrdf(kN, kN, kGrazing, surface(glm::vec3(0.5f), 0, 0.05f)), glm::vec3(0.152682f), 1e-5, "f");
}

TEST(PbrBrdf, RoughnessZeroIsTheFloorsNarrowLobeNotNaN) {
  // α = max(0, 1e-4): at the mirror direction D = 1 / (π α²) = 3.18e7 and Vis = 1/4, so a metal
  // of base 1 (F = 1) reflects D / 4 = 7.96e6: a finite, very bright highlight.
  const glm::vec3 f = pbrBrdf(kN, kN, kN, surface(glm::vec3(1), 1, 0));
  EXPECT_NEAR(f.x, 1.0 / (4 * 3.14159265 * 1e-8), 1e3);
  EXPECT_FLOAT_EQ(ggxDistribution(1, 0, 0), 0);  // α itself 0: D = 0 / max(0, 1e-30)
  EXPECT_FLOAT_EQ(smithVisibility(0, 0, 0), 0);  // the denominator is 0
}

// The highlight of a smooth metal (roughness 0.08) near its peak, on a tilted surface, against
// the same BRDF in float64 from the same float inputs: with 1 − (N·H)² the float result was up
// to 2e-3 off (N·H rounds to 6e-8 and α² is 4e-5); with |N × H|² it keeps five digits.
TEST(PbrBrdf, SmoothHighlightNearItsPeakMatchesFloat64) {
  const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, 0.5, 0.8));
  const glm::dvec3 side = glm::normalize(glm::cross(n, glm::dvec3(1, 0, 0)));
  const glm::dvec3 across = glm::cross(n, side);
  const double alpha = 0.08 * 0.08;
  double worst = 0;
  for (double tilt : {0.0, 5e-4, 1e-3, 2e-3, 4e-3, 8e-3}) {  // the angle between N and H, radians
    const glm::dvec3 h = std::cos(tilt) * n + std::sin(tilt) * side;
    const glm::dvec3 v = std::cos(0.6) * h + std::sin(0.6) * across;
    const glm::dvec3 l = 2 * glm::dot(v, h) * h - v;  // V mirrored about H
    const glm::vec3 N(n), V(v), L(l);
    // float64 from the float inputs (unit length in float64: a float normal is unit to 6e-8, which
    // 1 − (N·H)² cannot tell from a tilt); white metal, so f = Vis · D (F = 1).
    const glm::dvec3 Nd = glm::normalize(glm::dvec3(N)), Vd = glm::normalize(glm::dvec3(V)),
                     Ld = glm::normalize(glm::dvec3(L)), Hd = glm::normalize(Ld + Vd);
    const double NdotH = glm::dot(Nd, Hd), NdotL = glm::dot(Nd, Ld), NdotV = glm::dot(Nd, Vd), a2 = alpha * alpha;
    const double d = NdotH * NdotH * (a2 - 1) + 1;
    const double D = a2 / (kPiD * d * d);
    const double vis = 0.5 / (NdotL * std::sqrt(NdotV * NdotV * (1 - a2) + a2) + NdotV * std::sqrt(NdotL * NdotL * (1 - a2) + a2));
    const double expected = vis * D;
    const double got = pbrBrdf(N, V, L, surface(glm::vec3(1), 1, 0.08f)).x;
    worst = std::max(worst, std::abs(got - expected) / expected);
  }
  EXPECT_LT(worst, 2e-5) << worst;
}

TEST(PbrShading, ALightBehindTheSurfaceAddsNothing) {
  const PackedLight behind = pack(Light::directional({0, 0, 1}));  // travels along +z: lights the back
  const glm::vec3 lit = accumulatePbr({0, 0, 0}, kN, {0, 0, 5}, surface(glm::vec3(0.8f), 0, 0.5f), {&behind, 1});
  EXPECT_EQ(lit, glm::vec3(0));
}

TEST(PbrShading, EachLightAddsRadianceTimesNdotLTimesTheBrdf) {
  // A directional light of colour (1, 0.5, 0.25) × 2 straight down onto the surface, eye above:
  // out = radiance · 1 · f(normal incidence) = (2, 1, 0.5) · 0.64 / π (roughness 0.5, dielectric 0.5).
  const PackedLight sun = pack(Light::directional({0, 0, -1}).withColor({1, 0.5f, 0.25f}).withIntensity(2));
  const glm::vec3 out = accumulatePbr({0, 0, 0}, kN, {0, 0, 5}, surface(glm::vec3(0.5f), 0, 0.5f), {&sun, 1});
  expectRelative(out, glm::vec3(2, 1, 0.5f) * float(0.64 / kPiD), 1e-6, "out");
}

TEST(PbrShading, AmbientIsKarisEnvironmentBrdfOverAConstantEnvironment) {
  // Roughness 0.5, N·V = 1: r = 0.5 c0 + c1 = (0.5, 0.02875, 0.754, −0.029);
  // a004 = min(0.25, 2^−9.28) · 0.5 + 0.02875 = 0.0295534; (A, B) = (0.754 − 1.04 a004, 1.04 a004 − 0.029).
  const glm::vec2 ab = environmentBrdf(0.5f, 1);
  EXPECT_NEAR(ab.x, 0.72326354, 1e-6);
  EXPECT_NEAR(ab.y, 0.00173646, 1e-6);
  // ambient × occlusion × (base (1 − metallic) + f0 A + B), dielectric base 0.5, f0 = 0.04, occlusion 0.5:
  PbrSurface s = surface(glm::vec3(0.5f), 0, 0.5f);
  s.occlusion = 0.5f;
  const float expected = 0.1f * 0.5f * (0.5f + 0.04f * 0.72326354f + 0.00173646f);
  expectRelative(pbrAmbient(glm::vec3(0.1f), s, 1), glm::vec3(expected), 1e-5, "ambient");
  // Emission adds as it is.
  s.emissive = {0.3f, 0, 0};
  const glm::vec3 shaded = shadePbr({0, 0, 0}, kN, {0, 0, 5}, s, glm::vec3(0.1f), {});
  expectRelative(shaded, glm::vec3(expected + 0.3f, expected, expected), 1e-5, "emissive + ambient");
}

// --- KHR_materials_clearcoat ---------------------------------------------------------------

// A clear coat of roughness r head-on (L = V = N = Nc): its Fresnel weight is 0.04 (the coat's
// ior 1.5), its lobe Vis · D = 0.25 / (π α²). Under it a black dielectric of roughness 0.5 reflects
// 0.04 · 0.25 / (π 0.0625) = 0.16 / π.
TEST(Clearcoat, HeadOnTheCoatAddsItsLobeByFourPercent) {
  PbrSurface s = surface(glm::vec3(0), 0, 0.5f);
  expectRelative(pbrReflected(kN, kN, kN, s), glm::vec3(float(0.16 / kPiD)), 1e-6, "no coat");
  s.clearcoat = 1;
  s.clearcoatRoughness = 0.5f;  // α = 0.25: lobe 4 / π
  expectRelative(pbrReflected(kN, kN, kN, s), glm::vec3(float((0.96 * 0.16 + 0.04 * 4) / kPiD)), 1e-6, "rough coat");
  s.clearcoatRoughness = 0.1f;  // α = 0.01: lobe 2500 / π
  expectRelative(pbrReflected(kN, kN, kN, s), glm::vec3(float((0.96 * 0.16 + 0.04 * 2500) / kPiD)), 1e-5, "smooth coat");
  s.clearcoat = 0.5f;  // half a coat: weight 0.02
  expectRelative(pbrReflected(kN, kN, kN, s), glm::vec3(float((0.98 * 0.16 + 0.02 * 2500) / kPiD)), 1e-5, "half a coat");
}

// Schlick's weight at 80° from the coat's normal: 0.04 + 0.96 (1 − cos 80°)⁵ = 0.04 + 0.96 · 0.385321.
TEST(Clearcoat, TheWeightIsSchlicksFresnelOfTheCoatTimesItsFactor) {
  PbrSurface s;
  s.clearcoat = 0.5f;
  EXPECT_NEAR(clearcoatWeight(s, std::cos(glm::radians(80.0f))), 0.5 * (0.04 + 0.96 * 0.385321), 1e-6);
  EXPECT_NEAR(clearcoatWeight(s, 1), 0.02, 1e-7);
  EXPECT_NEAR(clearcoatWeight(s, -0.3f), 0.5, 1e-7);  // clamped: seen edge-on
}

// The coat has a normal of its own: a base whose normal faces away from the light (N ⊥ L) shows
// nothing but the coat, 0.04 · 4 / π.
TEST(Clearcoat, TheCoatLitThroughItsOwnNormal) {
  PbrSurface s = surface(glm::vec3(0.8f), 0, 0.5f);
  s.clearcoat = 1;
  s.clearcoatRoughness = 0.5f;
  s.clearcoatNormal = kN;
  const glm::vec3 sideways{1, 0, 0};
  expectRelative(pbrReflected(sideways, kN, kN, s), glm::vec3(float(0.16 / kPiD)), 1e-6, "coat alone");
}

// Emission is seen through the coat (× (1 − w)); the constant ambient is the base's under it,
// mixed with the ambient itself, which the coat reflects as it is: head-on w = 0.04.
TEST(Clearcoat, EmissionAndAmbientAreSeenThroughTheCoat) {
  PbrSurface s = surface(glm::vec3(0.5f), 0, 0.5f);
  s.emissive = {0.3f, 0, 0};
  s.clearcoat = 1;
  const float base = 0.1f * (0.5f + 0.04f * 0.72326354f + 0.00173646f);  // as in AmbientIsKaris… above
  const float ambient = 0.96f * base + 0.04f * 0.1f;
  const glm::vec3 shaded = shadePbr({0, 0, 0}, kN, {0, 0, 5}, s, glm::vec3(0.1f), {});
  expectRelative(shaded, glm::vec3(0.96f * 0.3f + ambient, ambient, ambient), 1e-5, "emissive + ambient");
}

// --- The glTF falloff --------------------------------------------------------------------

TEST(GltfFalloff, InverseSquareWithItsFloorAndNoClamp) {
  EXPECT_FLOAT_EQ(inverseSquareAt(2), 0.25f);
  EXPECT_FLOAT_EQ(inverseSquareAt(0.5f), 4.0f);      // no clamp at 1, unlike the lecture's
  EXPECT_FLOAT_EQ(inverseSquareAt(0), 1e4f);         // 1 / max(0, 1e-4)
  EXPECT_FLOAT_EQ(inverseSquareAt(0.005f), 1e4f);    // d² = 2.5e-5 is below the floor
}

TEST(GltfFalloff, RangeWindowIsTheExtensionsReferenceCode) {
  // clamp(1 − (d / range)⁴, 0, 1) / d²: d = 2, range 4: (1 − 1/16) / 4 = 0.234375.
  EXPECT_FLOAT_EQ(inverseSquareAt(2, 4.0f), 0.234375f);
  EXPECT_FLOAT_EQ(inverseSquareAt(4, 4.0f), 0.0f);
  EXPECT_FLOAT_EQ(inverseSquareAt(5, 4.0f), 0.0f);
  // A range of 0.5, which the lecture's clamp refuses, is valid and ends the light: d = 0.25:
  // (1 − 0.5⁴) / 0.0625 = 15.
  EXPECT_FLOAT_EQ(inverseSquareAt(0.25f, 0.5f), 15.0f);
  Light small = Light::point({0, 0, 0}).withRange(0.5f);
  EXPECT_TRUE(validate(small, LightFalloff::Gltf).empty());
  EXPECT_FALSE(validate(small.withAttenuation(0, 0, 1), LightFalloff::ConstantLinearQuadratic).empty());  // inside the clamp
}

TEST(GltfFalloff, PackedLightsGiveTheSameFactors) {
  const Light ranged = Light::point({0, 0, 0}).withRange(4);
  const PackedLight p = pack(ranged, 0, LightFalloff::Gltf);
  EXPECT_EQ(p.attenuation, glm::vec4(1e-4f, 0, 0, 1.0f / 256));
  EXPECT_FLOAT_EQ(distanceFactor(p, 2, LightFalloff::Gltf), 0.234375f);
  // Directional lights pack x = 1: f = 1 / max(0, 1) = 1.
  const PackedLight sun = pack(Light::directional({0, -1, 0}), 0, LightFalloff::Gltf);
  EXPECT_FLOAT_EQ(distanceFactor(sun, 0, LightFalloff::Gltf), 1.0f);
}

TEST(GltfFalloff, AttenuationTermsDoNotApply) {
  const auto problems = validate(Light::point({0, 0, 0}).withAttenuation(1, 0.1f, 0.2f), LightFalloff::Gltf);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].field, "attenuation");
}

TEST(GltfFalloff, SpotRampIsSquared) {
  // inner 20°, outer 30°, 25° from the axis: t = (cos 25° − cos 30°) / (cos 20° − cos 30°)
  // = 0.0402830 / 0.0736672 = 0.546816; the lecture's spotF = t, glTF's t² = 0.299007.
  const PackedLight p = pack(Light::spot({0, 0, 0}, {0, 0, -1}).withOuterAngle(30).withInnerAngle(20), 0, LightFalloff::Gltf);
  const float a = glm::radians(25.0f);
  const glm::vec3 L = -glm::vec3(std::sin(a), 0, -std::cos(a));  // from the surface back to the light
  EXPECT_NEAR(spotFactor(p, L, LightFalloff::ConstantLinearQuadratic), 0.5468156f, 2e-5f);
  EXPECT_NEAR(spotFactor(p, L, LightFalloff::Gltf), 0.2990073f, 2e-5f);
}

TEST(GltfFalloff, AutomaticCullingRangeSubtractsInsteadOfWindowing) {
  // brightest 4: r = √(1024 · 4) = 64; fr = 1 / 64² subtracted: f(8) = 1/64 − 1/4096.
  const Light bright = Light::point({0, 0, 0}).withIntensity(4);
  EXPECT_FLOAT_EQ(automaticRange(bright, LightFalloff::Gltf), 64.0f);
  const PackedLight packed = packForClusters(bright, 0, LightFalloff::Gltf);
  EXPECT_FLOAT_EQ(distanceFactor(packed, 8, LightFalloff::Gltf), 1.0f / 64 - 1.0f / 4096);
  EXPECT_FLOAT_EQ(distanceFactor(packed, 64, LightFalloff::Gltf), 0.0f);
}

// --- Tone mapping ------------------------------------------------------------------------

TEST(ToneMapping, NoneOnlyExposes) {
  EXPECT_EQ(toneMap({0.25f, 1, 3}, 0, ToneMapper::None), glm::vec3(0.25f, 1, 3));
  EXPECT_EQ(toneMap({0.25f, 1, 3}, 1, ToneMapper::None), glm::vec3(0.5f, 2, 6));   // 2^1
  EXPECT_EQ(toneMap({0.25f, 1, 3}, -2, ToneMapper::None), glm::vec3(0.0625f, 0.25f, 0.75f));
}

TEST(ToneMapping, PbrNeutralAtItsPublishedPoints) {
  // Below the compression start (0.76 after the 0.04 offset) colours only lose the offset.
  EXPECT_EQ(toneMapPbrNeutral(glm::vec3(0)), glm::vec3(0));                          // offset x − 6.25x² = 0
  expectRelative(toneMapPbrNeutral(glm::vec3(0.18f)), glm::vec3(0.14f), 1e-6, "0.18");  // 0.18 − 0.04
  // 1: peak 0.96; newPeak = 1 − 0.24² / (0.96 + 0.24 − 0.76) = 0.869091 (grey: desaturation moves nothing).
  expectRelative(toneMapPbrNeutral(glm::vec3(1)), glm::vec3(0.8690909f), 1e-6, "1");
  // 10: 1 − 0.0576 / 9.44 = 0.993898.
  expectRelative(toneMapPbrNeutral(glm::vec3(10)), glm::vec3(0.9938983f), 1e-6, "10");
  // (2, 0.5, 0.1): offset 0.04 -> (1.96, 0.46, 0.06); newPeak 1 − 0.0576 / 1.44 = 0.96, scale 0.96 / 1.96;
  // g = 1 − 1 / (0.15 (1.96 − 0.96) + 1) = 0.130435; mixed towards 0.96.
  expectRelative(toneMapPbrNeutral({2, 0.5f, 0.1f}), {0.96f, 0.3211357f, 0.1507719f}, 1e-5, "unequal");
}

TEST(ToneMapping, AcesHillAtItsPublishedPoints) {
  // Both matrices keep greys grey (their rows sum to 1), so a grey x maps to the fit
  // (x (x + 0.0245786) − 0.000090537) / (x (0.983729 x + 0.432951) + 0.238081), clamped.
  EXPECT_EQ(toneMapAcesHill(glm::vec3(0)), glm::vec3(0));  // the fit is −0.00038 there: clamped
  expectRelative(toneMapAcesHill(glm::vec3(0.18f)), {0.1055912f, 0.1055912f, 0.1055902f}, 2e-5, "0.18");
  expectRelative(toneMapAcesHill(glm::vec3(1)), {0.6191154f, 0.6191154f, 0.6191092f}, 2e-5, "1");
  expectRelative(toneMapAcesHill(glm::vec3(10)), {0.9738218f, 0.9738218f, 0.9738121f}, 2e-5, "10");
  expectRelative(toneMapAcesHill({2, 0.5f, 0.1f}), {0.9014993f, 0.4186894f, 0.1050008f}, 2e-5, "unequal");
}

TEST(ToneMapping, NamesRoundTrip) {
  for (ToneMapper m : {ToneMapper::None, ToneMapper::PbrNeutral, ToneMapper::Aces}) EXPECT_EQ(toneMapperFor(toString(m)), m);
  EXPECT_FALSE(toneMapperFor("filmic"));
}

}  // namespace
}  // namespace lightpack
