#include "lightpack/file_io.hpp"
#include "lightpack/mesh.hpp"

#include "lightpack/error.hpp"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

namespace lightpack {

MeshData makePlane() {
  MeshData m;
  m.positions = {{-0.5f, 0, 0.5f}, {0.5f, 0, 0.5f}, {0.5f, 0, -0.5f}, {-0.5f, 0, -0.5f}};
  m.normals.assign(4, {0, 1, 0});
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.indices = {0, 1, 2, 0, 2, 3};
  m.closed = false;
  return m;
}

MeshData makeCube() {
  MeshData m;
  // Each face: normal n, and two axes u, v with u × v = n, so corners wind counter-clockwise.
  const glm::vec3 faces[6][3] = {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                 {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                                 {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
  for (const auto& [n, u, v] : faces) {
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    const glm::vec2 corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const glm::vec2 c : corners) {
      m.positions.push_back(0.5f * n + (c.x - 0.5f) * u + (c.y - 0.5f) * v);
      m.normals.push_back(n);
      m.uvs.push_back(c);
    }
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
  }
  m.closed = true;
  return m;
}

MeshData makeSphere(int segments, int rings) {
  MeshData m;
  for (int r = 0; r <= rings; ++r) {
    // Poles and the seam get exact values so that their vertices weld by position.
    const float theta = glm::pi<float>() * static_cast<float>(r) / static_cast<float>(rings);  // from +Y
    const float sinTheta = r == 0 || r == rings ? 0.0f : std::sin(theta);
    const float cosTheta = r == 0 ? 1.0f : r == rings ? -1.0f : std::cos(theta);
    for (int s = 0; s <= segments; ++s) {
      const float phi = s == segments ? 0.0f : glm::two_pi<float>() * static_cast<float>(s) / static_cast<float>(segments);
      const glm::vec3 n{sinTheta * std::cos(phi), cosTheta, -sinTheta * std::sin(phi)};
      m.positions.push_back(0.5f * n);
      m.normals.push_back(n);
      m.uvs.push_back({static_cast<float>(s) / static_cast<float>(segments),
                       1.0f - static_cast<float>(r) / static_cast<float>(rings)});
    }
  }
  const auto row = static_cast<std::uint32_t>(segments + 1);
  for (std::uint32_t r = 0; r < static_cast<std::uint32_t>(rings); ++r) {
    for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(segments); ++s) {
      const std::uint32_t a = r * row + s, b = a + row;
      if (r != 0) m.indices.insert(m.indices.end(), {a, b, a + 1});
      if (r + 1 != static_cast<std::uint32_t>(rings)) m.indices.insert(m.indices.end(), {a + 1, b, b + 1});
    }
  }
  m.closed = true;  // the seam and poles weld by position (isClosed agrees; see tests)
  return m;
}

namespace {

// Vertices welded by exact position, for closedness and smooth normals.
std::vector<std::uint32_t> weldByPosition(const MeshData& mesh) {
  std::map<std::tuple<float, float, float>, std::uint32_t> ids;
  std::vector<std::uint32_t> weld(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3 p = mesh.positions[i];
    weld[i] = ids.emplace(std::tuple{p.x, p.y, p.z}, static_cast<std::uint32_t>(ids.size())).first->second;
  }
  return weld;
}

}  // namespace

bool isClosed(const MeshData& mesh) {
  if (mesh.indices.empty()) return false;
  const std::vector<std::uint32_t> weld = weldByPosition(mesh);
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;  // directed edge -> uses
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = weld[mesh.indices[t + e]], b = weld[mesh.indices[t + (e + 1) % 3]];
      if (a == b) continue;  // degenerate (a pole of the sphere)
      ++edges[{a, b}];
    }
  }
  // Closed and consistently wound: every directed edge once, and its reverse once.
  for (const auto& [edge, uses] : edges) {
    const auto reverse = edges.find({edge.second, edge.first});
    if (uses != 1 || reverse == edges.end() || reverse->second != 1) return false;
  }
  return true;
}

void generateSmoothNormals(MeshData& mesh) {
  const std::vector<std::uint32_t> weld = weldByPosition(mesh);
  std::vector<glm::vec3> sum(mesh.positions.size(), glm::vec3(0));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    // The cross product's length is twice the triangle's area: area weighting for free.
    const glm::vec3 n = glm::cross(mesh.positions[i1] - mesh.positions[i0], mesh.positions[i2] - mesh.positions[i0]);
    for (std::uint32_t i : {i0, i1, i2}) sum[weld[i]] += n;
  }
  mesh.normals.resize(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3 n = sum[weld[i]];
    const float len = glm::length(n);
    mesh.normals[i] = len > 0 ? n / len : glm::vec3(0, 1, 0);
  }
}

namespace {
struct BuiltinMesh {
  const char* name;
  MeshData (*make)();
};
// The one list of built-in meshes: the scene reader, the asset loader and messages use it.
const BuiltinMesh kBuiltinMeshes[] = {
    {"plane", makePlane}, {"cube", makeCube}, {"sphere", [] { return makeSphere(); }}};
}  // namespace

