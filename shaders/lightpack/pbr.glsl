// The physically based model (docs/lighting-model.md#the-pbr-model): glTF 2.0's
// metallic-roughness BRDF (the specification's Appendix B, fresnel_mix form) for one packed
// light, with the lecture's lights and factors. Include it from any shader after
// lighting.glsl. The CPU reference (src/lights/pbr.cpp) mirrors it operation by operation (with
// the environment light, lp_pbrFinalColor mixes the sums the CPU's pbrEnvironment mixes apart).

const float LP_PI = 3.14159265358979;

// A PBR material at one fragment, textures applied (factor × texel for each).
struct LpPbrSurface {
  vec3 baseColor;   // linear
  float metallic;   // [0, 1]
  float roughness;  // perceptual, [0, 1]; alpha = roughness²
  float occlusion;  // scales the ambient term only
  vec3 emissive;    // added as it is (seen through a clear coat)
  vec3 f0Dielectric;     // the dielectric's F0, <= 1 (KHR_materials_ior, _specular; 0.04 by default)
  float specularWeight;  // scales the dielectric's Fresnel, its F0 and F90 (KHR_materials_specular)
  float clearcoat;           // KHR_materials_clearcoat: the clear layer's factor, [0, 1]
  float clearcoatRoughness;  // the layer's perceptual roughness, [0, 1]
  vec3 clearcoatNormal;      // the layer's unit normal; 0: the shading normal N
};

// The clear coat's F0: its index of refraction is 1.5 (KHR_materials_clearcoat), whatever the base's.
const float LP_CLEARCOAT_F0 = 0.04;

// The smallest alpha (= roughness²) the BRDF uses: below it Vis · D overflows a float (found by
// fuzz/run.sh: a roughness of 9e-41 gave inf · 0). Roughness under 0.01 looks the same either way.
#define LP_MIN_ALPHA 1e-4

// GGX: D = a² / (pi ((N.H)² (a² - 1) + 1)²); the denominator is kept >= 1e-30, so roughness 0 (a
// perfect mirror, which a point light never hits) gives 0 instead of 0 / 0.
float lp_ggxDistribution(float NdotH, float sinSquaredNH, float alpha) {
  float a2 = alpha * alpha;
  // (N.H)² (a² - 1) + 1 = |N x H|² + (N.H)² a² (Filament's form): near the peak of a smooth surface
  // 1 - (N.H)² cancels to nothing in float, |N x H|² keeps its digits.
  float f = sinSquaredNH + NdotH * NdotH * a2;
  return a2 / max(LP_PI * f * f, 1e-30);
}

// Height-correlated Smith: 0.5 / (N.L sqrt((N.V)² (1 - a²) + a²) + N.V sqrt((N.L)² (1 - a²) + a²)),
// 0 where that denominator is below 1e-30 (grazing both ways: 0.5 / a denormal is infinite).
float lp_smithVisibility(float NdotL, float NdotV, float alpha) {
  float a2 = alpha * alpha;
  float ggxV = NdotL * sqrt(NdotV * NdotV * (1.0 - a2) + a2);
  float ggxL = NdotV * sqrt(NdotL * NdotL * (1.0 - a2) + a2);
  float denominator = ggxV + ggxL;
  return denominator > 1e-30 ? 0.5 / denominator : 0.0;
}

// |N x H|² as sin² of the clamped angle; 1 where H = 0 (L + V has no direction) or N.H <= 0, as
// the CPU reference (src/lights/pbr.cpp).
float lp_sinSquared(vec3 N, vec3 H) {
  vec3 NxH = cross(N, H);
  return mix(1.0, dot(NxH, NxH), step(0.5, dot(H, H)) * step(1e-30, dot(N, H)));
}

