// glTF import: our own checks on the raw JSON first (URIs, node graph, numbers, lights), then
// tinygltf with file access confined to the file's folder, then bounds checks on every accessor.
#include "lightpack/gltf.hpp"

#include "lightpack/error.hpp"
#include "lightpack/file_io.hpp"
#include "lightpack/scene_io.hpp"
#include "problem_list.hpp"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

namespace lightpack {

using Json = nlohmann::json;

bool isGltfPath(const std::filesystem::path& path) {
  const std::string ext = lowercaseExtension(path);
  return ext == ".gltf" || ext == ".glb";
}

namespace {

namespace fs = std::filesystem;

using Problems = ProblemList;

std::vector<unsigned char> readFile(const fs::path& path, const std::string& name) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw SceneError({fmt::format("{}: no such file", name)});
  const auto size = fs::file_size(path, ec);
  if (size > kMaxGltfFileBytes) throw SceneError({fmt::format("{}: larger than {} MiB", name, kMaxGltfFileBytes >> 20)});
  std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!in) throw SceneError({fmt::format("{}: cannot read", name)});
  return bytes;
}

std::uint32_t le32(const unsigned char* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

// The JSON chunk of a GLB container (header and chunk bounds checked), or the whole .gltf text.
std::string jsonText(const std::vector<unsigned char>& bytes, bool binary, Problems& p) {
  if (!binary) return std::string(bytes.begin(), bytes.end());
  if (bytes.size() < 20 || le32(bytes.data()) != 0x46546C67u) {
    p.add("", "is not a GLB file (no glTF magic)");
    p.throwIfAny();
  }
  if (le32(bytes.data() + 4) != 2) p.add("", fmt::format("GLB version {} is not 2", le32(bytes.data() + 4)));
  const std::uint32_t length = le32(bytes.data() + 8), chunkLength = le32(bytes.data() + 12);
  if (length > bytes.size()) p.add("", fmt::format("GLB header says {} bytes but the file has {}", length, bytes.size()));
  if (le32(bytes.data() + 16) != 0x4E4F534Au) p.add("", "GLB's first chunk is not JSON");
  if (std::uint64_t(chunkLength) + 20 > bytes.size()) p.add("", "GLB's JSON chunk runs past the end of the file");
  p.throwIfAny();
  return std::string(bytes.begin() + 20, bytes.begin() + 20 + chunkLength);
}

std::string percentDecode(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

// Every number finite (JSON has no NaN, but 1e999 parses to infinity).
void checkFinite(const Json& j, const std::string& where, Problems& p) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    p.add(where, "is not a finite number");
  } else if (j.is_object()) {
    for (const auto& [key, value] : j.items()) checkFinite(value, where.empty() ? key : where + "." + key, p);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) checkFinite(j[i], fmt::format("{}[{}]", where, i), p);
  }
}

void checkUris(const Json& root, const fs::path& baseDir, Problems& p) {
  for (const char* section : {"buffers", "images"}) {
    const auto it = root.find(section);
    if (it == root.end() || !it->is_array()) continue;
    for (std::size_t i = 0; i < it->size(); ++i) {
      const Json& entry = (*it)[i];
      if (!entry.is_object() || !entry.contains("uri")) continue;
      const std::string where = fmt::format("{}[{}].uri", section, i);
      if (!entry["uri"].is_string()) {
        p.add(where, "must be a string");
        continue;
      }
      const std::string uri = entry["uri"].get<std::string>();
      if (uri.rfind("data:", 0) == 0) {
        if (uri.find(";base64,") == std::string::npos) p.add(where, "is a data URI that is not base64");
        if (uri.size() > kMaxGltfFileBytes * 4 / 3) p.add(where, "data URI is larger than the size cap");
        continue;
      }
      try {
        const fs::path file = resolveInside(baseDir, percentDecode(uri), where);
        std::error_code ec;
        if (fs::is_directory(file, ec)) p.add(where, fmt::format("\"{}\" names a directory", uri));
        else if (!fs::is_regular_file(file, ec)) p.add(where, fmt::format("\"{}\": no such file", uri));
        else if (fs::file_size(file, ec) > kMaxGltfFileBytes) p.add(where, fmt::format("\"{}\" is larger than {} MiB", uri, kMaxGltfFileBytes >> 20));
      } catch (const Error& e) {
        p.add("", e.what());
      }
    }
  }
}

