// MikkTSpace tangents, written from Mikkelsen's description (2008 thesis, ch. 3-4: per-face
// tangents from the UV derivatives, grouped per vertex by the faces around it that keep the UV
// orientation, each face weighted by its angle at the vertex). Steps as he orders them:
// weld, face tangents, neighbours, groups, group tangents, per-corner results.
#include "lightpack/tangents.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <unordered_map>
#include <utility>

namespace lightpack {
namespace {

// MikkTSpace's test for "not zero": anything above the smallest normal float.
bool notZero(float x) { return std::fabs(x) > FLT_MIN; }
bool notZero(const glm::vec3& v) { return notZero(v.x) || notZero(v.y) || notZero(v.z); }

glm::vec3 normalizedOrZero(const glm::vec3& v) { return notZero(v) ? glm::normalize(v) : glm::vec3(0); }

// `v` less its component along unit `n`, normalized (0 when nothing is left).
glm::vec3 projectedOnto(const glm::vec3& v, const glm::vec3& n) { return normalizedOrZero(v - n * glm::dot(n, v)); }

// A unit vector at right angles to unit `n`, for a vertex no face gives a tangent to.
glm::vec3 anyPerpendicular(const glm::vec3& n) {
  const glm::vec3 axis = std::fabs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(axis - n * glm::dot(n, axis));
}

// Step 1: corners whose position, normal and UV are equal share one id (a file may keep such
// copies apart; the algorithm treats them as one vertex). -0 and +0 compare equal, as floats do.
std::vector<std::uint32_t> weldedIds(const MeshData& mesh, const std::vector<glm::vec2>& uv) {
  using Key = std::array<float, 8>;
  struct Hash {
    std::size_t operator()(const Key& k) const {  // FNV-1a over the floats' bits, 64-bit (size_t is 32 on the web)
      std::uint64_t h = 1469598103934665603ull;
      for (float f : k) {
        std::uint32_t bits = 0;
        std::memcpy(&bits, &f, sizeof bits);
        h = (h ^ bits) * 1099511628211ull;
      }
      return static_cast<std::size_t>(h ^ (h >> 32));
    }
  };
  std::unordered_map<Key, std::uint32_t, Hash> ids;
  ids.reserve(mesh.positions.size());
  std::vector<std::uint32_t> out(mesh.positions.size());
  for (std::size_t v = 0; v < out.size(); ++v) {
    const glm::vec3 &p = mesh.positions[v], &n = mesh.normals[v];
    Key key{p.x, p.y, p.z, n.x, n.y, n.z, uv[v].x, uv[v].y};
    for (float& f : key) f += 0.0f;  // -0 + 0 = +0
    out[v] = ids.try_emplace(key, static_cast<std::uint32_t>(v)).first->second;
  }
  return out;
}

struct Face {
  glm::vec3 tangent{0};       // unit dP/du; 0 where the UV triangle has no area
  bool preserving = false;    // the UV triangle winds as the 3D one does: w = +1
  bool groupWithAny = false;  // no UV area, or no dP/du or dP/dv: joins groups, starts none
  bool degenerate = false;    // two of its corners share a position
  std::array<int, 3> neighbour{-1, -1, -1};  // the face across edge (k, k+1)
  std::array<int, 3> group{-1, -1, -1};      // each corner's group
};

// Step 2: dP/du of a triangle from its UV derivatives (Mikkelsen eq. 18: the tangent is
// (Δv₂·Δp₁ − Δv₁·Δp₂) / (Δu₁Δv₂ − Δv₁Δu₂)).
Face faceOf(const std::array<glm::vec3, 3>& p, const std::array<glm::vec2, 3>& t) {
  Face face;
  const glm::vec3 d1 = p[1] - p[0], d2 = p[2] - p[0];
  const glm::vec2 t21 = t[1] - t[0], t31 = t[2] - t[0];
  const float signedArea = t21.x * t31.y - t21.y * t31.x;
  face.preserving = signedArea > 0;
  const glm::vec3 alongU = t31.y * d1 - t21.y * d2;   // dP/du × signedArea
  const glm::vec3 alongV = -t31.x * d1 + t21.x * d2;  // dP/dv × signedArea (eq. 19)
  if (!notZero(signedArea)) {
    face.groupWithAny = true;
    return face;
  }
  const float area = std::fabs(signedArea);
  face.groupWithAny = !notZero(glm::length(alongU) / area) || !notZero(glm::length(alongV) / area);
  if (notZero(alongU)) face.tangent = glm::normalize(alongU) * (face.preserving ? 1.0f : -1.0f);
  return face;
}

// Step 3: faces sharing an edge with opposite winding are neighbours (each edge pairs once, with
// the first face in the mesh's order that has it). Directed edges sorted by (from, to), then
// corner: a binary search finds an edge's twin.
void findNeighbours(const std::vector<std::uint32_t>& welded, std::vector<Face>& faces) {
  struct Edge {
    std::uint64_t key;  // from << 32 | to
    std::uint32_t corner;
    bool operator<(const Edge& o) const { return key != o.key ? key < o.key : corner < o.corner; }
  };
  auto key = [](std::uint32_t from, std::uint32_t to) { return (std::uint64_t{from} << 32) | to; };
  std::vector<Edge> edges;
  edges.reserve(welded.size());
  for (std::size_t c = 0; c < welded.size(); ++c) {
    if (!faces[c / 3].degenerate) edges.push_back({key(welded[c], welded[c - c % 3 + (c + 1) % 3]), static_cast<std::uint32_t>(c)});
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t c = 0; c < welded.size(); ++c) {
    Face& face = faces[c / 3];
    if (face.degenerate || face.neighbour[c % 3] >= 0) continue;
    const std::uint64_t twin = key(welded[c - c % 3 + (c + 1) % 3], welded[c]);
    for (auto e = std::lower_bound(edges.begin(), edges.end(), Edge{twin, 0}); e != edges.end() && e->key == twin; ++e) {
      Face& other = faces[e->corner / 3];
      if (e->corner / 3 == c / 3 || other.neighbour[e->corner % 3] >= 0) continue;
      face.neighbour[c % 3] = static_cast<int>(e->corner / 3);
      other.neighbour[e->corner % 3] = static_cast<int>(c / 3);
      break;
    }
  }
}

struct Group {
  std::uint32_t vertex;  // the welded vertex it is about
  bool preserving;
  std::vector<int> faces;
};

// Step 4: a group is the faces around one vertex reached across edges through that vertex
// without a change of UV orientation. A group-with-any face takes the first group's orientation
// (the one order dependency, as in Mikkelsen's reference).
void growGroup(int start, int groupIndex, std::vector<Group>& groups, const std::vector<std::uint32_t>& welded, std::vector<Face>& faces,
               std::vector<int>& pending) {
  pending.assign(1, start);
  while (!pending.empty()) {
    const auto f = static_cast<std::size_t>(pending.back());
    pending.pop_back();
    Face& face = faces[f];
    Group& group = groups[static_cast<std::size_t>(groupIndex)];
    int i = 0;
    while (i < 3 && welded[3 * f + static_cast<std::size_t>(i)] != group.vertex) ++i;
    if (i == 3 || face.group[i] >= 0) continue;  // (i == 3 cannot happen: neighbours share the vertex)
    if (face.groupWithAny && face.group == std::array<int, 3>{-1, -1, -1}) face.preserving = group.preserving;
    if (face.preserving != group.preserving) continue;
    face.group[i] = groupIndex;
    group.faces.push_back(static_cast<int>(f));
    for (int across : {face.neighbour[i], face.neighbour[(i + 2) % 3]}) {
      if (across >= 0) pending.push_back(across);
    }
  }
}

std::vector<Group> buildGroups(const std::vector<std::uint32_t>& welded, std::vector<Face>& faces) {
  std::vector<Group> groups;
  std::vector<int> pending;  // growGroup's work list, kept between groups
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (faces[f].degenerate) continue;
    if (faces[f].groupWithAny) continue;  // joins a group that reaches it; starts none (as the reference)
    for (int k = 0; k < 3; ++k) {
      if (faces[f].group[k] >= 0) continue;
      groups.push_back({welded[3 * f + k], faces[f].preserving, {}});
      growGroup(static_cast<int>(f), static_cast<int>(groups.size() - 1), groups, welded, faces, pending);
    }
  }
  return groups;
}

// Step 5: the group's tangent, each face's tangent projected into the vertex's tangent plane
// and weighted by the face's angle at the vertex (measured in that plane).
glm::vec3 groupTangent(const Group& group, const MeshData& mesh, const std::vector<std::uint32_t>& welded, const std::vector<Face>& faces) {
  glm::vec3 sum{0};
  for (int f : group.faces) {
    const auto base = 3 * static_cast<std::size_t>(f);
    int i = 0;
    while (welded[base + static_cast<std::size_t>(i)] != group.vertex) ++i;
    auto position = [&](int k) { return mesh.positions[mesh.indices[base + static_cast<std::size_t>((k + 3) % 3)]]; };
    const glm::vec3 n = mesh.normals[mesh.indices[base + static_cast<std::size_t>(i)]];
    const glm::vec3 e1 = projectedOnto(position(i - 1) - position(i), n);
    const glm::vec3 e2 = projectedOnto(position(i + 1) - position(i), n);
    const float angle = std::acos(std::clamp(glm::dot(e1, e2), -1.0f, 1.0f));
    sum += angle * projectedOnto(faces[static_cast<std::size_t>(f)].tangent, n);
  }
  return normalizedOrZero(sum);
}

// Step 6, each corner's tangent: its group's; a corner in no group (of a degenerate or
// group-with-any face no group reached) borrows one of the same welded vertex, and a corner
// nothing gives a tangent to gets any perpendicular (w = +1: glTF needs a unit tangent).
std::vector<glm::vec4> cornerTangents(const MeshData& mesh, const std::vector<std::uint32_t>& welded, const std::vector<Face>& faces,
                                      const std::vector<Group>& groups) {
  std::vector<glm::vec4> groupResult;
  for (const Group& g : groups) groupResult.push_back(glm::vec4(groupTangent(g, mesh, welded, faces), g.preserving ? 1.0f : -1.0f));
  std::vector<int> groupOfVertex(mesh.positions.size(), -1);  // by welded id: the first group of a corner on it
  for (std::size_t c = 0; c < mesh.indices.size(); ++c) {
    const int g = faces[c / 3].group[c % 3];
    if (g >= 0 && groupOfVertex[welded[c]] < 0) groupOfVertex[welded[c]] = g;
  }
  std::vector<glm::vec4> out(mesh.indices.size());
  for (std::size_t c = 0; c < out.size(); ++c) {
    const int own = faces[c / 3].group[c % 3], g = own >= 0 ? own : groupOfVertex[welded[c]];
    out[c] = g >= 0 ? groupResult[static_cast<std::size_t>(g)] : glm::vec4(0);
    const glm::vec3 n = mesh.normals[mesh.indices[c]];
    if (!notZero(glm::vec3(out[c]))) out[c] = glm::vec4(anyPerpendicular(n), 1);
  }
  return out;
}

// Copies vertex `v` (every attribute) to the end of the mesh; returns the copy's index.
std::uint32_t copyVertex(MeshData& mesh, std::uint32_t v) {
  mesh.positions.push_back(mesh.positions[v]);
  mesh.normals.push_back(mesh.normals[v]);
  if (!mesh.uvs.empty()) mesh.uvs.push_back(mesh.uvs[v]);
  if (!mesh.uvs1.empty()) mesh.uvs1.push_back(mesh.uvs1[v]);
  if (!mesh.colors.empty()) mesh.colors.push_back(mesh.colors[v]);
  mesh.tangents.emplace_back(0);
  return static_cast<std::uint32_t>(mesh.positions.size() - 1);
}

// Stores each corner's tangent on its vertex, splitting a vertex whose corners disagree.
void storeTangents(MeshData& mesh, const std::vector<glm::vec4>& corners) {
  const std::size_t original = mesh.positions.size();
  mesh.tangents.assign(original, glm::vec4(0));
  std::vector<bool> set(original, false);
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> copies;  // vertex → its split copies
  for (std::size_t c = 0; c < corners.size(); ++c) {
    const std::uint32_t v = mesh.indices[c];
    if (!set[v]) {
      mesh.tangents[v] = corners[c];
      set[v] = true;
      continue;
    }
    if (mesh.tangents[v] == corners[c]) continue;
    std::vector<std::uint32_t>& own = copies[v];
    const auto same = std::find_if(own.begin(), own.end(), [&](std::uint32_t k) { return mesh.tangents[k] == corners[c]; });
    if (same != own.end()) {
      mesh.indices[c] = *same;
      continue;
    }
    const std::uint32_t copy = copyVertex(mesh, v);
    mesh.tangents[copy] = corners[c];
    own.push_back(copy);
    mesh.indices[c] = copy;
  }
}

}  // namespace

