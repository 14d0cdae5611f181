// An orbit camera: a Camera turned about its target, zoomed towards it and panned across the
// view, as the desktop viewer and the web pages do on a drag.
#pragma once

#include "lightpack/scene.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace lightpack {

struct Orbit {
  glm::vec3 target{0};
  glm::vec3 up{0, 1, 0};  ///< unit; yaw turns about it, pitch towards it
  float distance = 10;    ///< from the target, in [kMinDistance, kMaxDistance]
  float yaw = 0;          ///< radians about `up`; 0 looks along −z when `up` is +y
  float pitch = 0.4f;     ///< radians above the plane normal to `up`, within ±kMaxPitch

  static constexpr float kMaxPitch = 1.5533430f;  // 89°: the view never flips over a pole
  static constexpr float kMinDistance = 0.05f, kMaxDistance = 1e4f;

  /// The orbit that `camera.apply()` gives back `camera` from (its position, target and up).
  static Orbit from(const Camera& camera);
  /// `camera` placed on this orbit: position, target and up (its projection kept).
  Camera apply(Camera camera) const;
  /// Turns by `yawRadians` about the up axis and `pitchRadians` towards it (clamped short of the poles).
  void turn(float yawRadians, float pitchRadians);
  /// Scales the distance by `factor` (< 1 closer), within [kMinDistance, kMaxDistance].
  void zoom(float factor);
  /// Moves the target across the view by `delta` (right, up) in units of the distance.
  void pan(glm::vec2 delta);
};

}  // namespace lightpack