// Children indices valid, no node with two parents, no cycles, depth at most kMaxGltfNodeDepth.
void checkNodeGraph(const Json& root, Problems& p) {
  const auto it = root.find("nodes");
  if (it == root.end() || !it->is_array()) return;
  const Json& nodes = *it;
  const std::size_t n = nodes.size();
  std::vector<int> parent(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (!nodes[i].is_object() || !nodes[i].contains("children")) continue;
    const Json& children = nodes[i]["children"];
    if (!children.is_array()) continue;
    for (std::size_t k = 0; k < children.size(); ++k) {
      const std::string where = fmt::format("nodes[{}].children[{}]", i, k);
      if (!children[k].is_number_integer() || children[k].get<std::int64_t>() < 0 ||
          children[k].get<std::int64_t>() >= static_cast<std::int64_t>(n)) {
        p.add(where, "is not a node index");
        continue;
      }
      const auto c = static_cast<std::size_t>(children[k].get<std::int64_t>());
      if (c == i) p.add(where, "is the node itself (a cycle)");
      else if (parent[c] != -1 && parent[c] != static_cast<int>(i)) p.add(where, fmt::format("node {} already has parent {}", c, parent[c]));
      else parent[c] = static_cast<int>(i);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    int depth = 0;
    std::set<int> seen;
    for (int at = static_cast<int>(i); parent[static_cast<std::size_t>(at)] != -1; at = parent[static_cast<std::size_t>(at)]) {
      if (!seen.insert(at).second) {
        p.add(fmt::format("nodes[{}]", i), "is part of a cycle of children");
        break;
      }
      if (++depth > kMaxGltfNodeDepth) {
        p.add(fmt::format("nodes[{}]", i), fmt::format("is nested more than {} deep", kMaxGltfNodeDepth));
        break;
      }
    }
  }
}

void checkLights(const Json& root, Problems& p) {
  const Json* lights = nullptr;
  if (root.contains("extensions") && root["extensions"].is_object() && root["extensions"].contains("KHR_lights_punctual")) {
    const Json& ext = root["extensions"]["KHR_lights_punctual"];
    if (ext.is_object() && ext.contains("lights")) lights = &ext["lights"];
  }
  if (!lights) return;
  if (!lights->is_array()) {
    p.add("extensions.KHR_lights_punctual.lights", "must be an array");
    return;
  }
  for (std::size_t i = 0; i < lights->size(); ++i) {
    const Json& l = (*lights)[i];
    const std::string where = fmt::format("extensions.KHR_lights_punctual.lights[{}]", i);
    if (!l.is_object()) {
      p.add(where, "must be an object");
      continue;
    }
    const std::string type = l.value("type", std::string());
    if (type != "directional" && type != "point" && type != "spot") {
      p.add(where + ".type", fmt::format("\"{}\" must be \"directional\", \"point\" or \"spot\"", type));
    }
    if (l.contains("intensity") && (!l["intensity"].is_number() || l["intensity"].get<double>() < 0)) {
      p.add(where + ".intensity", "must be a number >= 0");
    }
    if (l.contains("range") && (!l["range"].is_number() || !(l["range"].get<double>() > 0))) {
      p.add(where + ".range", "must be a number > 0");
    }
    if (l.contains("color")) {
      const Json& c = l["color"];
      bool ok = c.is_array() && c.size() == 3;
      for (std::size_t k = 0; ok && k < 3; ++k) ok = c[k].is_number() && c[k].get<double>() >= 0;
      if (!ok) p.add(where + ".color", "must be 3 numbers >= 0");
    }
    if (type == "spot") {
      const Json spot = l.value("spot", Json::object());
      const double inner = spot.value("innerConeAngle", 0.0), outer = spot.value("outerConeAngle", M_PI / 4);
      if (!(inner >= 0)) p.add(where + ".spot.innerConeAngle", fmt::format("{} must be >= 0", inner));
      if (!(outer > inner)) p.add(where + ".spot.innerConeAngle", fmt::format("{} must be less than outerConeAngle {}", inner, outer));
      if (!(outer <= M_PI / 2 + 1e-7)) p.add(where + ".spot.outerConeAngle", fmt::format("{} must be at most pi/2", outer));
    }
  }
}

// Writes "spot": {} into spot lights that omit it; true when it changed anything.
bool addSpotDefaults(Json& root) {
  if (!root.contains("extensions") || !root["extensions"].is_object()) return false;
  Json& ext = root["extensions"];
  if (!ext.contains("KHR_lights_punctual") || !ext["KHR_lights_punctual"].is_object()) return false;
  Json& lights = ext["KHR_lights_punctual"]["lights"];
  bool changed = false;
  for (Json& light : lights) {
    if (light.is_object() && light.value("type", "") == "spot" && !light.contains("spot")) {
      light["spot"] = Json::object();
      changed = true;
    }
  }
  return changed;
}

// A GLB with its JSON chunk replaced by `json` (padded with spaces, glTF §4.4.3.1).
std::vector<unsigned char> replaceGlbJson(const std::vector<unsigned char>& glb, std::string json) {
  while (json.size() % 4) json += ' ';
  const std::uint32_t oldChunk = le32(glb.data() + 12);
  const std::size_t rest = 20 + oldChunk;
  std::vector<unsigned char> out(12);
  auto put = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
  };
  put(static_cast<std::uint32_t>(json.size()));
  put(0x4E4F534Au);
  out.insert(out.end(), json.begin(), json.end());
  out.insert(out.end(), glb.begin() + static_cast<std::ptrdiff_t>(std::min(rest, glb.size())), glb.end());
  std::memcpy(out.data(), glb.data(), 8);  // magic, version
  const auto length = static_cast<std::uint32_t>(out.size());
  for (int i = 0; i < 4; ++i) out[static_cast<std::size_t>(8 + i)] = static_cast<unsigned char>(length >> (8 * i));
  return out;
}

