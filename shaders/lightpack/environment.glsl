// The environment light (docs/environment.md): an HDR panorama prefiltered into cube maps at load
// (gl::EnvironmentMaps), read as the Khronos glTF sample renderer reads its own. Compiled in with
// LP_ENVIRONMENT; src/lights/ibl.cpp is the CPU side of each function.
#ifdef LP_ENVIRONMENT
uniform samplerCube lp_envSpecular;    // GGX-prefiltered radiance, roughness 0 .. 1 over its levels
uniform samplerCube lp_envIrradiance;  // cosine-weighted mean radiance (irradiance / pi)
uniform sampler2D lp_envGgxLut;        // the split sum's (A, B) at (N.V, roughness)
uniform float lp_envIntensity;
uniform float lp_envLevels;
uniform mat3 lp_envRotation;           // world direction -> panorama direction (R_y(-rotation))

vec3 lp_environmentIrradiance(vec3 N) {
  return lp_envIntensity * texture(lp_envIrradiance, lp_envRotation * N).rgb;
}

// lod = roughness (levels - 1), as the Khronos renderer's getIBLRadianceGGX.
vec3 lp_environmentSpecular(vec3 R, float roughness) {
  return lp_envIntensity * textureLod(lp_envSpecular, lp_envRotation * R, roughness * (lp_envLevels - 1.0)).rgb;
}

vec2 lp_environmentSplitSum(float NdotV, float roughness) {
  return texture(lp_envGgxLut, vec2(NdotV, roughness)).rg;
}

// Fdez-Aguera's Fresnel with multiple scattering (iblGgxFresnel, include/lightpack/ibl.hpp).
vec3 lp_iblGgxFresnel(vec2 ab, float NdotV, float roughness, vec3 f0, float specularWeight) {
  vec3 fr = max(vec3(1.0 - roughness), f0) - f0;
  float x = 1.0 - NdotV;
  vec3 kS = f0 + fr * (x * x * x * x * x);
  vec3 fssEss = specularWeight * (kS * ab.x + ab.y);
  float ems = 1.0 - (ab.x + ab.y);
  vec3 fAvg = specularWeight * (f0 + (1.0 - f0) / 21.0);
  return fssEss + ems * fssEss * fAvg / (1.0 - fAvg * ems);
}
#endif

// The lecture's model takes the environment's irradiance as more ambient light (docs/environment.md).
vec3 lp_ambientWithEnvironment(vec3 ambient, vec3 N) {
#ifdef LP_ENVIRONMENT
  return ambient + lp_environmentIrradiance(N);
#else
  return ambient;
#endif
}
