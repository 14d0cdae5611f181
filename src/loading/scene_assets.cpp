#include "lightpack/file_io.hpp"
#include "lightpack/scene_assets.hpp"

#include "lightpack/gltf.hpp"
#include "lightpack/scene_io.hpp"
#include "lightpack/timings.hpp"

#include "lightpack/parallel.hpp"

#include <fmt/format.h>

namespace lightpack {

namespace {

// The textures of one array (colour or data) in the order their layers get, each file once.
struct LayerList {
  std::vector<TextureData> textures;
  std::map<std::string, int> layerOfFile;
  struct Pending {
    std::size_t texture;  // into `textures`
    std::filesystem::path path;
    std::vector<std::string> wheres;  // every slot that names the file: each is told if it fails
  };
  std::vector<Pending> pending;  // files named but not yet read (readPending)
};

// The layer of one slot's texture file: a new layer for a file not seen before, read later
// (readPending) with every other.
int layerFor(const Scene& scene, const std::string& file, const std::string& where, LayerList& list,
             std::vector<std::string>& problems, const std::string& sceneName) {
  if (const auto it = list.layerOfFile.find(file); it != list.layerOfFile.end()) {
    for (LayerList::Pending& p : list.pending) {
      if (static_cast<int>(p.texture) + 1 == it->second) p.wheres.push_back(where);
    }
    return it->second;
  }
  try {
    list.pending.push_back({list.textures.size(), resolveInside(scene.baseDir, file, where), {where}});
    list.textures.emplace_back();
    return list.layerOfFile[file] = static_cast<int>(list.textures.size());
  } catch (const Error& e) {
    problems.push_back(fmt::format("{}: {}: {}", sceneName, where, e.what()));
    return 0;
  }
}

// Reads and decodes the pending files of both arrays on every core (lightpack/parallel.hpp); a
// file that fails adds a problem for each slot that names it (the colour array's files first,
// then the data array's, each in the order they were named; paths that lead nowhere were said
// when they were named).
void readPending(LayerList& color, LayerList& data, std::vector<std::string>& problems, const std::string& sceneName) {
  std::vector<std::pair<LayerList*, const LayerList::Pending*>> jobs;
  for (LayerList* list : {&color, &data}) {
    for (const LayerList::Pending& p : list->pending) jobs.emplace_back(list, &p);
  }
  std::vector<std::string> errors(jobs.size());
  parallelFor(jobs.size(), [&](std::size_t i) {
    try {
      jobs[i].first->textures[jobs[i].second->texture] = loadTexture(jobs[i].second->path);
    } catch (const Error& e) {
      errors[i] = e.what();
    }
  });
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (errors[i].empty()) continue;
    for (const std::string& where : jobs[i].second->wheres) problems.push_back(fmt::format("{}: {}: {}", sceneName, where, errors[i]));
  }
  color.pending.clear();
  data.pending.clear();
}

MeshData loadMesh(const Scene& scene, const std::string& mesh, std::size_t objectIndex) {
  if (isBuiltinMesh(mesh)) return makeBuiltinMesh(mesh);
  const auto file = resolveInside(scene.baseDir, mesh, fmt::format("objects[{}].mesh", objectIndex));
  return isGltfPath(file) ? loadGltfMesh(file) : loadObj(file);
}

}  // namespace

int& MaterialLayers::of(TextureSlot slot) {
  switch (slot) {
    case TextureSlot::BaseColor: return baseColor;
    case TextureSlot::MetallicRoughness: return metallicRoughness;
    case TextureSlot::Normal: return normal;
    case TextureSlot::Emissive: return emissive;
    case TextureSlot::Occlusion: return occlusion;
    case TextureSlot::Specular: return specular;
    case TextureSlot::SpecularColor: return specularColor;
    case TextureSlot::Clearcoat: return clearcoat;
    case TextureSlot::ClearcoatRoughness: return clearcoatRoughness;
    case TextureSlot::ClearcoatNormal: return clearcoatNormal;
  }
  return baseColor;  // unreachable: every slot is listed
}