// --- tinygltf's file access, confined to the file's folder ---------------------------------

struct Confinement {
  fs::path base;  // canonical
};

bool inside(const Confinement& c, const std::string& path, std::uintmax_t* size) {
  std::error_code ec;
  const fs::path full = fs::weakly_canonical(path, ec);
  if (ec) return false;
  const auto [b, f] = std::mismatch(c.base.begin(), c.base.end(), full.begin(), full.end());
  if (b != c.base.end() || !fs::is_regular_file(full, ec)) return false;
  if (size) *size = fs::file_size(full, ec);
  return true;
}

bool fileExists(const std::string& path, void* user) {
  return inside(*static_cast<Confinement*>(user), path, nullptr);
}
std::string expandFilePath(const std::string& path, void*) { return path; }
bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  std::uintmax_t size = 0;
  if (!inside(*static_cast<Confinement*>(user), path, &size) || size > kMaxGltfFileBytes) {
    if (err) *err = "refused to read " + path;
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  out->resize(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(out->size()));
  return static_cast<bool>(in);
}
bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err = "lightpack does not write through tinygltf";
  return false;
}

// Decodes glTF images with lightpack's checks (PNG and JPEG only, size caps).
bool loadImage(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
               const unsigned char* bytes, int size, void*) {
  try {
    const TextureData t = decodeTexture(bytes, static_cast<std::size_t>(size), fmt::format("images[{}]", index));
    image->width = t.width;
    image->height = t.height;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image = t.rgba;  // row 0 at v = 0 already (bottom)
    return true;
  } catch (const Error& e) {
    if (err) *err += e.what();
    return false;
  }
}

// --- Accessors ------------------------------------------------------------------------------

// Where accessor `index`'s elements lie, after checking every byte they span against its buffer
// view and buffer; nullopt (with the problem reported) when anything is out of bounds.
struct AccessorBytes {
  const unsigned char* base;
  std::uint64_t stride, count;
  int componentType, componentSize;
  bool normalized;
};

std::optional<AccessorBytes> accessorBytes(const tinygltf::Model& m, int index, int components, const std::string& where,
                                           Problems& p, const std::vector<int>& allowedComponentTypes) {
  if (index < 0 || index >= static_cast<int>(m.accessors.size())) {
    p.add(where, fmt::format("accessor {} does not exist", index));
    return std::nullopt;
  }
  const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(index)];
  const std::string at = fmt::format("accessors[{}]", index);
  if (a.sparse.isSparse) {
    p.add(at, "is sparse (not supported)");
    return std::nullopt;
  }
  if (tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type)) != components) {
    p.add(at, fmt::format("has {} components, {} needs {}", tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type)), where, components));
    return std::nullopt;
  }
  if (std::find(allowedComponentTypes.begin(), allowedComponentTypes.end(), a.componentType) == allowedComponentTypes.end()) {
    p.add(at, fmt::format("component type {} is not allowed for {}", a.componentType, where));
    return std::nullopt;
  }
  if (a.bufferView < 0 || a.bufferView >= static_cast<int>(m.bufferViews.size())) {
    p.add(at, "has no valid bufferView");
    return std::nullopt;
  }
  const tinygltf::BufferView& view = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
  if (view.buffer < 0 || view.buffer >= static_cast<int>(m.buffers.size())) {
    p.add(fmt::format("bufferViews[{}]", a.bufferView), "has no valid buffer");
    return std::nullopt;
  }
  const std::vector<unsigned char>& data = m.buffers[static_cast<std::size_t>(view.buffer)].data;
  const int componentSize = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
  const std::uint64_t elementSize = std::uint64_t(componentSize) * std::uint64_t(components);
  const std::uint64_t stride = view.byteStride ? view.byteStride : elementSize;
  if (stride < elementSize) {
    p.add(fmt::format("bufferViews[{}]", a.bufferView), "byteStride is smaller than an element");
    return std::nullopt;
  }
  const std::uint64_t count = a.count;
  if (count > 0) {
    // (count - 1) * stride cannot overflow: count and stride come from size_t fields below 2^40
    // in any file under the size cap, and the check fails long before.
    if (count > (std::uint64_t(1) << 40) || stride > (std::uint64_t(1) << 20)) {
      p.add(at, fmt::format("count {} x stride {} is absurd", count, stride));
      return std::nullopt;
    }
    const std::uint64_t end = std::uint64_t(a.byteOffset) + (count - 1) * stride + elementSize;
    if (end > view.byteLength) {
      p.add(at, fmt::format("offset {} + {} elements x stride {} runs past its buffer view ({} bytes)", a.byteOffset, count,
                            stride, view.byteLength));
      return std::nullopt;
    }
  }
  if (std::uint64_t(view.byteOffset) + view.byteLength > data.size()) {
    p.add(fmt::format("bufferViews[{}]", a.bufferView),
          fmt::format("offset {} + length {} runs past its buffer ({} bytes)", view.byteOffset, view.byteLength, data.size()));
    return std::nullopt;
  }
  return AccessorBytes{data.data() + view.byteOffset + a.byteOffset, stride, count, a.componentType, componentSize,
                       a.normalized};
}

