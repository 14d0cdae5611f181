#include "assignment/surfaces.hpp"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace lightpack::assignment {

namespace {

// The point of triangle abc closest to p: Ericson, Real-Time Collision Detection, 5.1.5 (the
// Voronoi regions of the vertices, then the edges, then the face).
glm::vec3 closestOnTriangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const float denominator = 1 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

// Whether the ray origin + t·dir (t > 0) crosses triangle abc: Möller and Trumbore, "Fast,
// Minimum Storage Ray/Triangle Intersection" (1997).
bool crosses(glm::vec3 origin, glm::vec3 dir, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 e1 = b - a, e2 = c - a, pv = glm::cross(dir, e2);
  const float det = glm::dot(e1, pv);
  if (std::abs(det) < 1e-12f) return false;  // parallel to the plane
  const glm::vec3 tv = origin - a;
  const float u = glm::dot(tv, pv) / det;
  if (u < 0 || u > 1) return false;
  const glm::vec3 qv = glm::cross(tv, e1);
  const float v = glm::dot(dir, qv) / det;
  if (v < 0 || u + v > 1) return false;
  return glm::dot(e2, qv) / det > 0;
}

const MeshData* meshOf(const SceneAssets& assets, const SceneObject& object) {
  const auto found = assets.meshes.find(object.mesh);
  return found == assets.meshes.end() ? nullptr : &found->second;
}

template <class Visit>  // visit(a, b, c) for each triangle of `mesh`
void forEachTriangle(const MeshData& mesh, Visit visit) {
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    visit(mesh.positions[mesh.indices[i]], mesh.positions[mesh.indices[i + 1]], mesh.positions[mesh.indices[i + 2]]);
  }
}

}  // namespace

SurfaceReach surfaceReach(const Scene& scene, const SceneAssets& assets, glm::vec3 point) {
  SurfaceReach reach{std::numeric_limits<float>::infinity(), 0};
  for (const SceneObject& object : scene.objects) {
    const MeshData* mesh = meshOf(assets, object);
    if (!mesh) continue;
    const glm::mat4 world = object.worldMatrix();
    const auto toWorld = [&](glm::vec3 p) { return glm::vec3(world * glm::vec4(p, 1)); };
    forEachTriangle(*mesh, [&](glm::vec3 a, glm::vec3 b, glm::vec3 c) {
      a = toWorld(a), b = toWorld(b), c = toWorld(c);
      reach.nearest = std::min(reach.nearest, glm::distance(point, closestOnTriangle(point, a, b, c)));
      // The farthest point of a triangle is one of its corners.
      reach.farthest = std::max({reach.farthest, glm::distance(point, a), glm::distance(point, b), glm::distance(point, c)});
    });
  }
  return reach;
}

std::vector<int> enclosingObjects(const Scene& scene, const SceneAssets& assets, glm::vec3 point) {
  // Directions off every axis and diagonal, so no ray runs along a built-in mesh's edges.
  constexpr std::array<glm::vec3, 3> kDirections{glm::vec3{0.5383f, 0.7012f, 0.4674f}, glm::vec3{-0.3120f, 0.8346f, -0.4541f},
                                                glm::vec3{0.6931f, -0.2716f, -0.6679f}};
  std::vector<int> enclosing;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const MeshData* mesh = meshOf(assets, scene.objects[i]);
    if (!mesh || !mesh->closed) continue;
    // Crossings are counted in the mesh's own space: parity survives any invertible transform.
    const glm::mat4 world = scene.objects[i].worldMatrix();
    if (std::abs(glm::determinant(world)) < 1e-20f) continue;
    const glm::mat4 toLocal = glm::inverse(world);
    const glm::vec3 origin = glm::vec3(toLocal * glm::vec4(point, 1));
    int insideVotes = 0;
    for (const glm::vec3 worldDir : kDirections) {
      const glm::vec3 dir = glm::vec3(toLocal * glm::vec4(worldDir, 0));
      int crossings = 0;
      forEachTriangle(*mesh, [&](glm::vec3 a, glm::vec3 b, glm::vec3 c) { crossings += crosses(origin, dir, a, b, c); });
      insideVotes += crossings % 2;
    }
    if (insideVotes >= 2) enclosing.push_back(static_cast<int>(i));
  }
  return enclosing;
}

}  // namespace lightpack::assignment