SceneAssets builtinAssets(const Scene& scene) {
  SceneAssets assets;
  for (const SceneObject& object : scene.objects) {
    if (isBuiltinMesh(object.mesh) && !assets.meshes.contains(object.mesh)) {
      assets.meshes[object.mesh] = makeBuiltinMesh(object.mesh);
    }
  }
  addNormalMapTangents(scene, assets);
  assets.colorTextures = buildTextureArray({});
  assets.dataTextures = buildTextureArray({}, /*srgb=*/false);
  return assets;
}

namespace {

// The layers of a built texture array (after layer 0, white) as textures of their own, so that a
// glTF file's textures can join the scene's arrays.
std::vector<TextureData> layersOf(const TextureArrayData& array) {
  std::vector<TextureData> out;
  const std::size_t layerBytes = static_cast<std::size_t>(array.width) * array.height * 4;
  for (int layer = 1; layer < array.layers; ++layer) {
    const auto first = array.rgba.begin() + static_cast<std::ptrdiff_t>(layerBytes * static_cast<std::size_t>(layer));
    out.push_back({array.width, array.height, std::vector<std::uint8_t>(first, first + static_cast<std::ptrdiff_t>(layerBytes))});
  }
  return out;
}

// The key of a material a glTF mesh file brings: "barrel.glb#rust" ("barrel.glb#material0" for
// one with no name of its own), apart from the scene's own materials.
std::string meshFileMaterialKey(const std::string& mesh, const std::string& material) {
  return material.starts_with('#') ? mesh + material : mesh + "#" + material;
}

// A glTF mesh file used by an object with no material: each of its pieces, with its own
// material and textures (added to the scene's arrays), under keys that start with the file name.
void importMeshFile(const Scene& scene, const std::string& mesh, std::size_t objectIndex, SceneAssets& assets,
                    LayerList& color, LayerList& data) {
  const auto file = resolveInside(scene.baseDir, mesh, fmt::format("objects[{}].mesh", objectIndex));
  LoadedScene gltf = loadGltf(file);
  const int colorBase = static_cast<int>(color.textures.size()), dataBase = static_cast<int>(data.textures.size());
  for (TextureData& t : layersOf(gltf.assets.colorTextures)) color.textures.push_back(std::move(t));
  for (TextureData& t : layersOf(gltf.assets.dataTextures)) data.textures.push_back(std::move(t));
  for (const auto& [name, material] : gltf.scene.materials) {
    MaterialLayers layers = gltf.assets.materialLayers[name];
    for (int slot = 0; slot < kTextureSlots; ++slot) {
      int& layer = layers.of(static_cast<TextureSlot>(slot));
      if (layer > 0) layer += isColorSlot(static_cast<TextureSlot>(slot)) ? colorBase : dataBase;
    }
    SceneMaterial own = material;
    for (const auto& slot : texturePaths(own)) {  // "#image3" → "barrel.glb#image3", as export finds it
      if (!slot.second->empty()) *slot.second = mesh + *slot.second;
    }
    own.keptExtensions.clear();  // not kept through a scene file (docs/scene-format.md#kept-extensions)
    assets.meshMaterials[meshFileMaterialKey(mesh, name)] = own;
    assets.materialLayers[meshFileMaterialKey(mesh, name)] = layers;
  }
  for (auto& [name, bytes] : gltf.assets.embeddedImages) assets.embeddedImages[mesh + name] = std::move(bytes);
  std::vector<MeshPart>& parts = assets.meshParts[mesh];
  for (const SceneObject& piece : gltf.scene.objects) {
    assets.meshes.try_emplace(mesh + piece.mesh, gltf.assets.meshes.at(piece.mesh));
    parts.push_back({mesh + piece.mesh, piece.material.empty() ? "" : meshFileMaterialKey(mesh, piece.material), piece.worldMatrix()});
  }
}

// Every mesh the objects name: merged (built-in, OBJ, or a glTF file's pieces as one), and a glTF
// file's pieces with their own materials where an object names no material of the scene's.
void loadMeshes(const Scene& scene, const std::string& sceneName, SceneAssets& assets, LayerList& color, LayerList& data,
                std::vector<std::string>& problems) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    try {
      if (!assets.meshes.contains(object.mesh)) assets.meshes[object.mesh] = loadMesh(scene, object.mesh, i);
      if (object.material.empty() && isGltfPath(object.mesh) && !isBuiltinMesh(object.mesh) &&
          !assets.meshParts.contains(object.mesh)) {
        importMeshFile(scene, object.mesh, i, assets, color, data);
      }
    } catch (const Error& e) {
      problems.push_back(fmt::format("{}: objects[{}].mesh: {}", sceneName, i, e.what()));
    }
  }
}

}  // namespace