// f(L, V): every dot product clamped to [0, 1], H = normalize(L + V);
// F_dielectric = f0 w + (w - f0 w) (1 - V.H)^5 (f0 = f0Dielectric, w = specularWeight: 0.04 and 1
// by default), F_metal = base + (1 - base) (1 - V.H)^5,
// f = mix(mix(base / pi, Vis D, F_dielectric), F_metal Vis D, metallic).
vec3 lp_pbrBrdf(vec3 N, vec3 V, vec3 L, LpPbrSurface s) {
  vec3 H = lp_safeNormalize(L + V);
  float NdotL = clamp(dot(N, L), 0.0, 1.0);
  float NdotV = clamp(dot(N, V), 0.0, 1.0);
  float NdotH = clamp(dot(N, H), 0.0, 1.0);
  float VdotH = clamp(dot(V, H), 0.0, 1.0);
  float alpha = max(s.roughness * s.roughness, LP_MIN_ALPHA);
  float x = 1.0 - VdotH;
  float schlick = x * x * x * x * x;
  vec3 f0 = s.f0Dielectric * s.specularWeight;
  vec3 fDielectric = f0 + (vec3(s.specularWeight) - f0) * schlick;
  vec3 fMetal = s.baseColor + (vec3(1.0) - s.baseColor) * schlick;
  float specular = lp_smithVisibility(NdotL, NdotV, alpha) * lp_ggxDistribution(NdotH, lp_sinSquared(N, H), alpha);
  vec3 dielectric = mix(s.baseColor / LP_PI, vec3(specular), fDielectric);
  return mix(dielectric, fMetal * specular, s.metallic);
}

vec3 lp_clearcoatNormal(LpPbrSurface s, vec3 N) { return dot(s.clearcoatNormal, s.clearcoatNormal) > 0.5 ? s.clearcoatNormal : N; }

// The clear coat's share of the light leaving the surface: clearcoat × F, F = 0.04 + 0.96 (1 - Nc.V)^5.
float lp_clearcoatWeight(LpPbrSurface s, float NcdotV) {
  float x = 1.0 - clamp(NcdotV, 0.0, 1.0);
  return s.clearcoat * (LP_CLEARCOAT_F0 + (1.0 - LP_CLEARCOAT_F0) * (x * x * x * x * x));
}

// A light of unit radiance from L, towards V: the base's (N.L) f under the clear coat,
// mix((N.L) f, (Nc.L) Vis_c D_c, lp_clearcoatWeight), GGX at alpha = clearcoatRoughness² about Nc.
// Programs without LP_CLEARCOAT (no material of theirs has a coat) take the base alone: a branch
// on the coat would not spare the lobe's cost where the coat's value comes from a texture.
vec3 lp_pbrReflected(vec3 N, vec3 V, vec3 L, LpPbrSurface s) {
  vec3 base = clamp(dot(N, L), 0.0, 1.0) * lp_pbrBrdf(N, V, L, s);
#ifndef LP_CLEARCOAT
  return base;
#else
  if (s.clearcoat <= 0.0) return base;
  vec3 Nc = lp_clearcoatNormal(s, N);
  vec3 H = lp_safeNormalize(L + V);
  float NcdotL = clamp(dot(Nc, L), 0.0, 1.0), NcdotV = clamp(dot(Nc, V), 0.0, 1.0);
  float alpha = max(s.clearcoatRoughness * s.clearcoatRoughness, LP_MIN_ALPHA);
  float coat = NcdotL * lp_smithVisibility(NcdotL, NcdotV, alpha) *
               lp_ggxDistribution(clamp(dot(Nc, H), 0.0, 1.0), lp_sinSquared(Nc, H), alpha);
  return mix(base, vec3(coat), lp_clearcoatWeight(s, NcdotV));
#endif
}

// Karis' analytic environment BRDF ("Physically Based Shading on Mobile", 2014): (A, B) with the
// split-sum specular of a constant environment f0 A + B.
vec2 lp_environmentBrdf(float roughness, float NdotV) {
  vec4 c0 = vec4(-1.0, -0.0275, -0.572, 0.022);
  vec4 c1 = vec4(1.0, 0.0425, 1.04, -0.04);
  vec4 r = roughness * c0 + c1;
  float a004 = min(r.x * r.x, exp2(-9.28 * NdotV)) * r.x + r.y;
  return vec2(-1.04, 1.04) * a004 + r.zw;
}

// The constant environment: ambient × occlusion × (base (1 - metallic) + f0 A + f90 B),
// f0 = mix(f0Dielectric w, base, metallic), f90 = mix(w, 1, metallic).
vec3 lp_pbrAmbient(vec3 ambient, LpPbrSurface s, float NdotV) {
  vec3 f0 = mix(s.f0Dielectric * s.specularWeight, s.baseColor, s.metallic);
  float f90 = mix(s.specularWeight, 1.0, s.metallic);
  vec2 ab = lp_environmentBrdf(s.roughness, NdotV);
  return ambient * s.occlusion * (s.baseColor * (1.0 - s.metallic) + f0 * ab.x + f90 * ab.y);
}