// Reads accessor `index` as floats (`components` per element), converting normalized integers.
std::vector<float> readFloats(const tinygltf::Model& m, int index, int components, const std::string& where, Problems& p,
                              const std::vector<int>& allowedComponentTypes) {
  const auto bytes = accessorBytes(m, index, components, where, p, allowedComponentTypes);
  if (!bytes) return {};
  std::vector<float> out(static_cast<std::size_t>(bytes->count) * static_cast<std::size_t>(components));
  for (std::uint64_t e = 0; e < bytes->count; ++e) {
    for (int c = 0; c < components; ++c) {
      const unsigned char* src = bytes->base + e * bytes->stride + std::uint64_t(c) * std::uint64_t(bytes->componentSize);
      const bool normalized = bytes->normalized;
      float v = 0;
      switch (bytes->componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: std::memcpy(&v, src, 4); break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: v = normalized ? float(*src) / 255.0f : float(*src); break;
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
          const auto b = static_cast<std::int8_t>(*src);
          v = normalized ? std::max(float(b) / 127.0f, -1.0f) : float(b);  // glTF §3.11
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
          std::int16_t s16;
          std::memcpy(&s16, src, 2);
          v = normalized ? std::max(float(s16) / 32767.0f, -1.0f) : float(s16);
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
          std::uint16_t u16;
          std::memcpy(&u16, src, 2);
          v = normalized ? float(u16) / 65535.0f : float(u16);
          break;
        }
        default: break;
      }
      if (!std::isfinite(v)) {
        p.add(fmt::format("accessors[{}]", index), fmt::format("element {} is not finite", e));
        return {};
      }
      out[static_cast<std::size_t>(e) * components + c] = v;
    }
  }
  return out;
}

// Reads an index accessor exactly (as integers) and checks each index against the vertex count.
std::vector<std::uint32_t> readIndices(const tinygltf::Model& m, int index, std::size_t vertexCount, const std::string& where,
                                       Problems& p) {
  const auto bytes = accessorBytes(m, index, 1, where, p,
                                   {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT});
  if (!bytes) return {};
  std::vector<std::uint32_t> out(static_cast<std::size_t>(bytes->count));
  for (std::size_t i = 0; i < out.size(); ++i) {
    const unsigned char* src = bytes->base + i * bytes->stride;
    std::uint32_t v = 0;
    if (bytes->componentSize == 1) v = *src;
    else if (bytes->componentSize == 2) v = std::uint32_t(src[0]) | std::uint32_t(src[1]) << 8;
    else std::memcpy(&v, src, 4);
    if (v >= vertexCount) {
      p.add(where, fmt::format("index {} at position {} is not below the vertex count {}", v, i, vertexCount));
      return {};
    }
    out[i] = v;
  }
  if (out.size() % 3 != 0) p.add(where, fmt::format("has {} indices, not a multiple of 3", out.size()));
  return out;
}

glm::mat4 localMatrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    glm::mat4 m;
    for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = static_cast<float>(node.matrix[static_cast<std::size_t>(i)]);
    return m;
  }
  glm::mat4 m(1);
  if (node.translation.size() == 3) {
    m = glm::translate(m, glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
  }
  if (node.rotation.size() == 4) {  // glTF quaternions are (x, y, z, w)
    const glm::quat q(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                      static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2]));
    m *= glm::mat4_cast(glm::normalize(q));
  }
  if (node.scale.size() == 3) m = glm::scale(m, glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
  return m;
}

struct Loaded {
  tinygltf::Model model;
  std::vector<std::string> warnings;
};

