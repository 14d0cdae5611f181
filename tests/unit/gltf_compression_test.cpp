// KHR_draco_mesh_compression (src/gltf/gltf_compression.cpp): glTF files made here with Draco's
// own encoder (Debian's libdraco; gltfpack writes no Draco) from the built-in sphere load as the
// sphere; a corrupt one is refused with a message naming the primitive. (EXT_meshopt_compression
// is checked on gltfpack's own files: tests/tools/gltfpack_file.sh.)
#include "test_support.hpp"
#include "lightpack/error.hpp"
#include "lightpack/gltf.hpp"
#include "lightpack/mesh.hpp"

#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

namespace lightpack {
namespace {

using nlohmann::json;
using test_support::base64;

// `mesh` as Draco bytes (positions, normals and glTF's v-down UVs per corner), with the unique
// ids of the three attributes and the decoded point and face counts.
struct Encoded {
  std::string bytes;
  int position, normal, uv;
  std::size_t points, faces;
};

Encoded dracoOf(const MeshData& mesh, int method) {
  draco::TriangleSoupMeshBuilder builder;
  const auto faces = static_cast<int>(mesh.indices.size() / 3);
  builder.Start(faces);
  const int pos = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
  const int nrm = builder.AddAttribute(draco::GeometryAttribute::NORMAL, 3, draco::DT_FLOAT32);
  const int tex = builder.AddAttribute(draco::GeometryAttribute::TEX_COORD, 2, draco::DT_FLOAT32);
  for (int f = 0; f < faces; ++f) {
    const std::uint32_t* i = &mesh.indices[3 * static_cast<std::size_t>(f)];
    glm::vec2 uv[3];
    for (int c = 0; c < 3; ++c) uv[c] = {mesh.uvs[i[c]].x, 1 - mesh.uvs[i[c]].y};
    builder.SetAttributeValuesForFace(pos, draco::FaceIndex(f), &mesh.positions[i[0]], &mesh.positions[i[1]], &mesh.positions[i[2]]);
    builder.SetAttributeValuesForFace(nrm, draco::FaceIndex(f), &mesh.normals[i[0]], &mesh.normals[i[1]], &mesh.normals[i[2]]);
    builder.SetAttributeValuesForFace(tex, draco::FaceIndex(f), &uv[0], &uv[1], &uv[2]);
  }
  const std::unique_ptr<draco::Mesh> built = builder.Finalize();
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 16);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, 14);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, 16);
  encoder.SetEncodingMethod(method);
  draco::EncoderBuffer buffer;
  EXPECT_TRUE(encoder.EncodeMeshToBuffer(*built, &buffer).ok());
  return {std::string(buffer.data(), buffer.size()), static_cast<int>(built->attribute(pos)->unique_id()),
          static_cast<int>(built->attribute(nrm)->unique_id()), static_cast<int>(built->attribute(tex)->unique_id()),
          built->num_points(), built->num_faces()};
}

// A glTF document whose one primitive is `e`, as KHR_draco_mesh_compression says: accessors
// with counts and types but no data of their own.
std::string gltfOf(const Encoded& e) {
  auto accessor = [&](const char* type, std::size_t count, int componentType) {
    return json{{"componentType", componentType}, {"count", count}, {"type", type}};
  };
  json position = accessor("VEC3", e.points, 5126);
  position["min"] = {-0.5, -0.5, -0.5};
  position["max"] = {0.5, 0.5, 0.5};
  json doc{
      {"asset", {{"version", "2.0"}}},
      {"extensionsUsed", {"KHR_draco_mesh_compression"}},
      {"extensionsRequired", {"KHR_draco_mesh_compression"}},
      {"buffers", {{{"byteLength", e.bytes.size()}, {"uri", "data:application/octet-stream;base64," + base64(e.bytes)}}}},
      {"bufferViews", {{{"buffer", 0}, {"byteLength", e.bytes.size()}}}},
      {"accessors", {position, accessor("VEC3", e.points, 5126), accessor("VEC2", e.points, 5126), accessor("SCALAR", 3 * e.faces, 5125)}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}}, {"indices", 3},
                                    {"extensions", {{"KHR_draco_mesh_compression", {{"bufferView", 0},
                                                     {"attributes", {{"POSITION", e.position}, {"NORMAL", e.normal}, {"TEXCOORD_0", e.uv}}}}}}}}}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"scenes", {{{"nodes", {0}}}}},
      {"scene", 0}};
  return doc.dump();
}

MeshData load(const std::string& text) {
  const LoadedScene scene = loadGltfFromMemory({text.begin(), text.end()}, false, ".", "draco.gltf");
  return scene.assets.meshes.at("#mesh0.0");
}

float area(const MeshData& m) {
  float sum = 0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    sum += glm::length(glm::cross(b - a, c - a)) / 2;
  }
  return sum;
}

TEST(GltfDraco, ASequentiallyEncodedSphereLoadsCornerForCorner) {
  const MeshData sphere = makeSphere(16, 8);
  const MeshData loaded = load(gltfOf(dracoOf(sphere, draco::MESH_SEQUENTIAL_ENCODING)));
  ASSERT_EQ(loaded.indices.size(), sphere.indices.size());
  for (std::size_t c = 0; c < sphere.indices.size(); ++c) {
    const std::uint32_t want = sphere.indices[c], got = loaded.indices[c];
    EXPECT_LT(glm::length(loaded.positions[got] - sphere.positions[want]), 1e-4f) << "corner " << c;
    EXPECT_LT(glm::length(loaded.normals[got] - sphere.normals[want]), 1e-3f) << "corner " << c;
    EXPECT_LT(glm::length(loaded.uvs[got] - sphere.uvs[want]), 1e-4f) << "corner " << c;  // v flipped twice
  }
}

TEST(GltfDraco, AnEdgebreakerEncodedSphereKeepsItsTrianglesAndArea) {
  // Edgebreaker reorders faces and points: the same number of triangles, the same area, every
  // vertex on the sphere.
  const MeshData sphere = makeSphere(16, 8);
  const MeshData loaded = load(gltfOf(dracoOf(sphere, draco::MESH_EDGEBREAKER_ENCODING)));
  EXPECT_EQ(loaded.indices.size(), sphere.indices.size());
  EXPECT_NEAR(area(loaded), area(sphere), 1e-3f);
  for (const glm::vec3& p : loaded.positions) EXPECT_NEAR(glm::length(p), 0.5f, 1e-4f);
}

TEST(GltfDraco, CorruptBytesAndMismatchedCountsAreRefusedByName) {
  Encoded e = dracoOf(makeSphere(16, 8), draco::MESH_EDGEBREAKER_ENCODING);
  Encoded corrupt = e;
  corrupt.bytes = "DRACO" + std::string(corrupt.bytes.size() - 5, '\x7f');
  const auto messageOf = [](const Encoded& encoded) {
    try {
      load(gltfOf(encoded));
    } catch (const Error& error) {
      return std::string(error.what());
    }
    return std::string("(loaded)");
  };
  EXPECT_NE(messageOf(corrupt).find("meshes[0].primitives[0].extensions.KHR_draco_mesh_compression is not a Draco mesh"),
            std::string::npos) << messageOf(corrupt);
  Encoded miscounted = e;
  miscounted.points += 1;
  EXPECT_NE(messageOf(miscounted).find("has count " + std::to_string(miscounted.points) + ", the Draco mesh " + std::to_string(e.points)),
            std::string::npos) << messageOf(miscounted);
}

}  // namespace
}  // namespace lightpack
