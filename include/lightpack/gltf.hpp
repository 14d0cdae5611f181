// glTF 2.0 (.gltf, .glb) as scenes and as meshes, with KHR_lights_punctual, through tinygltf.
//
// Import (docs/scene-format.md#gltf): meshes (positions, normals — generated when missing —,
// tangents, UVs, indices of every legal component type), node transforms (matrix or TRS),
// metallic-roughness materials as lightpack's "pbr" model exactly (every factor and texture:
// base colour, metallic-roughness, normal, occlusion, emissive), or, on request, mapped to
// Blinn-Phong:
//     baseColor = baseColorFactor.rgb × (1 − metallic)      (times the base colour texture)
//     specular  = 0.04 × (1 − metallic) + baseColorFactor.rgb × metallic
//     shininess = max(1, 2 / roughness⁴ − 2)               (capped at kMaxGltfShininess)
// the first camera (or a default framing of the scene's bounds), and KHR_lights_punctual lights
// with the glTF falloff (Scene::lightFalloff = Gltf), exactly as the extension defines them:
//     position = the node's world translation; direction = world rotation × (0, 0, −1)
//     colour × intensity (candela, lux) 1:1; range → range (any range > 0);
//     innerConeAngle / outerConeAngle (radians) → innerAngle / outerAngle (degrees).
//
// Hostile files are expected: URIs that are absolute, escape the file's folder, use a scheme
// other than a data URI or name a directory are rejected; external files and buffers are
// size-capped; every accessor is bounds-checked against its buffer view and buffer; node cycles
// and absurd depths, non-finite numbers and invalid light fields are rejected. Every problem is
// a SceneError naming the file and the JSON path.
#pragma once

#include "lightpack/scene.hpp"
#include "lightpack/scene_assets.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace lightpack {

class PhaseTimes;

inline constexpr std::uintmax_t kMaxGltfFileBytes = 256u << 20;  ///< .gltf/.glb and each external buffer
inline constexpr int kMaxGltfNodeDepth = 64;
inline constexpr float kMaxGltfShininess = 4096;  ///< roughness 0 would make it infinite

/// True for a .gltf or .glb path (any case).
bool isGltfPath(const std::filesystem::path& path);

/// What loadGltf returned before it returned a LoadedScene (one release, then removed: CHANGELOG.md).
using GltfScene [[deprecated("use LoadedScene")]] = LoadedScene;

/// Loads a glTF file as a scene, its materials as `shading` ("pbr": exactly; Blinn-Phong: the
/// lecture's model by the mapping above) and its lights with the glTF falloff. Throws SceneError
/// listing the problems. With `timings`: the phases "read and parse", "decode textures" (every
/// image on all cores), "import" and "build texture arrays".
LoadedScene loadGltf(const std::filesystem::path& path, ShadingModel shading = ShadingModel::Pbr,
                     PhaseTimes* timings = nullptr);

/// The same from bytes: a .glb container when `binary`, else .gltf JSON; relative URIs resolve
/// (confined) against `baseDir`; `name` is used in messages.
LoadedScene loadGltfFromMemory(const std::vector<unsigned char>& bytes, bool binary, const std::filesystem::path& baseDir,
                             const std::string& name, ShadingModel shading = ShadingModel::Pbr,
                             PhaseTimes* timings = nullptr);

/// Loads a glTF file as one mesh: every triangle primitive of its default scene, in world space.
MeshData loadGltfMesh(const std::filesystem::path& path);

/// Writes `scene` as glTF 2.0 with KHR_lights_punctual: `.glb` (binary) or `.gltf` (with the
/// buffer in OUT.bin next to it, or, with `embed`, in a data URI). Returns warnings for what glTF
/// cannot express (A0 and A1 attenuation terms, specular colours, hard-edged spots).
std::vector<std::string> writeGltf(const Scene& scene, const SceneAssets& assets, const std::filesystem::path& path,
                                   bool embed = false);

}  // namespace lightpack