Loaded loadModel(const std::vector<unsigned char>& bytes, bool binary, const fs::path& baseDirIn, const std::string& name) {
  Problems p(name);
  const std::string text = jsonText(bytes, binary, p);
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::exception& e) {  // parse errors, and number overflow (1e999)
    p.add("", fmt::format("is not valid JSON ({})", e.what()));
    p.throwIfAny();
  }
  if (!root.is_object()) p.add("", "is not a glTF JSON object");
  p.throwIfAny();
  const fs::path baseDir = baseDirIn.empty() ? fs::path(".") : baseDirIn;
  checkFinite(root, "", p);
  checkUris(root, baseDir, p);
  checkNodeGraph(root, p);
  checkLights(root, p);
  p.throwIfAny();

  // KHR_lights_punctual lets a spot light omit "spot" (defaults apply); tinygltf 2.7 refuses
  // such a light ("Spot light description not found"), so the defaults are written in.
  std::string patchedText = text;
  std::vector<unsigned char> patchedBytes = bytes;
  if (addSpotDefaults(root)) {
    patchedText = root.dump();
    if (binary) patchedBytes = replaceGlbJson(bytes, patchedText);
  }

  Confinement confinement{fs::weakly_canonical(baseDir)};
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({fileExists, expandFilePath, readWholeFile, writeWholeFile, &confinement});
  loader.SetImageLoader(loadImage, nullptr);
  Loaded loaded;
  std::string err, warn;
  const bool ok = binary ? loader.LoadBinaryFromMemory(&loaded.model, &err, &warn, patchedBytes.data(),
                                                       static_cast<unsigned int>(patchedBytes.size()), baseDir.string())
                         : loader.LoadASCIIFromString(&loaded.model, &err, &warn, patchedText.c_str(),
                                                      static_cast<unsigned int>(patchedText.size()), baseDir.string());
  if (!ok || !err.empty()) {
    std::string why = err.empty() ? "tinygltf could not load it" : err;
    while (!why.empty() && why.back() == '\n') why.pop_back();
    p.add("", why);
    p.throwIfAny();
  }
  if (!warn.empty()) loaded.warnings.push_back(fmt::format("{}: {}", name, warn));
  return loaded;
}

struct Visit {
  int node;
  glm::mat4 world;
};

// The nodes of the default scene (or every root), depth first, with their world matrices.
std::vector<Visit> traverse(const tinygltf::Model& m) {
  std::vector<int> roots;
  if (!m.scenes.empty()) {
    const int s = m.defaultScene >= 0 && m.defaultScene < static_cast<int>(m.scenes.size()) ? m.defaultScene : 0;
    roots = m.scenes[static_cast<std::size_t>(s)].nodes;
  } else {
    std::vector<bool> child(m.nodes.size());
    for (const tinygltf::Node& n : m.nodes) {
      for (int c : n.children) child[static_cast<std::size_t>(c)] = true;
    }
    for (std::size_t i = 0; i < m.nodes.size(); ++i) {
      if (!child[i]) roots.push_back(static_cast<int>(i));
    }
  }
  std::vector<Visit> out;
  std::function<void(int, const glm::mat4&)> visit = [&](int index, const glm::mat4& parent) {
    if (index < 0 || index >= static_cast<int>(m.nodes.size())) return;
    const tinygltf::Node& node = m.nodes[static_cast<std::size_t>(index)];
    const glm::mat4 world = parent * localMatrix(node);
    out.push_back({index, world});
    for (int c : node.children) visit(c, world);  // acyclic and depth-limited: checked before
  };
  for (int r : roots) visit(r, glm::mat4(1));
  return out;
}

// KHR_mesh_quantization (what gltfpack writes by default) allows integer positions, normals and
// texture coordinates; without it only the core types are legal.
bool quantized(const tinygltf::Model& m) {
  return std::find(m.extensionsUsed.begin(), m.extensionsUsed.end(), "KHR_mesh_quantization") != m.extensionsUsed.end();
}

