// Prefilters an environment into cube maps at load (docs/environment.md#prefiltering), one cube
// face per draw (`face`, GL's order +X −X +Y −Y +Z −Z) into a target of `size`² texels:
//  LP_FROM_PANORAMA: the equirectangular panorama resampled (the Khronos renderer's orientation);
//  LP_GGX:     radiance prefiltered by GGX of `roughness`, N = V = R, `samples` importance
//              samples weighted by N.L, each read from the source mip its PDF asks for
//              (lod = 0.5 log2(omega_s / omega_p) + 1: Colbert and Krivanek, GPU Gems 3, ch. 20);
//  LP_LAMBERT: the cosine-weighted mean radiance about N (irradiance / pi), `samples` cosine samples.
const float LP_PI = 3.14159265358979;

uniform int face;
uniform float size;
#ifdef LP_FROM_PANORAMA
uniform sampler2D panorama;
uniform float panoramaLod;
#else
uniform samplerCube radiance;
uniform float sourceSize;  // the radiance cube's level-0 side
uniform int samples;
#endif
#ifdef LP_GGX
uniform float roughness;
#endif
out vec4 color;

// The direction of this texel of `face`: GL's cube map selection (OpenGL 4.6, table 8.19) inverted.
vec3 lp_faceDirection() {
  vec2 st = gl_FragCoord.xy / size * 2.0 - 1.0;
  vec3 d;
  if (face == 0) d = vec3(1.0, -st.y, -st.x);
  else if (face == 1) d = vec3(-1.0, -st.y, st.x);
  else if (face == 2) d = vec3(st.x, 1.0, st.y);
  else if (face == 3) d = vec3(st.x, -1.0, -st.y);
  else if (face == 4) d = vec3(st.x, -st.y, 1.0);
  else d = vec3(-st.x, -st.y, -1.0);
  return normalize(d);
}

#ifndef LP_FROM_PANORAMA
// The i-th of n Hammersley points (the radical inverse by integer halving: GLSL 3.30 and ES 3.00
// have no bitfieldReverse).
vec2 lp_hammersley(int i, int n) {
  float inverse = 0.0, scale = 0.5;
  for (int bits = i; bits > 0; bits /= 2) {
    if (bits % 2 == 1) inverse += scale;
    scale *= 0.5;
  }
  return vec2(float(i) / float(n), inverse);
}

mat3 lp_frameOf(vec3 n) {
  vec3 up = abs(n.z) < 0.999 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
  vec3 t = normalize(cross(up, n));
  return mat3(t, cross(n, t), n);
}

// The source mip for a sample of density `pdf` (per steradian) among `samples`.
float lp_sourceLod(float pdf) {
  float omegaS = 1.0 / (float(samples) * max(pdf, 1e-8));
  float omegaP = 4.0 * LP_PI / (6.0 * sourceSize * sourceSize);
  return max(0.5 * log2(omegaS / omegaP) + 1.0, 0.0);
}
#endif

void main() {
  vec3 N = lp_faceDirection();
#if defined(LP_FROM_PANORAMA)
  vec2 uv = vec2(0.5 + atan(N.z, N.x) / (2.0 * LP_PI), acos(clamp(N.y, -1.0, 1.0)) / LP_PI);
  color = vec4(textureLod(panorama, uv, panoramaLod).rgb, 1.0);
#elif defined(LP_GGX)
  if (roughness == 0.0) {  // a mirror: the radiance itself, read at its own level
    color = vec4(textureLod(radiance, N, 0.0).rgb, 1.0);
    return;
  }
  mat3 frame = lp_frameOf(N);
  float alpha = max(roughness * roughness, 1e-4);
  float a2 = alpha * alpha;
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (int i = 0; i < samples; ++i) {
    vec2 xi = lp_hammersley(i, samples);
    float cos2 = (1.0 - xi.x) / (1.0 + (a2 - 1.0) * xi.x);
    float sinTheta = sqrt(max(0.0, 1.0 - cos2)), phi = 2.0 * LP_PI * xi.y;
    vec3 H = frame * vec3(sinTheta * cos(phi), sinTheta * sin(phi), sqrt(cos2));
    float NdotH = dot(N, H);
    vec3 L = 2.0 * NdotH * H - N;
    float NdotL = dot(N, L);
    if (NdotL <= 0.0) continue;
    vec3 NxH = cross(N, H);  // |N x H|² for 1 - (N.H)², which cancels near the lobe's peak (pbr.glsl)
    float f = dot(NxH, NxH) + NdotH * NdotH * a2;
    float pdf = a2 / (LP_PI * f * f) / 4.0;  // D (N.H) / (4 V.H), with V = N
    sum += textureLod(radiance, L, lp_sourceLod(pdf)).rgb * NdotL;
    weight += NdotL;
  }
  color = vec4(sum / max(weight, 1e-8), 1.0);
#else
  mat3 frame = lp_frameOf(N);
  vec3 sum = vec3(0.0);
  for (int i = 0; i < samples; ++i) {
    vec2 xi = lp_hammersley(i, samples);
    float r = sqrt(xi.x), phi = 2.0 * LP_PI * xi.y;
    float cosTheta = sqrt(max(0.0, 1.0 - xi.x));
    vec3 L = frame * vec3(r * cos(phi), r * sin(phi), cosTheta);
    sum += textureLod(radiance, L, lp_sourceLod(cosTheta / LP_PI)).rgb;
  }
  color = vec4(sum / float(samples), 1.0);
#endif
}
