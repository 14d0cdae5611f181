#include "gltf/gltf_kept_extensions.hpp"
#include "gltf/gltf_compression.hpp"
#include "lightpack/texture.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>

namespace lightpack::gltf {

namespace {

// The extensions lightpack reads; any other is drawn as if absent (docs/scene-format.md#gltf).
// And, where this build decodes them (not the web build), the compressed meshes' and WebP.
constexpr const char* kReadExtensions[] = {"KHR_lights_punctual", "KHR_mesh_quantization", "KHR_texture_transform",
                                           "KHR_materials_emissive_strength", "KHR_materials_unlit", "KHR_materials_ior",
                                           "KHR_materials_specular", "KHR_materials_clearcoat", "KHR_materials_variants"};


constexpr const char* kImageKey = "lightpack.image";
constexpr const char* kSamplerKey = "lightpack.sampler";

bool isTextureReference(const std::string& key, const Json& value) {
  return key.size() > 7 && key.ends_with("Texture") && value.is_object() && value.contains("index");
}

// Rewrites every texture reference under `value` (see keepMaterialExtensions); false, with the
// reason in `problem`, where one names no texture or an image with no stored bytes.
bool nameImages(Json& value, const tinygltf::Model& m, const std::map<int, std::vector<unsigned char>>& encoded,
                std::map<std::string, std::vector<unsigned char>>& images, std::string& problem, const std::string& where) {
  if (!value.is_object() && !value.is_array()) return true;
  if (value.is_object() && (value.contains(kImageKey) || value.contains(kSamplerKey))) {  // lightpack's own keys
    problem = fmt::format("{} has a key lightpack keeps for itself (\"{}\")", where, kImageKey);
    return false;
  }
  std::size_t element = 0;
  for (auto it = value.begin(); it != value.end(); ++it, ++element) {
    const std::string at = value.is_object() ? where + "." + it.key() : fmt::format("{}[{}]", where, element);
    if (!value.is_object() || !isTextureReference(it.key(), *it)) {
      if (!nameImages(*it, m, encoded, images, problem, at)) return false;
      continue;
    }
    Json& info = *it;
    const Json& index = info["index"];
    const bool valid = index.is_number_unsigned() && index.get<std::size_t>() < m.textures.size();
    const int source = valid ? textureSource(m, index.get<int>()) : -1;
    const auto bytes = encoded.find(source);
    if (bytes == encoded.end()) {
      problem = fmt::format("{}.index names no texture with a stored image", at);
      return false;
    }
    const std::string image = fmt::format("#image{}", source);
    images[image] = bytes->second;
    const int sampler = m.textures[index.get<std::size_t>()].sampler;
    info.erase("index");
    info[kImageKey] = image;
    if (sampler >= 0 && sampler < static_cast<int>(m.samplers.size())) {
      const tinygltf::Sampler& s = m.samplers[static_cast<std::size_t>(sampler)];
      Json own = Json::object();
      if (s.magFilter >= 0) own["magFilter"] = s.magFilter;
      if (s.minFilter >= 0) own["minFilter"] = s.minFilter;
      own["wrapS"] = s.wrapS;
      own["wrapT"] = s.wrapT;
      info[kSamplerKey] = own;
    }
  }
  return true;
}

// The reverse of nameImages in the document being written.
void indexImages(Json& value, const TextureIndexOf& textureIndex) {
  if (!value.is_object() && !value.is_array()) return;
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (!it->is_object() || !it->contains(kImageKey) || !(*it)[kImageKey].is_string()) {  // (nameImages wrote each)
      indexImages(*it, textureIndex);
      continue;
    }
    Json& info = *it;
    const Json sampler = info.contains(kSamplerKey) ? info[kSamplerKey] : Json();
    info["index"] = textureIndex(info[kImageKey].get<std::string>(), sampler);
    info.erase(kImageKey);
    info.erase(kSamplerKey);
  }
}

}  // namespace

bool readsExtension(const std::string& extension) {
  const auto named = [&](const char* e) { return extension == e; };
  return std::any_of(std::begin(kReadExtensions), std::end(kReadExtensions), named) ||
         (decodesCompressedMeshes() && isCompressedMeshExtension(extension)) || (decodesWebP() && extension == "EXT_texture_webp");
}

std::string keepMaterialExtensions(const tinygltf::Model& m, const Json& material, const std::string& file, const std::string& where,
                                   const std::map<int, std::vector<unsigned char>>& encoded,
                                   std::map<std::string, std::vector<unsigned char>>& images, std::vector<std::string>& warnings) {
  const Json& all = material.is_object() && material.contains("extensions") ? material["extensions"] : Json();
  const Json* extensions = all.is_object() ? &all : nullptr;
  if (!extensions) return "";
  Json kept = Json::object();
  for (const auto& [name, value] : extensions->items()) {
    if (readsExtension(name)) continue;
    Json copy = value;
    std::string problem;
    if (nameImages(copy, m, encoded, images, problem, where + ".extensions." + name)) {
      kept[name] = std::move(copy);
    } else {
      warnings.push_back(fmt::format("{}: {}: convert leaves {} out", file, problem, name));
    }
  }
  return kept.empty() ? "" : kept.dump();
}

std::set<std::string> keptExtensionNames(const std::map<std::string, SceneMaterial>& materials) {
  std::set<std::string> names;
  for (const auto& [key, material] : materials) {
    if (material.keptExtensions.empty()) continue;
    const Json kept = Json::parse(material.keptExtensions);
    for (const auto& [name, value] : kept.items()) names.insert(name);
  }
  return names;
}

void writeKeptExtensions(const std::string& kept, Json& material, const TextureIndexOf& textureIndex, std::set<std::string>& used) {
  if (kept.empty()) return;
  Json extensions = Json::parse(kept);
  indexImages(extensions, textureIndex);
  for (auto& [name, value] : extensions.items()) {
    material["extensions"][name] = value;
    used.insert(name);
  }
}

}  // namespace lightpack::gltf
