// The clustered renderer's depth bounds from a multisample depth buffer (docs/clustered.md#depth-bounds):
// per pixel, over its samples, R = the nearest window depth, G = the farthest one that is not the
// cleared 1, B = 1 where a sample is still cleared (it shows nothing opaque). A pixel's tile must
// reach every sample's depth: a blit or a resolve would keep one sample and lose an edge's lights.
uniform sampler2DMS depth;
uniform int samples;
out vec4 range;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  float nearest = 1.0, farthest = 0.0, uncovered = 0.0;
  for (int i = 0; i < samples; ++i) {
    float d = texelFetch(depth, pixel, i).r;
    nearest = min(nearest, d);
    if (d < 1.0) farthest = max(farthest, d); else uncovered = 1.0;
  }
  range = vec4(nearest, farthest, uncovered, 1.0);
}
