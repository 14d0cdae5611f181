// Where a scene's surfaces are, as the assignment checker asks it of a point (a light): how near
// and how far the surfaces reach, and whether a closed object encloses the point.
#pragma once

#include "lightpack/scene.hpp"
#include "lightpack/scene_assets.hpp"

#include <glm/vec3.hpp>

#include <vector>

namespace lightpack::assignment {

/// The nearest and the farthest any object's surface is from a point (world units); nearest is
/// +infinity when the scene has no triangles.
struct SurfaceReach {
  float nearest;
  float farthest;
};
SurfaceReach surfaceReach(const Scene& scene, const SceneAssets& assets, glm::vec3 point);

/// The indices of the objects whose closed mesh (MeshData::closed) encloses `point`. Inside is
/// an odd number of crossings along a ray, asked along three directions (two of them must agree,
/// so a ray through an edge cannot decide alone).
std::vector<int> enclosingObjects(const Scene& scene, const SceneAssets& assets, glm::vec3 point);

}  // namespace lightpack::assignment
