// Shadow planning (docs/shadows.md): the budget, and each kind of map's matrices.
#include "lightpack/shadows.hpp"

#include "lightpack/clustering.hpp"
#include "lightpack/packing.hpp"
#include "lightpack/shading.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace lightpack {

std::array<glm::vec3, 8> Bounds::corners() const {
  std::array<glm::vec3, 8> out;
  for (int i = 0; i < 8; ++i) out[i] = {i & 1 ? max.x : min.x, i & 2 ? max.y : min.y, i & 4 ? max.z : min.z};
  return out;
}

float shadowImportance(const Light& light, LightFalloff falloff, glm::vec3 eye) {
  const glm::vec3 radiance = light.color * light.intensity;
  const float brightest = std::max({radiance.x, radiance.y, radiance.z});
  if (!light.isPositional()) return brightest;
  return brightest * distanceFactor(pack(light, 0, falloff), glm::length(light.position - eye), falloff);
}

namespace {

// An up vector that is not parallel to `axis`.
glm::vec3 upFor(glm::vec3 axis) { return std::abs(axis.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0); }

// The planes of a positional light's maps: far where its light or the scene ends, whichever is
// nearer; near a thousandth of that (what is closer to the light casts no shadow), which keeps a
// float depth buffer's steps well below a texel.
glm::vec2 positionalPlanes(const Light& light, LightFalloff falloff, const Bounds& scene) {
  float farthest = 0;
  for (const glm::vec3& corner : scene.corners()) farthest = std::max(farthest, glm::length(corner - light.position));
  const float far = std::max(std::min(farthest, cullingRange(light, falloff)), 1e-3f);
  return {far * 1e-3f, far};
}

void planSpot(const Light& light, LightFalloff falloff, const Bounds& scene, ShadowMap& map) {
  const glm::vec2 planes = positionalPlanes(light, falloff, scene);
  // A margin beyond the cone: the filter and the offsets read a few texels around its edge.
  const float halfFov = glm::radians(std::min(light.outerAngle * 1.05f + 1.0f, 89.0f));
  const glm::vec3 axis = glm::normalize(light.direction);
  const glm::mat4 view = glm::lookAt(light.position, light.position + axis, upFor(axis));
  map.viewProjections = {glm::perspective(2 * halfFov, 1.0f, planes.x, planes.y) * view};
  map.texelPerDepth = 2 * std::tan(halfFov) / static_cast<float>(map.resolution);
}

void planCube(const Light& light, LightFalloff falloff, const Bounds& scene, ShadowMap& map) {
  const glm::vec2 planes = positionalPlanes(light, falloff, scene);
  map.near = planes.x;
  map.far = planes.y;
  const float tangent = cubeFaceTangent(map.resolution);
  for (int face = 0; face < kCubeFaces; ++face) {
    map.viewProjections.push_back(cubeFaceViewProjection(light.position, face, planes.x, planes.y, tangent));
  }
  map.texelPerDepth = 2 * tangent / static_cast<float>(map.resolution);
}

// Where each cascade ends: the practical split scheme (Zhang et al. 2006), 3/4 logarithmic and
// 1/4 uniform between the near plane and `reach`.
glm::vec4 cascadeEnds(float near, float reach) {
  glm::vec4 ends;
  for (int i = 0; i < kShadowCascades; ++i) {
    const float t = static_cast<float>(i + 1) / kShadowCascades;
    ends[i] = 0.75f * near * std::pow(reach / near, t) + 0.25f * (near + (reach - near) * t);
  }
  return ends;
}

// The view frustum's corners at view depth `depth` (the four edges interpolated between the near
// and far planes' corners: the depth is affine along each edge, perspective or orthographic).
std::array<glm::vec3, 4> frustumCornersAt(const FrameView& view, float depth) {
  const glm::mat4 toWorld = glm::inverse(view.projection * view.view);
  const float t = (depth - view.nearPlane()) / (view.farPlane() - view.nearPlane());
  std::array<glm::vec3, 4> out;
  for (int i = 0; i < 4; ++i) {
    const glm::vec2 xy{i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f};
    const glm::vec4 a = toWorld * glm::vec4(xy, -1, 1), b = toWorld * glm::vec4(xy, 1, 1);
    out[i] = glm::mix(glm::vec3(a) / a.w, glm::vec3(b) / b.w, t);
  }
  return out;
}

// One cascade: an orthographic box around the slice [from, to]'s bounding sphere, its centre
// snapped to whole texels in the light's fixed frame, deep enough for every caster in `scene`.
glm::mat4 fitCascade(const FrameView& view, float from, float to, const glm::mat4& lightView, const Bounds& scene,
                     int resolution, float& texel) {
  std::array<glm::vec3, 8> corners;
  const auto nearCorners = frustumCornersAt(view, from), farCorners = frustumCornersAt(view, to);
  std::copy(nearCorners.begin(), nearCorners.end(), corners.begin());
  std::copy(farCorners.begin(), farCorners.end(), corners.begin() + 4);
  const glm::vec3 centre = std::accumulate(corners.begin(), corners.end(), glm::vec3(0)) / 8.0f;
  float radius = 0;
  for (const glm::vec3& c : corners) radius = std::max(radius, glm::length(c - centre));
  radius = std::ceil(radius * 16) / 16;  // the same size however the camera turns
  texel = 2 * radius / static_cast<float>(resolution);
  glm::vec3 c = glm::vec3(lightView * glm::vec4(centre, 1));
  c.x = std::floor(c.x / texel) * texel;
  c.y = std::floor(c.y / texel) * texel;
  float nearest = c.z + radius, farthest = c.z - radius;  // light space looks down −z
  for (const glm::vec3& corner : scene.corners()) {
    const float z = (lightView * glm::vec4(corner, 1)).z;
    nearest = std::max(nearest, z), farthest = std::min(farthest, z);
  }
  const float margin = 1e-3f * (nearest - farthest) + 1e-4f;
  return glm::ortho(c.x - radius, c.x + radius, c.y - radius, c.y + radius, -nearest - margin, -farthest + margin) *
         lightView;
}

constexpr float kReachStep = 1.25f;

void planCascades(const Light& light, const FrameView& view, const Bounds& scene, ShadowMap& map) {
  const float near = view.nearPlane();
  float reach = near * 2;  // the farthest view depth anything can be seen at
  for (const glm::vec3& corner : scene.corners()) reach = std::max(reach, -(view.view * glm::vec4(corner, 1)).z);
  // Rounded up to a step of 1.25×, so that the slices (and with them the cascades' sizes and
  // texel grids) change only when the camera crosses a step, not with every move; beyond the
  // rounding, a little more, so that what lies at the reach is still in.
  reach = near * std::pow(kReachStep, std::ceil(std::log(reach * 1.01f / near) / std::log(kReachStep)));
  reach = std::min(reach, view.farPlane());
  map.cascadeEnds = cascadeEnds(near, std::max(reach, near * 2));
  const glm::vec3 travel = glm::normalize(light.direction);
  const glm::mat4 lightView = glm::lookAt(glm::vec3(0), travel, upFor(travel));
  float from = near;
  for (int i = 0; i < kShadowCascades; ++i) {
    map.viewProjections.push_back(fitCascade(view, from, map.cascadeEnds[i], lightView, scene, map.resolution,
                                             map.cascadeTexels[i]));
    from = map.cascadeEnds[i];
  }
}

// The lights that ask for a shadow, most important first (ties: the lower index).
std::vector<int> byImportance(std::span<const Light> lights, LightFalloff falloff, glm::vec3 eye) {
  std::vector<int> asking;
  std::vector<float> importance(lights.size(), 0);
  for (std::size_t i = 0; i < lights.size(); ++i) {
    if (!lights[i].shadow) continue;
    asking.push_back(static_cast<int>(i));
    importance[i] = shadowImportance(lights[i], falloff, eye);
  }
  std::stable_sort(asking.begin(), asking.end(), [&](int a, int b) { return importance[a] > importance[b]; });
  return asking;
}

}  // namespace

