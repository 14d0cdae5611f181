// KHR_draco_mesh_compression (src/gltf/gltf_compression.cpp): glTF files made here with Draco's
// own encoder (Debian's libdraco; gltfpack writes no Draco) from the built-in sphere load as the
// sphere; a corrupt one is refused with a message naming the primitive. EXT_meshopt_compression:
// gltfpack's own files render like the uncompressed one (tests/tools/gltfpack_file.sh); here,
// tests/gltf/compressed/torus-meshopt.glb (gltfpack -cc of examples/models/torus.obj) damaged one
// way at a time is refused with a message naming the problem.
#include "test_support.hpp"
#include "lightpack/error.hpp"
#include "lightpack/gltf.hpp"
#include "lightpack/mesh.hpp"

#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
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

// tests/gltf/compressed/torus-meshopt.glb with `change` made to its JSON chunk, loaded; the
// error's message ("(loaded)" when it loads).
std::string meshoptWith(const std::function<void(json&)>& change) {
  std::ifstream in(std::filesystem::path(LIGHTPACK_SOURCE_DIR) / "tests/gltf/compressed/torus-meshopt.glb", std::ios::binary);
  const std::vector<unsigned char> glb{std::istreambuf_iterator<char>(in), {}};
  auto u32 = [&](std::size_t at) { std::uint32_t v; std::memcpy(&v, &glb[at], 4); return v; };
  const std::uint32_t jsonLength = u32(12);
  json doc = json::parse(glb.begin() + 20, glb.begin() + 20 + jsonLength);
  change(doc);
  std::string text = doc.dump();
  while (text.size() % 4) text += ' ';
  std::vector<unsigned char> out(glb.begin(), glb.begin() + 12);
  auto put = [&](std::uint32_t v) { out.insert(out.end(), reinterpret_cast<unsigned char*>(&v), reinterpret_cast<unsigned char*>(&v) + 4); };
  put(static_cast<std::uint32_t>(text.size()));
  put(0x4E4F534Au);
  out.insert(out.end(), text.begin(), text.end());
  out.insert(out.end(), glb.begin() + 20 + jsonLength, glb.end());
  const auto total = static_cast<std::uint32_t>(out.size());
  std::memcpy(&out[8], &total, 4);
  try {
    loadGltfFromMemory(out, true, ".", "meshopt.glb");
  } catch (const Error& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST(GltfMeshopt, TheFileLoadsAndEachDamageIsNamed) {
  EXPECT_EQ(meshoptWith([](json&) {}), "(loaded)");
  const std::pair<std::function<void(json&)>, std::string> cases[] = {
      {[](json& d) { d["bufferViews"][0].erase("extensions"); },
       "bufferViews[0] lies in buffers[1], a fallback buffer with no data, and has no EXT_meshopt_compression object"},
      {[](json& d) { d["buffers"][1]["byteLength"] = 1e12; }, "buffers[1].byteLength would decode past the 1024 MiB"},
      {[](json& d) { d["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["buffer"] = 1; },
       "EXT_meshopt_compression.buffer names a fallback buffer, which holds no compressed data"},
      {[](json& d) { d["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["filter"] = "BOGUS"; },
       "filter \"BOGUS\" is not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL"},
      {[](json& d) { d["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["count"] = 1e9; }, "needs whole numbers"},
      {[](json& d) { d["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["byteLength"] = 10; }, "is corrupt (meshoptimizer's decoder says"},
      {[](json& d) { d["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["byteOffset"] = 1u << 30; }, "reads bytes 1073741824.."},
      {[](json& d) { d["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["mode"] = 3; }, "mode \"\" with byteStride"},
      {[](json& d) { d["buffers"][0]["byteLength"] = 0; }, "tinygltf could not read it"},  // it throws std::out_of_range
  };
  for (const auto& [change, want] : cases) {
    const std::string message = meshoptWith(change);
    EXPECT_NE(message.find(want), std::string::npos) << message;
    EXPECT_NE(message.find("meshopt.glb: "), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace lightpack
