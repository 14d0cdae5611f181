// What a scene needs beyond its file: meshes and textures, loaded and checked on the CPU.
// `lightpack validate` and the renderers both go through here, so they find the same problems.
#pragma once

#include "lightpack/mesh.hpp"
#include "lightpack/scene.hpp"
#include "lightpack/texture.hpp"

#include <filesystem>
#include <optional>
#include <map>
#include <string>
#include <vector>

namespace lightpack {

class PhaseTimes;

/// Where a material's textures are in the scene's two texture arrays (the lecture's one array of
/// colour textures, and one of linear data: GL gives an array a single format).
struct MaterialLayers {
  int baseColor = 0;          ///< colour array (sRGB); 0: white
  int emissive = 0;           ///< colour array; 0: white (the emissive factor alone)
  int metallicRoughness = 0;  ///< data array (linear); 0: white (the factors alone)
  int occlusion = 0;          ///< data array; 0: white (no occlusion)
  int normal = -1;            ///< data array; -1: no normal map
  int specular = 0;           ///< data array; 0: white (specularWeight alone)
  int specularColor = 0;      ///< colour array; 0: white (the specular colour alone)
  int clearcoat = 0;          ///< data array; 0: white (the clearcoat factor alone)
  int clearcoatRoughness = 0; ///< data array; 0: white (the clearcoat roughness alone)
  int clearcoatNormal = -1;   ///< data array; -1: the coat takes the interpolated normal
  /// The layer of `slot` (in the colour array where isColorSlot(slot), else the data array).
  int& of(TextureSlot slot);
  int of(TextureSlot slot) const { return const_cast<MaterialLayers&>(*this).of(slot); }
  friend bool operator==(const MaterialLayers&, const MaterialLayers&) = default;
};

/// One piece of a glTF file used as a mesh in a scene file by an object that names no material:
/// the piece keeps the glTF's own material (docs/scene-format.md#objects).
struct MeshPart {
  std::string mesh;      ///< a key of SceneAssets::meshes ("barrel.glb#mesh0.1")
  std::string material;  ///< a key of SceneAssets::meshMaterials ("barrel.glb#material0")
  glm::mat4 matrix{1};   ///< the piece's place in the file (its nodes' transforms)
};

struct SceneAssets {
  std::map<std::string, MeshData> meshes;               ///< by SceneObject::mesh (glTF files: all pieces merged)
  TextureArrayData colorTextures;                       ///< sRGB: layer 0 white, then base colour and emissive textures
  TextureArrayData dataTextures;                        ///< linear: layer 0 white, then normal, metallic-roughness, occlusion
  std::map<std::string, MaterialLayers> materialLayers; ///< by material name; absent: every default
  /// glTF scenes: each image file as the glTF stored it (PNG or JPEG bytes), by the name its
  /// materials' texture fields use ("#image3"), so that converting keeps it byte for byte.
  std::map<std::string, std::vector<unsigned char>> embeddedImages;
  /// glTF mesh files that objects use without a material: their pieces, by SceneObject::mesh.
  std::map<std::string, std::vector<MeshPart>> meshParts;
  /// Those files' own materials, by "FILE#materialN" (their layers are in materialLayers too);
  /// not part of the scene, so a saved scene file stays as it was.
  std::map<std::string, SceneMaterial> meshMaterials;
};

/// MikkTSpace tangents (tangents.hpp) for each mesh without tangents that an object draws with a
/// normal map (its material's or a variant's normalTexture, else clearcoatNormalTexture), from
/// that map's UV set. glTF asks for them where a file has no TANGENT; scene files get the same,
/// so that a scene and its glTF export shade alike (docs/scene-format.md#tangents). The glTF reader,
/// loadAssets and builtinAssets call it.
void addNormalMapTangents(const Scene& scene, SceneAssets& assets);

/// Assets with the built-in meshes the scene uses and empty texture arrays (a white layer each):
/// what a scene made in code, with no files, needs.
SceneAssets builtinAssets(const Scene& scene);

/// Loads every mesh and texture the scene names. Throws SceneError listing every problem,
/// each naming the JSON path that referenced the file ("objects[3].mesh: teapot.obj: ...").
/// With `timings`, adds the phases "meshes", "decode textures" (every file read and decoded on
/// all cores) and "build texture arrays".
SceneAssets loadAssets(const Scene& scene, const std::string& sceneName, PhaseTimes* timings = nullptr);

/// How glTF files are read as scenes.
struct SceneLoadOptions {
  /// glTF materials import as "pbr", exactly; BlinnPhong maps them onto the lecture's model
  /// instead (docs/scene-format.md#gltf).
  ShadingModel gltfShading = ShadingModel::Pbr;
  /// Set: the load's phases go here ("read and parse", "decode textures", ...; docs/loading.md).
  PhaseTimes* timings = nullptr;
};

/// A scene file of any kind lightpack reads, with its assets: scene JSON, or glTF (.gltf, .glb;
/// what loadGltf returns too).
struct LoadedScene {
  Scene scene;          ///< from glTF: objects name their meshes "#mesh<i>.<primitive>"
  SceneAssets assets;   ///< the meshes, the texture array and the material layers
  std::vector<std::string> warnings;  ///< what was skipped or read leniently, each naming its place
};
LoadedScene loadSceneFile(const std::filesystem::path& path, const SceneLoadOptions& options = {});

/// Every problem of a scene file in one pass (`lightpack validate`): its syntax; else its
/// values, each mesh and texture file it names (those of the objects and materials without a
/// problem of their own), and its warnings. `loaded` is set when there is no problem.
struct SceneCheck {
  std::vector<std::string> problems;
  std::vector<std::string> warnings;
  std::optional<LoadedScene> loaded;
};
SceneCheck checkSceneFile(const std::filesystem::path& path, const SceneLoadOptions& options = {});

}  // namespace lightpack