ShadowPlan planShadows(std::span<const Light> lights, LightFalloff falloff, const FrameView& view, const Bounds& scene) {
  ShadowPlan plan;
  if (scene.empty()) return plan;
  int positional = 0;
  bool cascaded = false;
  for (int index : byImportance(lights, falloff, view.eye)) {
    const Light& light = lights[static_cast<std::size_t>(index)];
    const bool directional = light.type == LightType::Directional;
    if (directional ? cascaded : positional == kMaxShadowedLights) {
      plan.refused.push_back(index);
      continue;
    }
    ShadowMap map;
    map.light = index;
    map.settings = *light.shadow;
    map.resolution = light.shadow->resolution;
    map.slot = static_cast<int>(plan.maps.size());
    if (directional) {
      cascaded = true;
      map.kind = ShadowKind::Cascades;
      planCascades(light, view, scene, map);
    } else {
      ++positional;
      const bool wide = light.type == LightType::Point || light.outerAngle > kMaxPerspectiveSpotAngle;
      map.kind = wide ? ShadowKind::Cube : ShadowKind::Perspective;
      if (wide) planCube(light, falloff, scene, map); else planSpot(light, falloff, scene, map);
    }
    map.firstLayer = plan.layers;
    plan.layers += static_cast<int>(map.viewProjections.size());
    plan.layerSize = std::max(plan.layerSize, map.resolution);
    plan.maps.push_back(std::move(map));
  }
  std::sort(plan.refused.begin(), plan.refused.end());
  return plan;
}

