// MikkTSpace tangents (src/assets/tangents.cpp) against tangents worked out by hand: each face's
// dP/du, the handedness of mirrored UVs, the angle weights at a shared vertex, projection onto the
// vertex normal, split vertices, welding and degenerate faces; and against the tangents Blender's
// glTF exporter wrote (tests/gltf/make_blender_tangents.py), stripped from the file and made again.
#include "lightpack/gltf.hpp"
#include "lightpack/mesh.hpp"
#include "lightpack/tangents.hpp"

#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace lightpack {
namespace {

constexpr float kEps = 1e-6f;

void expectNear(const glm::vec4& got, const glm::vec4& want, float eps = kEps) {
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[i], want[i], eps) << "component " << i;
}

// A flat square in z = 0 (normal +Z, two counter-clockwise triangles), UV of corner (x, y) from `uv`.
template <class Uv>
MeshData square(Uv uv) {
  MeshData m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.normals.assign(4, {0, 0, 1});
  for (const glm::vec3& p : m.positions) m.uvs.push_back(uv(p));
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

TEST(Tangents, AlongIncreasingUWithPlusOneWhereTheUvsAreNotMirrored) {
  MeshData m = square([](glm::vec3 p) { return glm::vec2(p.x, p.y); });
  generateTangents(m);
  ASSERT_EQ(m.tangents.size(), 4u);
  for (const glm::vec4& t : m.tangents) expectNear(t, {1, 0, 0, 1});
}

TEST(Tangents, MirroredUvsGiveMinusOneSoTheBitangentStillFollowsV) {
  // u = 1 - x: dP/du = -X; B = cross(N, T) * w = cross(+Z, -X) * -1 = +Y = dP/dv.
  MeshData m = square([](glm::vec3 p) { return glm::vec2(1 - p.x, p.y); });
  generateTangents(m);
  for (const glm::vec4& t : m.tangents) expectNear(t, {-1, 0, 0, -1});
}

TEST(Tangents, RotatedUvsTurnTheTangent) {
  // u = y, v = 1 - x (the UVs turned a quarter): dP/du = +Y, and the turn keeps handedness.
  MeshData m = square([](glm::vec3 p) { return glm::vec2(p.y, 1 - p.x); });
  generateTangents(m);
  for (const glm::vec4& t : m.tangents) expectNear(t, {0, 1, 0, 1});
}

TEST(Tangents, ProjectedIntoTheVertexNormalsPlane) {
  // One face with dP/du = +X; a vertex normal tilted towards +X leaves X - n (n.X), normalized.
  MeshData m = square([](glm::vec3 p) { return glm::vec2(p.x, p.y); });
  const glm::vec3 n = glm::normalize(glm::vec3(1, 0, 1));
  m.normals[0] = n;
  generateTangents(m);
  const glm::vec3 want = glm::normalize(glm::vec3(1, 0, 0) - n * n.x);  // (1, 0, -1) / sqrt 2
  expectNear(m.tangents[0], glm::vec4(want, 1));
  expectNear(m.tangents[2], {1, 0, 0, 1});
}

TEST(Tangents, EachFaceWeightedByItsAngleAtTheVertex) {
  // Vertex 0 at the origin is shared by face A (90 degrees there, dP/du = +X) and face B
  // (45 degrees there; u = x, v = y - x on it, so dP/du = (1, 1, 0) / sqrt 2).
  MeshData m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 1, 0}};
  m.normals.assign(4, {0, 0, 1});
  m.uvs = {{0, 0}, {1, 0}, {0, 1}, {-1, 2}};
  m.indices = {0, 1, 2, 0, 2, 3};
  generateTangents(m);
  const float pi = glm::pi<float>();
  const glm::vec3 want = glm::normalize(pi / 2 * glm::vec3(1, 0, 0) + pi / 4 * glm::vec3(1, 1, 0) / std::sqrt(2.0f));
  expectNear(m.tangents[0], glm::vec4(want, 1));
  expectNear(m.tangents[1], {1, 0, 0, 1});  // face A alone
  expectNear(m.tangents[3], glm::vec4(glm::normalize(glm::vec3(1, 1, 0)), 1));  // face B alone
  EXPECT_EQ(m.positions.size(), 4u);  // one group per vertex: nothing split
}

TEST(Tangents, AVertexWhereTheUvOrientationFlipsIsSplit) {
  // Face B's UVs are mirrored (u grows towards -X on it): vertices 0 and 2, on both faces, get
  // a copy each, with (-1, 0, 0, -1) for face B; the copies keep every other attribute.
  MeshData m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
  m.normals.assign(4, {0, 0, 1});
  m.uvs = {{0, 0}, {1, 0}, {0, 1}, {1, 0}};
  m.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 1}};
  m.indices = {0, 1, 2, 0, 2, 3};
  generateTangents(m);
  ASSERT_EQ(m.positions.size(), 6u);
  ASSERT_EQ(m.colors.size(), 6u);
  for (int corner : {0, 1, 2}) expectNear(m.tangents[m.indices[corner]], {1, 0, 0, 1});
  for (int corner : {3, 4, 5}) expectNear(m.tangents[m.indices[corner]], {-1, 0, 0, -1});
  EXPECT_EQ(m.indices[0], 0u);
  EXPECT_NE(m.indices[3], 0u);
  EXPECT_EQ(m.positions[m.indices[3]], m.positions[0]);
  EXPECT_EQ(m.colors[m.indices[4]], m.colors[2]);
}