#ifdef LP_ENVIRONMENT
// The environment light as the Khronos renderer composes it (pbrEnvironment, src/lights/ibl.cpp):
// metal = F_ibl(base, 1) specular, dielectric = mix(irradiance base, specular, F_ibl(f0Dielectric, w)),
// occlusion × mix(dielectric, metal, metallic).
vec3 lp_pbrEnvironment(LpPbrSurface s, vec3 N, vec3 V, float NdotV) {
  vec2 ab = lp_environmentSplitSum(NdotV, s.roughness);
  vec3 specular = lp_environmentSpecular(reflect(-V, N), s.roughness);
  vec3 metal = lp_iblGgxFresnel(ab, NdotV, s.roughness, s.baseColor, 1.0) * specular;
  vec3 dielectric = mix(lp_environmentIrradiance(N) * s.baseColor, specular,
                        lp_iblGgxFresnel(ab, NdotV, s.roughness, s.f0Dielectric, s.specularWeight));
  return s.occlusion * mix(dielectric, metal, s.metallic);
}
#endif

// (The coat is compiled in with LP_CLEARCOAT only: a shader of one's own that includes this file
// defines it to draw coated materials.)
// A PBR fragment's colour, in every layout: emissive + the constant ambient + the environment
// light (with LP_ENVIRONMENT), each seen through the clear coat (weight w: the coat reflects the
// constant ambient as it is, and the environment's prefiltered radiance about reflect(-V, Nc) at its
// roughness, as the Khronos renderer), + `lit` (the sum over the lights). N and V are unit vectors.
vec3 lp_pbrFinalColor(LpPbrSurface s, vec3 N, vec3 V, vec3 ambient, vec3 lit) {
  float NdotV = clamp(dot(N, V), 0.0, 1.0);
  vec3 environment = lp_pbrAmbient(ambient, s, NdotV);
#ifdef LP_ENVIRONMENT
  environment += lp_pbrEnvironment(s, N, V, NdotV);
#endif
  vec3 emissive = s.emissive;
#ifdef LP_CLEARCOAT
  vec3 Nc = lp_clearcoatNormal(s, N);
  float coat = lp_clearcoatWeight(s, dot(Nc, V));
  vec3 coatReflects = ambient * s.occlusion;
#ifdef LP_ENVIRONMENT
  if (coat > 0.0) coatReflects += s.occlusion * lp_environmentSpecular(reflect(-V, Nc), s.clearcoatRoughness);
#endif
  environment = mix(environment, coatReflects, coat);
  emissive *= 1.0 - coat;
#endif
  return emissive + environment + lit;
}

// Adds one light: radiance × lp_pbrReflected, radiance = colour × intensity × falloff × spot factor
// (× visibility where `shadowSlot` ≥ 0, in programs with LP_SHADOWS).
void lp_addShadowedLightPbr(inout vec3 color, vec3 P, vec3 N, vec3 V, LpPbrSurface s, vec4 position, vec4 lightColor,
                            vec4 spotDirection, vec4 attenuation, int shadowSlot) {
  vec3 L;
  float k = lp_lightFactor(P, position, lightColor, spotDirection, attenuation, L);
#ifdef LP_EARLY_OUT
  // Adds exactly 0 (lighting.glsl's lp_addLight says when) where neither the base nor the coat faces L.
  float NdotL = dot(N, L);
#ifdef LP_CLEARCOAT
  NdotL = max(NdotL, s.clearcoat > 0.0 ? dot(lp_clearcoatNormal(s, N), L) : 0.0);
#endif
  if (k * NdotL <= 0.0) return;
#endif
#ifdef LP_SHADOWS
  if (shadowSlot >= 0) k *= lp_shadowVisibility(shadowSlot, P, L, position.xyz);
#endif
  color += lightColor.rgb * k * lp_pbrReflected(N, V, L, s);
}

void lp_addLightPbr(inout vec3 color, vec3 P, vec3 N, vec3 V, LpPbrSurface s, vec4 position, vec4 lightColor,
                    vec4 spotDirection, vec4 attenuation) {
  lp_addShadowedLightPbr(color, P, N, V, s, position, lightColor, spotDirection, attenuation, -1);
}