CubeFaceHit cubeFaceOf(glm::vec3 v) {
  const glm::vec3 a = glm::abs(v);
  // The face, and (sc, tc): the components along its image's x and y (GL's cube map table).
  auto hit = [](int face, float sc, float tc, float major) {
    return CubeFaceHit{face, (glm::vec2(sc, tc) / major + 1.0f) * 0.5f, major};
  };
  if (a.x >= a.y && a.x >= a.z) return v.x >= 0 ? hit(0, -v.z, -v.y, a.x) : hit(1, v.z, -v.y, a.x);
  if (a.y >= a.z) return v.y >= 0 ? hit(2, v.x, v.z, a.y) : hit(3, v.x, -v.z, a.y);
  return v.z >= 0 ? hit(4, v.x, -v.y, a.z) : hit(5, -v.x, -v.y, a.z);
}

float cubeFaceTangent(int resolution) {
  return static_cast<float>(resolution) / static_cast<float>(resolution - 2 * kCubeBorderTexels);
}

glm::mat4 cubeFaceViewProjection(glm::vec3 position, int face, float near, float far, float tangent) {
  static const std::array<std::pair<glm::vec3, glm::vec3>, kCubeFaces> kForwardUp = {{
      {{1, 0, 0}, {0, -1, 0}}, {{-1, 0, 0}, {0, -1, 0}}, {{0, 1, 0}, {0, 0, 1}},
      {{0, -1, 0}, {0, 0, -1}}, {{0, 0, 1}, {0, -1, 0}}, {{0, 0, -1}, {0, -1, 0}},
  }};
  const auto& [forward, up] = kForwardUp.at(static_cast<std::size_t>(face));
  return glm::perspective(2 * std::atan(tangent), 1.0f, near, far) * glm::lookAt(position, position + forward, up);
}

float cubeWindowDepth(float depth, float near, float far) {
  const float ndc = (far + near) / (far - near) - 2 * far * near / ((far - near) * depth);
  return 0.5f * ndc + 0.5f;
}

}  // namespace lightpack