TEST(Tangents, CopiesOfOneVertexAreWeldedAsOneUnindexedTrianglesGiveTheIndexedResult) {
  MeshData indexed = makeSphere(12, 6);
  MeshData unindexed;
  for (std::uint32_t i : indexed.indices) {
    unindexed.positions.push_back(indexed.positions[i]);
    unindexed.normals.push_back(indexed.normals[i]);
    unindexed.uvs.push_back(indexed.uvs[i]);
    unindexed.indices.push_back(static_cast<std::uint32_t>(unindexed.indices.size()));
  }
  generateTangents(indexed);
  generateTangents(unindexed);
  for (std::size_t c = 0; c < indexed.indices.size(); ++c) {
    expectNear(unindexed.tangents[unindexed.indices[c]], indexed.tangents[indexed.indices[c]]);
  }
}

TEST(Tangents, TheSpheresFollowItsLongitude) {
  // makeSphere: u = phi / 2 pi, position (sin t cos phi, cos t, -sin t sin phi) / 2, so dP/du
  // points along (-sin phi, 0, -cos phi); w = +1 (v grows towards +Y). The poles are left out,
  // and the seam, where faces lie on one side only and the chord is half a segment off.
  MeshData m = makeSphere(64, 32);
  generateTangents(m);
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const glm::vec3 n = m.normals[v];
    if (std::fabs(n.y) > 0.99f || m.uvs[v].x == 0 || m.uvs[v].x == 1) continue;
    const float phi = std::atan2(-n.z, n.x);
    expectNear(m.tangents[v], {-std::sin(phi), 0, -std::cos(phi), 1}, 1e-4f);
  }
}

TEST(Tangents, ADegenerateFaceBorrowsItsVertexsTangentAndNoFaceLeavesAZeroTangent) {
  MeshData m = square([](glm::vec3 p) { return glm::vec2(p.x, p.y); });
  m.indices.insert(m.indices.end(), {1, 1, 2});  // two corners on one vertex
  m.positions.push_back({5, 5, 0});               // a vertex with UV area 0 on its own face
  m.positions.push_back({6, 5, 0});
  m.positions.push_back({5, 6, 0});
  for (int i = 0; i < 3; ++i) m.normals.push_back({0, 0, 1}), m.uvs.push_back({0.5f, 0.5f});
  m.indices.insert(m.indices.end(), {4, 5, 6});
  generateTangents(m);
  expectNear(m.tangents[m.indices[6]], {1, 0, 0, 1});
  for (std::uint32_t v : {4u, 5u, 6u}) {
    EXPECT_NEAR(glm::length(glm::vec3(m.tangents[v])), 1, kEps);
    EXPECT_NEAR(glm::dot(glm::vec3(m.tangents[v]), m.normals[v]), 0, kEps);
  }
}

TEST(Tangents, TheSecondUvSetWhenAskedAndNothingWithoutIt) {
  MeshData m = square([](glm::vec3 p) { return glm::vec2(p.x, p.y); });
  generateTangents(m, 1);
  EXPECT_TRUE(m.tangents.empty());
  for (const glm::vec3& p : m.positions) m.uvs1.push_back({p.y, 1 - p.x});
  generateTangents(m, 1);
  for (const glm::vec4& t : m.tangents) expectNear(t, {0, 1, 0, 1});
}

// Blender computes MikkTSpace with its own (C++) implementation and exports it as TANGENT; the
// same file with TANGENT taken out gets lightpack's. Compared corner by corner (lightpack may
// split vertices differently): the same sign everywhere, directions within 1e-4 (measured:
// 4.3e-5 on Suzanne, 1e-6 on the torus; the file's UVs are Blender's v-flipped twice in float).
TEST(Tangents, WithTheFilesTangentsTakenOutLightpackMakesWhatBlenderExported) {
  const std::filesystem::path file = std::filesystem::path(LIGHTPACK_SOURCE_DIR) / "tests/gltf/blender/tangents.gltf";
  std::ifstream in(file);
  nlohmann::json json = nlohmann::json::parse(in);
  const LoadedScene withTangents = loadGltf(file);
  for (auto& mesh : json["meshes"]) mesh["primitives"][0]["attributes"].erase("TANGENT");
  const std::string stripped = json.dump();
  const LoadedScene recomputed = loadGltfFromMemory({stripped.begin(), stripped.end()}, false, file.parent_path(), "stripped");
  for (const char* key : {"#mesh0.0", "#mesh1.0"}) {
    const MeshData &want = withTangents.assets.meshes.at(key), &got = recomputed.assets.meshes.at(key);
    ASSERT_EQ(got.indices.size(), want.indices.size()) << key;
    ASSERT_EQ(got.tangents.size(), got.positions.size()) << key << ": no tangents made";
    int mirrored = 0;
    float worst = 0;
    for (std::size_t c = 0; c < want.indices.size(); ++c) {
      const glm::vec4 a = want.tangents[want.indices[c]], b = got.tangents[got.indices[c]];
      ASSERT_EQ(a.w, b.w) << key << " corner " << c;
      worst = std::max(worst, glm::length(glm::vec3(a) - glm::vec3(b)));
      mirrored += a.w < 0;
    }
    EXPECT_LT(worst, 1e-4f) << key;
    if (std::string(key) == "#mesh0.0") {
      EXPECT_GT(mirrored, 1000) << "Suzanne's mirrored half";
    }
  }
}

}  // namespace
}  // namespace lightpack