MeshData primitiveMesh(const tinygltf::Model& m, const tinygltf::Primitive& prim, const std::string& where, Problems& p) {
  MeshData mesh;
  constexpr int kF = TINYGLTF_COMPONENT_TYPE_FLOAT, kB = TINYGLTF_COMPONENT_TYPE_BYTE,
                kUB = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, kS = TINYGLTF_COMPONENT_TYPE_SHORT,
                kUS = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  const bool q = quantized(m);
  const std::vector<int> positionTypes = q ? std::vector<int>{kF, kB, kUB, kS, kUS} : std::vector<int>{kF};
  const std::vector<int> normalTypes = q ? std::vector<int>{kF, kB, kS} : std::vector<int>{kF};
  const std::vector<int> uvTypes = q ? std::vector<int>{kF, kB, kUB, kS, kUS} : std::vector<int>{kF, kUB, kUS};
  const auto position = prim.attributes.find("POSITION");
  if (position == prim.attributes.end()) {
    p.add(where, "has no POSITION");
    return mesh;
  }
  const std::vector<float> pos = readFloats(m, position->second, 3, where + " POSITION", p, positionTypes);
  const std::size_t n = pos.size() / 3;
  if (n == 0) return mesh;  // reported (or empty): nothing to build
  for (std::size_t i = 0; i < n; ++i) mesh.positions.push_back({pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]});
  std::vector<float> normals, uvs;
  if (const auto it = prim.attributes.find("NORMAL"); it != prim.attributes.end()) {
    normals = readFloats(m, it->second, 3, where + " NORMAL", p, normalTypes);
  }
  if (const auto it = prim.attributes.find("TEXCOORD_0"); it != prim.attributes.end()) {
    uvs = readFloats(m, it->second, 2, where + " TEXCOORD_0", p, uvTypes);
  }
  if (!normals.empty() && normals.size() != pos.size()) p.add(where, "NORMAL and POSITION counts differ"), normals.clear();
  if (!uvs.empty() && uvs.size() / 2 != n) p.add(where, "TEXCOORD_0 and POSITION counts differ"), uvs.clear();
  for (std::size_t i = 0; i < n; ++i) {
    mesh.normals.push_back(normals.empty() ? glm::vec3(0) : glm::vec3(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]));
    // glTF's v = 0 is the image's top; lightpack's (OpenGL's) is its bottom.
    mesh.uvs.push_back(uvs.empty() ? glm::vec2(0) : glm::vec2(uvs[2 * i], 1.0f - uvs[2 * i + 1]));
  }
  if (prim.indices >= 0) {
    mesh.indices = readIndices(m, prim.indices, n, where + " indices", p);
  } else {
    if (n % 3 != 0) p.add(where, fmt::format("has {} vertices and no indices: not whole triangles", n));
    for (std::uint32_t i = 0; i + 2 < n; i += 3) mesh.indices.insert(mesh.indices.end(), {i, i + 1, i + 2});
  }
  bool normalsUsable = !normals.empty();
  for (glm::vec3& v : mesh.normals) {
    const float len = glm::length(v);
    if (len > 0) v /= len; else normalsUsable = false;
  }
  if (!normalsUsable) generateSmoothNormals(mesh);
  mesh.closed = isClosed(mesh);
  return mesh;
}

// Appends `part`, transformed by `world`, to `into`.
void appendTransformed(MeshData& into, const MeshData& part, const glm::mat4& world) {
  const auto base = static_cast<std::uint32_t>(into.positions.size());
  const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(world)));
  for (std::size_t i = 0; i < part.positions.size(); ++i) {
    into.positions.push_back(glm::vec3(world * glm::vec4(part.positions[i], 1)));
    into.normals.push_back(glm::normalize(normalMatrix * part.normals[i]));
    into.uvs.push_back(part.uvs[i]);
  }
  const bool flip = glm::determinant(glm::mat3(world)) < 0;  // mirrored: keep triangles facing out
  for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
    into.indices.push_back(base + part.indices[t]);
    into.indices.push_back(base + part.indices[t + (flip ? 2 : 1)]);
    into.indices.push_back(base + part.indices[t + (flip ? 1 : 2)]);
  }
}

}  // namespace

GltfScene loadGltf(const fs::path& path) {
  const std::string ext = lowercaseExtension(path);
  return loadGltfFromMemory(readFile(path, path.string()), ext == ".glb", path.parent_path(), path.string());
}

