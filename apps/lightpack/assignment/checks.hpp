// The lecture's assignment, "add attenuation and four light sources, each of which has a
// different color", as checks a teacher can paste into feedback (docs/assignment.md). No GL here:
// what each light adds to the picture is measured by the command (lit shares) and passed in.
#pragma once

#include "lightpack/scene.hpp"
#include "lightpack/scene_assets.hpp"

#include <string>
#include <vector>

namespace lightpack::assignment {

/// What "distinct", "falls off" and "visible" mean; docs/assignment.md gives the reasons.
struct Thresholds {
  int minLights = 4;
  float minHueApart = 30;          ///< degrees of hue between any two coloured lights
  float neutralSaturation = 0.2f;  ///< (max − min) / max of the colour below this: white or grey
  float maxFalloffRatio = 0.5f;    ///< f at the farthest surface at most this × f at the nearest
  float minLitShare = 0.01f;       ///< of the picture's pixels a light alone must brighten
  int minLitStep = 8;              ///< by at least this many 8-bit levels in a channel
};

struct Check {
  std::string name;  ///< "lights", "colours", "falloff", "visible", "placement"
  bool passed;
  std::string detail;  ///< sentences naming each light and its values
};

/// ≥ minLights lights.
Check countCheck(const Scene& scene, const Thresholds& limits);
/// Coloured lights pairwise ≥ minHueApart degrees of hue apart (the hue of the linear colour);
/// white and grey lights count as one colour, so two of them are not distinct.
Check colourCheck(const Scene& scene, const Thresholds& limits);
/// Every light positional, and its distance factor (the scene's falloff, the range's rebase)
/// falls over the scene's surfaces: f(farthest) ≤ maxFalloffRatio × f(nearest), f(nearest) > 0.
Check falloffCheck(const Scene& scene, const SceneAssets& assets, const Thresholds& limits);
/// `litShares[i]`: the share of the picture light i alone brightens (the command renders it).
Check visibilityCheck(const std::vector<float>& litShares, const Thresholds& limits);
/// No light inside a closed object the camera is outside of (a room around both is fine).
Check placementCheck(const Scene& scene, const SceneAssets& assets);

/// The colour's name for the report: "red", "orange", ... by hue; "white or grey"; "black".
std::string colourName(glm::vec3 color, const Thresholds& limits);

}  // namespace lightpack::assignment
