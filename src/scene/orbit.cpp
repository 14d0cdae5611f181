#include "lightpack/orbit.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace lightpack {

namespace {

// Two unit axes normal to `up`: yaw 0 is along `front`, yaw 90° along `side`. For up = +y they
// are +z and +x, so that yaw = atan2(x, z) as the viewer has always measured it.
struct Frame {
  glm::vec3 side, front;
};

Frame frameAbout(glm::vec3 up) {
  const glm::vec3 reference = std::abs(up.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
  const glm::vec3 front = glm::normalize(reference - glm::dot(reference, up) * up);
  return {glm::cross(up, front), front};
}

}  // namespace

Orbit Orbit::from(const Camera& camera) {
  Orbit o;
  o.target = camera.target;
  o.up = glm::length(camera.up) > 0 ? glm::normalize(camera.up) : glm::vec3(0, 1, 0);
  const glm::vec3 offset = camera.position - camera.target;
  o.distance = std::clamp(glm::length(offset), kMinDistance, kMaxDistance);
  const Frame f = frameAbout(o.up);
  const float length = glm::length(offset);
  const float sine = length > 0 ? glm::dot(offset, o.up) / length : 0.0f;
  o.pitch = std::clamp(std::asin(std::clamp(sine, -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
  o.yaw = std::atan2(glm::dot(offset, f.side), glm::dot(offset, f.front));
  return o;
}

Camera Orbit::apply(Camera camera) const {
  const Frame f = frameAbout(up);
  const glm::vec3 direction = std::cos(pitch) * (std::sin(yaw) * f.side + std::cos(yaw) * f.front) + std::sin(pitch) * up;
  camera.target = target;
  camera.position = target + distance * direction;
  camera.up = up;
  if (camera.type == Camera::Type::Orthographic) camera.height = std::max(0.01f, camera.height);
  return camera;
}

void Orbit::turn(float yawRadians, float pitchRadians) {
  yaw += yawRadians;
  pitch = std::clamp(pitch + pitchRadians, -kMaxPitch, kMaxPitch);
}

void Orbit::zoom(float factor) { distance = std::clamp(distance * factor, kMinDistance, kMaxDistance); }

void Orbit::pan(glm::vec2 delta) {
  const Camera c = apply(Camera{});
  const glm::vec3 forward = glm::normalize(c.target - c.position);
  const glm::vec3 right = glm::normalize(glm::cross(forward, up));
  const glm::vec3 viewUp = glm::cross(right, forward);
  target += (delta.x * right + delta.y * viewUp) * distance;
}

}  // namespace lightpack