namespace {

// The layer of the texture array that holds texture `textureIndex`'s image, adding it the first
// time; 0 (white) when it names no image.
int layerFor(const tinygltf::Model& m, int textureIndex, const std::string& where, std::vector<TextureData>& textures,
             std::map<int, int>& layerOfImage, Problems& p) {
  const int source =
      textureIndex < static_cast<int>(m.textures.size()) ? m.textures[static_cast<std::size_t>(textureIndex)].source : -1;
  if (source < 0 || source >= static_cast<int>(m.images.size())) {
    p.add(where, "names no image");
    return 0;
  }
  if (const auto it = layerOfImage.find(source); it != layerOfImage.end()) return it->second;
  const tinygltf::Image& image = m.images[static_cast<std::size_t>(source)];
  if (image.image.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    p.add(fmt::format("images[{}]", source), "was not decoded to RGBA8");
    return 0;
  }
  textures.push_back({image.width, image.height, image.image});
  return layerOfImage[source] = static_cast<int>(textures.size());
}

// Materials, by the metallic-roughness mapping of docs/scene-format.md, and their textures.
void importMaterials(const tinygltf::Model& m, const std::string& name, GltfScene& out, std::vector<TextureData>& textures,
                     Problems& p) {
  std::map<int, int> layerOfImage;
  for (std::size_t i = 0; i < m.materials.size(); ++i) {
    const tinygltf::PbrMetallicRoughness& pbr = m.materials[i].pbrMetallicRoughness;
    const auto& f = pbr.baseColorFactor;
    const glm::vec3 base = f.size() >= 3 ? glm::vec3(f[0], f[1], f[2]) : glm::vec3(1);
    const float metallic = std::clamp(static_cast<float>(pbr.metallicFactor), 0.0f, 1.0f);
    const float roughness = std::clamp(static_cast<float>(pbr.roughnessFactor), 0.0f, 1.0f);
    SceneMaterial material;
    material.material.baseColor = base * (1 - metallic);
    material.material.specularColor = glm::vec3(0.04f * (1 - metallic)) + base * metallic;
    const float r4 = roughness * roughness * roughness * roughness;
    material.material.shininess = r4 > 0 ? std::clamp(2 / r4 - 2, 1.0f, kMaxGltfShininess) : kMaxGltfShininess;
    const std::string materialName = fmt::format("#material{}", i);
    int layer = 0;
    if (pbr.baseColorTexture.index >= 0) {
      layer = layerFor(m, pbr.baseColorTexture.index, fmt::format("materials[{}].pbrMetallicRoughness.baseColorTexture", i),
                       textures, layerOfImage, p);
      if (pbr.baseColorTexture.texCoord != 0) {
        out.warnings.push_back(fmt::format("{}: materials[{}] uses TEXCOORD_{}; lightpack reads TEXCOORD_0", name, i,
                                           pbr.baseColorTexture.texCoord));
      }
    }
    out.scene.materials[materialName] = material;
    out.assets.materialLayers[materialName] = layer;
  }
}

// The world-space bounds of everything imported so far, for a default camera.
struct Bounds {
  glm::vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
  void add(const MeshData& mesh, const glm::mat4& world) {
    for (const glm::vec3& pos : mesh.positions) {
      const glm::vec3 w = glm::vec3(world * glm::vec4(pos, 1));
      lo = glm::min(lo, w);
      hi = glm::max(hi, w);
    }
  }
};

// An object per triangle primitive of the node's mesh (primitives are loaded once, by key).
void importMesh(const tinygltf::Model& m, const Visit& v, const std::string& name, GltfScene& out, Bounds& bounds,
                Problems& p) {
  const tinygltf::Node& node = m.nodes[static_cast<std::size_t>(v.node)];
  if (node.mesh >= static_cast<int>(m.meshes.size())) {
    p.add(fmt::format("nodes[{}].mesh", v.node), "is not a mesh index");
    return;
  }
  const tinygltf::Mesh& mesh = m.meshes[static_cast<std::size_t>(node.mesh)];
  for (std::size_t k = 0; k < mesh.primitives.size(); ++k) {
    const tinygltf::Primitive& prim = mesh.primitives[k];
    const std::string key = fmt::format("#mesh{}.{}", node.mesh, k);
    const std::string primWhere = fmt::format("meshes[{}].primitives[{}]", node.mesh, k);
    if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) {
      out.warnings.push_back(fmt::format("{}: {} has mode {}; only triangles are drawn", name, primWhere, prim.mode));
      continue;
    }
    if (!out.assets.meshes.contains(key)) {
      MeshData data = primitiveMesh(m, prim, primWhere, p);
      if (data.indices.empty()) continue;
      out.assets.meshes[key] = std::move(data);
    }
    SceneObject object;
    object.mesh = key;
    if (prim.material >= 0 && prim.material < static_cast<int>(m.materials.size())) {
      object.material = fmt::format("#material{}", prim.material);
    } else if (prim.material >= 0) {
      p.add(primWhere + ".material", "is not a material index");
    }
    object.matrix = v.world;
    out.scene.objects.push_back(object);
    bounds.add(out.assets.meshes[key], v.world);
  }
}

// The node's camera: it looks down its own -Z with +Y up (glTF §3.10).
void importCamera(const tinygltf::Model& m, const Visit& v, Camera& cam, Problems& p) {
  const int index = m.nodes[static_cast<std::size_t>(v.node)].camera;
  const tinygltf::Camera& c = m.cameras[static_cast<std::size_t>(index)];
  cam.position = glm::vec3(v.world[3]);
  cam.target = cam.position + glm::normalize(glm::mat3(v.world) * glm::vec3(0, 0, -1));
  cam.up = glm::normalize(glm::mat3(v.world) * glm::vec3(0, 1, 0));
  if (c.type == "orthographic") {
    cam.type = Camera::Type::Orthographic;
    cam.height = static_cast<float>(2 * c.orthographic.ymag);  // ymag is half the view height
    cam.near = static_cast<float>(c.orthographic.znear);
    cam.far = static_cast<float>(c.orthographic.zfar);
  } else {
    cam.type = Camera::Type::Perspective;
    cam.fovY = static_cast<float>(c.perspective.yfov * 180 / M_PI);
    cam.near = static_cast<float>(c.perspective.znear);
    cam.far = c.perspective.zfar > 0 ? static_cast<float>(c.perspective.zfar) : cam.near * 1e5f;  // 0: infinite
  }
  for (const Problem& problem : validate(cam)) p.add(fmt::format("cameras[{}]", index), problem.field + " " + problem.detail);
}

