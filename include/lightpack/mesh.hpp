// Triangle meshes on the CPU: the built-in plane, cube and sphere (docs/scene-format.md) and OBJ files.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace lightpack {

struct MeshData {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  ///< one per position, unit length
  std::vector<glm::vec2> uvs;      ///< one per position (0 where the file has none)
  /// Empty, or one per position: xyz = tangent (the direction of increasing u), w = ±1, the
  /// bitangent's handedness (B = cross(N, T) × w), as glTF's TANGENT. (0, 0, 0, 0) where unknown:
  /// normal maps then derive the frame per pixel from screen-space derivatives.
  std::vector<glm::vec4> tangents;
  /// Empty, or one per position: a second UV set (glTF's TEXCOORD_1), for slots that ask for it.
  std::vector<glm::vec2> uvs1;
  /// Empty, or one per position: linear RGBA multiplying the base colour and its alpha (COLOR_0).
  std::vector<glm::vec4> colors;
  std::vector<std::uint32_t> indices;  ///< triangles, counter-clockwise seen from outside
  bool closed = false;  ///< every edge shared by exactly two triangles: back faces may be culled
};

/// The unit square [-0.5, 0.5]² in XZ at y = 0, normal +Y, UVs 0..1 (u along +X, v along -Z).
MeshData makePlane();
/// The unit cube centred at the origin, flat normals, UVs 0..1 on every face.
MeshData makeCube();
/// A UV sphere of radius 0.5 centred at the origin.
MeshData makeSphere(int segments = 64, int rings = 32);

/// The built-in meshes' names, "plane", "cube" and "sphere"; any other mesh string in a scene
/// is a file relative to the scene (docs/scene-format.md).
std::vector<std::string> builtinMeshNames();
bool isBuiltinMesh(std::string_view name);
/// The built-in mesh called `name` (makePlane, makeCube or makeSphere); throws lightpack::Error
/// for any other name.
MeshData makeBuiltinMesh(std::string_view name);

/// Largest OBJ file read.
inline constexpr std::uintmax_t kMaxMeshFileBytes = 256u << 20;

/// Loads an OBJ file (triangulated; smooth normals generated when the file has none).
/// Throws lightpack::Error naming the file (and line, where the parser gives one).
MeshData loadObj(const std::filesystem::path& path);

/// Parses OBJ text from `in`; `name` is used in messages. No .mtl files are followed.
MeshData parseObj(std::istream& in, const std::string& name);

/// True when every edge (vertices welded by position) is used by exactly two triangles.
bool isClosed(const MeshData& mesh);

/// Area-weighted smooth normals, vertices welded by position.
void generateSmoothNormals(MeshData& mesh);

}  // namespace lightpack