SceneAssets loadAssets(const Scene& scene, const std::string& sceneName, PhaseTimes* timings) {
  SceneAssets assets;
  std::vector<std::string> problems;
  LayerList color, data;
  {
    const PhaseTimer timer(timings, "meshes");
    loadMeshes(scene, sceneName, assets, color, data, problems);
    addNormalMapTangents(scene, assets);
  }
  for (const auto& [name, m] : scene.materials) {
    const std::string where = "materials." + name + ".";
    MaterialLayers& layers = assets.materialLayers[name];
    const auto paths = texturePaths(m);
    for (int slot = 0; slot < kTextureSlots; ++slot) {
      const auto [key, file] = paths[static_cast<std::size_t>(slot)];
      const TextureSlot which = static_cast<TextureSlot>(slot);
      if (!file->empty()) layers.of(which) = layerFor(scene, *file, where + key, isColorSlot(which) ? color : data, problems, sceneName);
    }
  }
  {
    const PhaseTimer timer(timings, "decode textures");
    readPending(color, data, problems, sceneName);
  }
  if (!problems.empty()) throw SceneError(problems);
  const PhaseTimer timer(timings, "build texture arrays");
  assets.colorTextures = buildTextureArray(color.textures);
  assets.dataTextures = buildTextureArray(data.textures, /*srgb=*/false);
  return assets;
}

SceneCheck checkSceneFile(const std::filesystem::path& path, const SceneLoadOptions& options) {
  SceneCheck check;
  try {
    if (isGltfPath(path)) {  // the glTF reader lists every problem of its file in one pass already
      check.loaded = loadGltf(path, options.gltfShading);
      check.warnings = check.loaded->warnings;
      return check;
    }
    SceneReading reading = readSceneLeniently(readFileCapped({path, kMaxSceneFileBytes, "scene file"}),
                                              path.parent_path(), path.string());
    check.problems = std::move(reading.problems);
    check.warnings = std::move(reading.warnings);
    try {
      SceneAssets assets = loadAssets(reading.scene, path.string());
      if (check.problems.empty()) check.loaded = LoadedScene{std::move(reading.scene), std::move(assets), check.warnings};
    } catch (const SceneError& e) {
      check.problems.insert(check.problems.end(), e.problems().begin(), e.problems().end());
    }
  } catch (const SceneError& e) {
    check.problems.insert(check.problems.end(), e.problems().begin(), e.problems().end());
  } catch (const Error& e) {
    check.problems.emplace_back(e.what());
  }
  return check;
}

LoadedScene loadSceneFile(const std::filesystem::path& path, const SceneLoadOptions& options) {
  if (isGltfPath(path)) return loadGltf(path, options.gltfShading, options.timings);
  LoadedScene loaded;
  {
    const PhaseTimer timer(options.timings, "read and parse");
    loaded.scene = loadScene(path, &loaded.warnings);
  }
  loaded.assets = loadAssets(loaded.scene, path.string(), options.timings);
  return loaded;
}

}  // namespace lightpack