// The node's KHR_lights_punctual light (docs/scene-format.md's mapping).
void importLight(const tinygltf::Model& m, const Visit& v, const tinygltf::Value& value, Scene& scene, Problems& p) {
  const std::string where = fmt::format("nodes[{}]", v.node);
  const int index = value.Has("light") && value.Get("light").IsNumber() ? value.Get("light").GetNumberAsInt() : -1;
  if (index < 0 || index >= static_cast<int>(m.lights.size())) {
    p.add(where + ".extensions.KHR_lights_punctual.light", "is not a light index");
    return;
  }
  const tinygltf::Light& gl = m.lights[static_cast<std::size_t>(index)];
  const glm::vec3 position = glm::vec3(v.world[3]);
  const glm::vec3 direction = glm::normalize(glm::mat3(v.world) * glm::vec3(0, 0, -1));
  Light light;
  if (gl.type == "directional") light = Light::directional(direction);
  else if (gl.type == "spot") light = Light::spot(position, direction);
  else light = Light::point(position);
  if (gl.color.size() == 3) light.color = glm::vec3(gl.color[0], gl.color[1], gl.color[2]);
  light.intensity = static_cast<float>(gl.intensity);
  if (light.isPositional()) {
    light.attenuation = {0, 0, 1};  // the extension's inverse square law
    if (gl.range > 0) light.range = static_cast<float>(gl.range);
  }
  if (light.type == LightType::Spot) {
    light.outerAngle = static_cast<float>(gl.spot.outerConeAngle * 180 / M_PI);
    light.innerAngle = static_cast<float>(gl.spot.innerConeAngle * 180 / M_PI);
  }
  for (const Problem& problem : validate(light)) {
    p.add(fmt::format("extensions.KHR_lights_punctual.lights[{}] (on {})", index, where), problem.field + " " + problem.detail);
  }
  scene.lights.push_back(light);
}

// A camera that frames the scene's bounds, for files without one.
void frameBounds(Scene& scene, const Bounds& bounds) {
  const glm::vec3 center = scene.objects.empty() ? glm::vec3(0) : (bounds.lo + bounds.hi) * 0.5f;
  const float radius = scene.objects.empty() ? 1.0f : std::max(glm::length(bounds.hi - bounds.lo) * 0.5f, 1e-3f);
  scene.camera.target = center;
  scene.camera.position = center + glm::normalize(glm::vec3(0, 0.5f, 1)) * radius * 2.6f;
  scene.camera.fovY = 45;
  scene.camera.near = radius * 0.01f;
  scene.camera.far = radius * 20;
}

}  // namespace

GltfScene loadGltfFromMemory(const std::vector<unsigned char>& bytes, bool binary, const fs::path& baseDir,
                             const std::string& name) {
  Loaded loaded = loadModel(bytes, binary, baseDir, name);
  const tinygltf::Model& m = loaded.model;
  Problems p(name);
  GltfScene out;
  out.warnings = loaded.warnings;
  out.scene.baseDir = baseDir;
  std::vector<TextureData> textures;
  importMaterials(m, name, out, textures, p);

  Bounds bounds;
  bool haveCamera = false;
  for (const Visit& v : traverse(m)) {
    const tinygltf::Node& node = m.nodes[static_cast<std::size_t>(v.node)];
    if (node.mesh >= 0) importMesh(m, v, name, out, bounds, p);
    if (node.camera >= 0 && !haveCamera && node.camera < static_cast<int>(m.cameras.size())) {
      importCamera(m, v, out.scene.camera, p);
      haveCamera = true;
    }
    if (const auto ext = node.extensions.find("KHR_lights_punctual"); ext != node.extensions.end()) {
      importLight(m, v, ext->second, out.scene, p);
    }
  }
  p.throwIfAny();
  if (!haveCamera) frameBounds(out.scene, bounds);
  out.assets.textures = buildTextureArray(textures);
  return out;
}

MeshData loadGltfMesh(const fs::path& path) {
  const GltfScene loaded = loadGltf(path);
  MeshData merged;
  for (const SceneObject& object : loaded.scene.objects) {
    appendTransformed(merged, loaded.assets.meshes.at(object.mesh), object.worldMatrix());
  }
  if (merged.indices.empty()) throw SceneError({fmt::format("{}: has no triangles", path.string())});
  merged.closed = isClosed(merged);
  return merged;
}

}  // namespace lightpack
