// glTF extensions lightpack does not read, kept for convert (private to lightpack::core): which
// ones lightpack reads, a material's others as the file wrote them, and writing those back with
// their textures (docs/scene-format.md#kept-extensions).
#pragma once

#include "gltf/gltf_model.hpp"
#include "lightpack/scene.hpp"

#include <functional>
#include <set>
#include <string>
#include <vector>

namespace lightpack::gltf {

/// True for the extensions lightpack reads (KHR_lights_punctual, KHR_materials_clearcoat, …).
bool readsExtension(const std::string& extension);

/// The extensions of `material` (a material of the file) that lightpack does not read, as JSON
/// text (SceneMaterial::keptExtensions; empty: none). Each texture reference in them (an object
/// with an "index", under a key ending in "Texture", glTF's naming) names its image instead of
/// the file's texture: "index" becomes "lightpack.image": "#image3" (its bytes are added to
/// `images` from `encoded`) and "lightpack.sampler": the texture's sampler object, if any. An
/// extension whose reference names no texture or no stored image, or that uses those two keys
/// itself, is not kept (said in `warnings`, after `file`'s name).
std::string keepMaterialExtensions(const tinygltf::Model& m, const Json& material, const std::string& file, const std::string& where,
                                   const std::map<int, std::vector<unsigned char>>& encoded,
                                   std::map<std::string, std::vector<unsigned char>>& images, std::vector<std::string>& warnings);

/// The names of the extensions kept on `materials` (their keptExtensions): those convert writes back.
std::set<std::string> keptExtensionNames(const std::map<std::string, SceneMaterial>& materials);

/// The texture index of an image ("#image3") with a sampler object (null: none) in the document
/// being written.
using TextureIndexOf = std::function<int(const std::string& image, const Json& sampler)>;

/// Writes `kept` (keepMaterialExtensions' text) into `material`'s "extensions", its texture
/// references back to texture indices of the new document, and adds the names to `used`.
void writeKeptExtensions(const std::string& kept, Json& material, const TextureIndexOf& textureIndex, std::set<std::string>& used);

}  // namespace lightpack::gltf