void generateTangents(MeshData& mesh, int uvSet) {
  const std::vector<glm::vec2>& uv = uvSet == 1 ? mesh.uvs1 : mesh.uvs;
  if (uv.size() != mesh.positions.size() || mesh.normals.size() != mesh.positions.size() || mesh.indices.size() % 3 != 0) return;
  const std::vector<std::uint32_t> welded = weldedIds(mesh, uv);
  std::vector<std::uint32_t> cornerIds(mesh.indices.size());
  for (std::size_t c = 0; c < cornerIds.size(); ++c) cornerIds[c] = welded[mesh.indices[c]];
  std::vector<Face> faces;
  faces.reserve(mesh.indices.size() / 3);
  for (std::size_t f = 0; f * 3 < mesh.indices.size(); ++f) {
    const std::uint32_t* i = &mesh.indices[3 * f];
    faces.push_back(faceOf({mesh.positions[i[0]], mesh.positions[i[1]], mesh.positions[i[2]]}, {uv[i[0]], uv[i[1]], uv[i[2]]}));
    const glm::vec3 &p0 = mesh.positions[i[0]], &p1 = mesh.positions[i[1]], &p2 = mesh.positions[i[2]];
    faces.back().degenerate = p0 == p1 || p0 == p2 || p1 == p2;  // (welded corners share a position too)
  }
  findNeighbours(cornerIds, faces);
  const std::vector<Group> groups = buildGroups(cornerIds, faces);
  storeTangents(mesh, cornerTangents(mesh, cornerIds, faces, groups));
}

}  // namespace lightpack
