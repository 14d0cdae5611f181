#include "lightpack/frame_view.hpp"

namespace lightpack {

FrameView FrameView::of(const Camera& camera, glm::ivec2 size) {
  const float aspect = static_cast<float>(size.x) / static_cast<float>(size.y);
  return {camera.view(), camera.projection(aspect), camera.position};
}

FrameView FrameView::tile(glm::ivec2 full, glm::ivec2 origin, glm::ivec2 size) const {
  // In the full image's NDC the tile spans [2 origin / full − 1, 2 (origin + size) / full − 1];
  // scale and shift that span onto [−1, 1] after the projection.
  const glm::vec2 f(full), o(origin), s(size);
  const glm::vec2 scale = f / s;
  const glm::vec2 centre = (2.0f * o + s) / f - 1.0f;
  glm::mat4 narrow(1);
  narrow[0][0] = scale.x;
  narrow[1][1] = scale.y;
  narrow[3][0] = -centre.x * scale.x;
  narrow[3][1] = -centre.y * scale.y;
  return {view, narrow * projection, eye};
}

FrameView FrameView::shifted(glm::vec2 offset, glm::ivec2 size) const {
  // What sits at window position c + offset must land at c: move everything by −offset, in NDC
  // −2 offset / size, after the projection.
  glm::mat4 shift(1);
  shift[3][0] = -2.0f * offset.x / static_cast<float>(size.x);
  shift[3][1] = -2.0f * offset.y / static_cast<float>(size.y);
  return {view, shift * projection, eye};
}

// glm's projections: perspective has P[2][3] = −1, P[2][2] = −(f + n) / (f − n),
// P[3][2] = −2 f n / (f − n); orthographic has P[2][3] = 0, P[2][2] = −2 / (f − n),
// P[3][2] = −(f + n) / (f − n).
float FrameView::depthAt(float ndcZ) const {
  // ndcZ = (P22 z + P32) / (P23 z + P33), solved for the view-space z (negative in front).
  const glm::mat4& p = projection;
  return -(p[3][2] - ndcZ * p[3][3]) / (ndcZ * p[2][3] - p[2][2]);
}

}  // namespace lightpack
