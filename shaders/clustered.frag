#version 330 core
// Clustered forward shading (docs/clustered.md): each fragment finds its cluster (screen tile ×
// exponential depth slice) and loops over that cluster's lights only, plus the global ones.
// LP_BRUTE_FORCE loops over every light in the buffer instead (for tests and benchmarks);
// LP_COUNT_LIGHTS writes (lights evaluated, lights that add something) instead of a colour.
#include "lightpack/light_buffer.glsl"

uniform usamplerBuffer clusterRanges;   // RG32UI per cluster: offset into clusterLights, count
uniform usamplerBuffer clusterLights;   // R32UI light indices
uniform int lightTotal;                 // lights in the buffer (brute force)
uniform mat4 viewMatrix;
uniform ivec3 gridSize;                 // tiles x, tiles y, slices
uniform int tileSize;
uniform vec2 sliceScaleBias;            // slice = floor(log(depth) * x + y)

uniform vec3 eyePos;
uniform vec3 ambient;
uniform vec3 baseColor;
uniform vec3 specularColor;
uniform float shininess;
uniform sampler2DArray tex;
uniform float texLayer;

in vec3 v_worldPos;
in vec3 v_normal;
in vec2 v_texCoord;

out vec4 color;

void main() {
  vec3 P = v_worldPos;
  vec3 N = lp_safeNormalize(v_normal);
  vec3 V = lp_safeNormalize(eyePos - P);
  vec3 diffuse = vec3(0.0), specular = vec3(0.0);
  float evaluated = 0.0, affecting = 0.0;

  int first = globalLightCount, count = 0;
#ifdef LP_BRUTE_FORCE
  count = lightTotal - globalLightCount;
#else
  float depth = -(viewMatrix * vec4(P, 1.0)).z;
  int slice = clamp(int(floor(log(max(depth, 1e-30)) * sliceScaleBias.x + sliceScaleBias.y)), 0, gridSize.z - 1);
  ivec2 tile = min(ivec2(gl_FragCoord.xy) / tileSize, gridSize.xy - 1);
  uvec2 range = texelFetch(clusterRanges, (slice * gridSize.y + tile.y) * gridSize.x + tile.x).xy;
  first = int(range.x);
  count = int(range.y);
#endif

  for (int g = 0; g < globalLightCount; ++g) {
#ifdef LP_COUNT_LIGHTS
    evaluated += 1.0;
    affecting += lp_bufferLightAffects(P, N, g);
#else
    lp_addBufferLight(diffuse, specular, P, N, V, shininess, g);
#endif
  }
  for (int j = 0; j < count; ++j) {
#ifdef LP_BRUTE_FORCE
    int i = first + j;
#else
    int i = int(texelFetch(clusterLights, first + j).r);
#endif
#ifdef LP_COUNT_LIGHTS
    evaluated += 1.0;
    affecting += lp_bufferLightAffects(P, N, i);
#else
    lp_addBufferLight(diffuse, specular, P, N, V, shininess, i);
#endif
  }

#ifdef LP_COUNT_LIGHTS
  color = vec4(evaluated, affecting, 0.0, 1.0);
#else
  vec3 base = baseColor * texture(tex, vec3(v_texCoord, texLayer)).rgb;
  color = vec4(lp_combine(ambient, base, diffuse, specular, specularColor), 1.0);
#endif
}