std::vector<std::string> builtinMeshNames() {
  std::vector<std::string> names;
  for (const BuiltinMesh& m : kBuiltinMeshes) names.emplace_back(m.name);
  return names;
}

bool isBuiltinMesh(std::string_view name) {
  return std::any_of(std::begin(kBuiltinMeshes), std::end(kBuiltinMeshes), [&](const BuiltinMesh& m) { return name == m.name; });
}

MeshData makeBuiltinMesh(std::string_view name) {
  for (const BuiltinMesh& m : kBuiltinMeshes) {
    if (name == m.name) return m.make();
  }
  throw Error(fmt::format("\"{}\" is not a built-in mesh", name));
}

MeshData loadObj(const std::filesystem::path& path) {
  std::istringstream in(readFileCapped({path, kMaxMeshFileBytes, "mesh file"}));
  return parseObj(in, path.string());
}

MeshData parseObj(std::istream& in, const std::string& name) {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::string warning, error;
  // No material reader: .mtl files are not followed (materials come from the scene).
  const bool ok = tinyobj::LoadObj(&attrib, &shapes, nullptr, &warning, &error, &in, nullptr, true);
  if (!ok || !error.empty()) {
    std::string why = error.empty() ? warning : error;
    while (!why.empty() && why.back() == '\n') why.pop_back();
    throw Error(fmt::format("{}: not a valid OBJ file: {}", name, why.empty() ? "parse failed" : why));
  }

  MeshData mesh;
  const auto vertexCount = attrib.vertices.size() / 3, normalCount = attrib.normals.size() / 3,
             uvCount = attrib.texcoords.size() / 2;
  bool hasNormals = true;
  std::map<std::tuple<int, int, int>, std::uint32_t> vertexIds;
  for (const tinyobj::shape_t& shape : shapes) {
    std::size_t corner = 0;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      const unsigned count = shape.mesh.num_face_vertices[f];
      if (count != 3) throw Error(fmt::format("{}: face {} of {} has {} corners after triangulation", name, f, shape.name, count));
      for (unsigned k = 0; k < 3; ++k, ++corner) {
        const tinyobj::index_t idx = shape.mesh.indices[corner];
        // tinyobjloader does not check references against the data it read (a truncated file).
        if (idx.vertex_index < 0 || static_cast<std::size_t>(idx.vertex_index) >= vertexCount) {
          throw Error(fmt::format("{}: face {} refers to vertex {} but the file has {}", name, f + 1,
                                  idx.vertex_index + 1, vertexCount));
        }
        if (idx.normal_index >= 0 && static_cast<std::size_t>(idx.normal_index) >= normalCount) {
          throw Error(fmt::format("{}: face {} refers to normal {} but the file has {}", name, f + 1,
                                  idx.normal_index + 1, normalCount));
        }
        if (idx.texcoord_index >= 0 && static_cast<std::size_t>(idx.texcoord_index) >= uvCount) {
          throw Error(fmt::format("{}: face {} refers to texture coordinate {} but the file has {}", name, f + 1,
                                  idx.texcoord_index + 1, uvCount));
        }
        if (idx.normal_index < 0) hasNormals = false;
        const auto key = std::tuple{idx.vertex_index, idx.normal_index, idx.texcoord_index};
        auto [it, inserted] = vertexIds.emplace(key, static_cast<std::uint32_t>(mesh.positions.size()));
        if (inserted) {
          const auto v = static_cast<std::size_t>(idx.vertex_index) * 3;
          mesh.positions.push_back({attrib.vertices[v], attrib.vertices[v + 1], attrib.vertices[v + 2]});
          if (idx.normal_index >= 0) {
            const auto n = static_cast<std::size_t>(idx.normal_index) * 3;
            mesh.normals.push_back(glm::normalize(glm::vec3(attrib.normals[n], attrib.normals[n + 1], attrib.normals[n + 2])));
          } else {
            mesh.normals.push_back({0, 0, 0});
          }
          if (idx.texcoord_index >= 0) {
            const auto t = static_cast<std::size_t>(idx.texcoord_index) * 2;
            mesh.uvs.push_back({attrib.texcoords[t], attrib.texcoords[t + 1]});
          } else {
            mesh.uvs.push_back({0, 0});
          }
        }
        mesh.indices.push_back(it->second);
      }
    }
  }
  if (mesh.indices.empty()) throw Error(fmt::format("{}: has no faces", name));
  for (const glm::vec3& p : mesh.positions) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      throw Error(fmt::format("{}: a vertex position is not finite", name));
    }
  }
  bool normalsFinite = true;
  for (const glm::vec3& n : mesh.normals) normalsFinite &= std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z);
  if (!hasNormals || !normalsFinite) generateSmoothNormals(mesh);
  mesh.closed = isClosed(mesh);
  return mesh;
}

}  // namespace lightpack
