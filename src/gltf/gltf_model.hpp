// glTF internals shared by the importer's files (private to lightpack::core): the checked
// tinygltf model and the bounds-checked accessor readers.
#pragma once

#include "scene/problem_list.hpp"

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace lightpack {
class PhaseTimes;
}

namespace lightpack::gltf {

using Problems = ProblemList;
using Json = nlohmann::ordered_json;

/// A glTF file through tinygltf, after lightpack's own checks on the raw JSON (URIs confined to
/// the file's folder, node graph, numbers, lights) and with lightpack's image decoder.
struct LoadedModel {
  tinygltf::Model model;
  std::vector<std::string> warnings;
  std::map<int, std::vector<unsigned char>> encodedImages;  ///< images[i] as the file stores them (PNG, JPEG)
  nlohmann::ordered_json json;  ///< the document itself, checked: where lightpack's extras are read from
};
/// Parses the file (phase "read and parse") and decodes its images on every core ("decode
/// textures"), each checked as decodeTexture checks it.
LoadedModel loadModel(const std::vector<unsigned char>& bytes, bool binary, const std::filesystem::path& baseDir,
                      const std::string& name, PhaseTimes* timings = nullptr);

/// object.extensions[name], or a null value (an object that is no object has none).
const Json& extensionOf(const Json& object, const char* name);

/// The image textures[`texture`] shows: its EXT_texture_webp source where it has one (and this
/// build decodes WebP: not the web build, which takes the fallback `source`), else its source;
/// -1 for no texture or no image.
int textureSource(const tinygltf::Model& m, int texture);

/// The bytes of a file of at most kMaxGltfFileBytes; SceneError otherwise.
std::vector<unsigned char> readFile(const std::filesystem::path& path, const std::string& name);

/// Accessor `index` as floats, `components` per element, normalized integers converted; every
/// byte it spans is checked against its buffer view and buffer. Empty (reported) on a problem.
std::vector<float> readFloats(const tinygltf::Model& m, int index, int components, const std::string& where, Problems& p,
                              const std::vector<int>& allowedComponentTypes);

/// An index accessor exactly (as integers), each index checked against `vertexCount`.
std::vector<std::uint32_t> readIndices(const tinygltf::Model& m, int index, std::size_t vertexCount,
                                       const std::string& where, Problems& p);

}  // namespace lightpack::gltf
