// glTF files into a checked tinygltf model: our own checks on the raw JSON first (URIs, node
// graph, numbers, lights), then tinygltf with file access confined to the file's folder and
// lightpack's own image decoder.
#include "gltf_model.hpp"
#include "gltf_compression.hpp"
#include "scene/scene_json.hpp"

#include "lightpack/file_io.hpp"
#include "lightpack/error.hpp"
#include "lightpack/gltf.hpp"
#include "lightpack/scene_io.hpp"
#include "lightpack/texture.hpp"
#include "lightpack/timings.hpp"

#include "lightpack/parallel.hpp"

#include <fmt/format.h>

#include <algorithm>

#include <string_view>
#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>
#include <cstring>
#include <fstream>
#include <set>

namespace lightpack::gltf {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

std::vector<unsigned char> readFile(const fs::path& path, const std::string& name) {
  try {
    return readBytesCapped({path, kMaxGltfFileBytes, "glTF file", name});
  } catch (const Error& e) {
    throw SceneError({e.what()});
  }
}

namespace {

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

// Each image stored in a buffer view names a view that lies inside a buffer with data: tinygltf
// copies the view's bytes without checking them against the buffer.
void checkImageViews(const Json& root, Problems& p) {
  if (!root.contains("images") || !root["images"].is_array()) return;
  const Json none = Json::array();
  const Json& views = root.contains("bufferViews") && root["bufferViews"].is_array() ? root["bufferViews"] : none;
  const Json& buffers = root.contains("buffers") && root["buffers"].is_array() ? root["buffers"] : none;
  for (std::size_t i = 0; i < root["images"].size(); ++i) {
    const Json& image = root["images"][i];
    if (!image.is_object() || !image.contains("bufferView")) continue;
    const std::string where = fmt::format("images[{}].bufferView", i);
    const Json& index = image["bufferView"];
    if (!index.is_number_unsigned() || index.get<std::size_t>() >= views.size() || !views[index.get<std::size_t>()].is_object()) {
      p.add(where, "is not a bufferView index");
      continue;
    }
    const Json view = views[index.get<std::size_t>()];
    const Json b = view.value("buffer", Json());
    const bool inBuffers = b.is_number_unsigned() && b.get<std::size_t>() < buffers.size() && buffers[b.get<std::size_t>()].is_object();
    const Json buffer = inBuffers ? buffers[b.get<std::size_t>()] : Json::object();
    const Json declared = buffer.value("byteLength", Json()), offset = view.value("byteOffset", Json(0)),
               length = view.value("byteLength", Json());
    const bool numbers = declared.is_number_unsigned() && offset.is_number_unsigned() && length.is_number_unsigned();
    const bool inside = numbers && offset.get<std::uint64_t>() <= declared.get<std::uint64_t>() &&
                        length.get<std::uint64_t>() <= declared.get<std::uint64_t>() - offset.get<std::uint64_t>();
    if (!inBuffers || !inside || isEmptyFallbackBuffer(buffer)) {
      p.add(where, fmt::format("names bufferViews[{}], which does not lie inside a buffer with data", index.get<std::size_t>()));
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
    // Read only as a string: any other JSON value there is reported, not thrown (fuzzing found it).
    const bool named = l.contains("type") && l["type"].is_string();
    const std::string type = named ? l["type"].get<std::string>() : std::string();
    if (type != "directional" && type != "point" && type != "spot") {
      p.add(where + ".type", fmt::format("{} must be \"directional\", \"point\" or \"spot\"",
                                         l.contains("type") ? l["type"].dump() : "\"\""));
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
      const Json spot = l.contains("spot") ? l["spot"] : Json::object();
      const bool numbers = spot.is_object() && (!spot.contains("innerConeAngle") || spot["innerConeAngle"].is_number()) &&
                           (!spot.contains("outerConeAngle") || spot["outerConeAngle"].is_number());
      if (!numbers) {
        p.add(where + ".spot", "must be an object whose innerConeAngle and outerConeAngle are numbers");
        continue;
      }
      const double inner = spot.value("innerConeAngle", 0.0), outer = spot.value("outerConeAngle", M_PI / 4);
      if (!(inner >= 0)) p.add(where + ".spot.innerConeAngle", fmt::format("{} must be >= 0", inner));
      if (!(outer > inner)) p.add(where + ".spot.innerConeAngle", fmt::format("{} must be less than outerConeAngle {}", inner, outer));
      // An angle past pi/2 that is a plausible angle in degrees was most likely written in them.
      auto degreesHint = [](double angle) {
        return angle > 2 && angle <= 90 ? fmt::format(" (degrees? {:g}° = {:.4g} rad)", angle, angle * M_PI / 180) : std::string();
      };
      if (!(outer <= M_PI / 2 + 1e-7)) {
        p.add(where + ".spot.outerConeAngle", fmt::format("{} must be at most pi/2{}", outer, degreesHint(outer)));
      }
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

// tinygltf 2.7 knows no "data:image/webp" URI (it would look for a file of that name): such an
// image's URI is given the generic type, which it decodes; the bytes are the same. True when it
// changed anything.
bool genericWebPDataUris(Json& root) {
  constexpr std::string_view webp = "data:image/webp;base64,";
  if (!root.contains("images") || !root["images"].is_array()) return false;
  bool changed = false;
  for (Json& image : root["images"]) {
    if (!image.is_object() || !image.contains("uri") || !image["uri"].is_string()) continue;
    const std::string uri = image["uri"].get<std::string>();
    if (!uri.starts_with(webp)) continue;
    image["uri"] = "data:application/octet-stream;base64," + uri.substr(webp.size());
    changed = true;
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
  if (!inside(*static_cast<Confinement*>(user), path, nullptr)) {
    if (err) *err = "refused to read " + path;
    return false;
  }
  try {
    *out = readBytesCapped({path, kMaxGltfFileBytes, "glTF buffer"});
    return true;
  } catch (const Error& e) {
    if (err) *err = e.what();
    return false;
  }
}
bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err = "lightpack does not write through tinygltf";
  return false;
}

// Keeps each glTF image's bytes as the file stores them (LoadedModel::encodedImages), so that
// converting the file writes its images as they were; decodeImages decodes them all after the
// parse, on every core, rather than tinygltf one after another.
bool keepImage(tinygltf::Image*, const int index, std::string*, std::string*, int, int, const unsigned char* bytes,
               int size, void* encoded) {
  (*static_cast<std::map<int, std::vector<unsigned char>>*>(encoded))[index].assign(bytes, bytes + size);
  return true;
}

// Decodes every kept image with lightpack's checks (PNG and JPEG only, size caps) into the
// model's images; a failing one adds its problem, in the images' order.
void decodeImages(LoadedModel& loaded, Problems& p) {
  std::vector<std::pair<int, const std::vector<unsigned char>*>> jobs;
  for (const auto& [index, bytes] : loaded.encodedImages) {
    // Without a WebP decoder (the web build) an EXT_texture_webp image is left undecoded: its
    // textures show their fallback source (textureSource), and a file that requires it is refused.
    if (!decodesWebP() && isWebP(bytes.data(), bytes.size())) continue;
    jobs.emplace_back(index, &bytes);
  }
  std::vector<std::string> errors(jobs.size());
  parallelFor(jobs.size(), [&](std::size_t i) {
    const auto& [index, bytes] = jobs[i];
    try {
      TextureData t = decodeTexture(bytes->data(), bytes->size(), fmt::format("images[{}]", index));
      tinygltf::Image& image = loaded.model.images.at(static_cast<std::size_t>(index));
      image.width = t.width;
      image.height = t.height;
      image.component = 4;
      image.bits = 8;
      image.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
      image.image = std::move(t.rgba);  // row 0 at v = 0 already (bottom)
    } catch (const Error& e) {
      errors[i] = e.what();
    }
  });
  for (const std::string& error : errors) {
    if (!error.empty()) p.add("", error);
  }
}

}  // namespace

const Json& extensionOf(const Json& object, const char* name) {
  static const Json none;
  if (!object.is_object() || !object.contains("extensions") || !object["extensions"].is_object()) return none;
  const Json& extensions = object["extensions"];
  return extensions.contains(name) ? extensions[name] : none;
}

int textureSource(const tinygltf::Model& m, int texture) {
  if (texture < 0 || texture >= static_cast<int>(m.textures.size())) return -1;
  const tinygltf::Texture& t = m.textures[static_cast<std::size_t>(texture)];
  if (!decodesWebP()) return t.source;
  if (const auto webp = t.extensions.find("EXT_texture_webp"); webp != t.extensions.end() && webp->second.Has("source")) {
    const tinygltf::Value& source = webp->second.Get("source");
    return source.IsInt() ? source.GetNumberAsInt() : -1;
  }
  return t.source;
}

LoadedModel loadModel(const std::vector<unsigned char>& bytes, bool binary, const fs::path& baseDirIn, const std::string& name,
                      PhaseTimes* timings) {
  std::optional<PhaseTimer> parsing(std::in_place, timings, "read and parse");
  Problems p(name);
  const std::string text = jsonText(bytes, binary, p);
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::exception& e) {  // parse errors, and number overflow (1e999)
    throw SceneError({scene_json::jsonErrorMessage(text, name, e)});
  }
  if (!root.is_object()) p.add("", "is not a glTF JSON object");
  p.throwIfAny();
  const fs::path baseDir = baseDirIn.empty() ? fs::path(".") : baseDirIn;
  checkFinite(root, "", p);
  checkUris(root, baseDir, p);
  checkNodeGraph(root, p);
  checkLights(root, p);
  checkImageViews(root, p);
  p.throwIfAny();

  // KHR_lights_punctual lets a spot light omit "spot" (defaults apply); tinygltf 2.7 refuses
  // such a light ("Spot light description not found"), so the defaults are written in.
  // Compressed meshes and WebP data URIs: what tinygltf refuses and the extensions allow.
  std::string patchedText = text;
  std::vector<unsigned char> patchedBytes = bytes;
  // Only a fallback buffer's patch hides what the file declared (decompressMeshes reads it back):
  // the document is copied for tinygltf only then; the other patches are safe in `root` itself.
  const bool spotsChanged = addSpotDefaults(root), urisChanged = genericWebPDataUris(root);
  const bool fallbacks = root.contains("buffers") && root["buffers"].is_array() &&
                         std::any_of(root["buffers"].begin(), root["buffers"].end(), isEmptyFallbackBuffer);
  Json copy;
  if (fallbacks) copy = root;
  Json& forParser = fallbacks ? copy : root;
  if (patchForTinygltf(forParser) || urisChanged || spotsChanged) {
    patchedText = forParser.dump();
    if (binary) patchedBytes = replaceGlbJson(bytes, patchedText);
  }

  Confinement confinement{fs::weakly_canonical(baseDir)};
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({fileExists, expandFilePath, readWholeFile, writeWholeFile, &confinement});
  LoadedModel loaded;
  loader.SetImageLoader(keepImage, &loaded.encodedImages);
  loaded.json = root;
  std::string err, warn;
  bool ok = false;
  try {  // tinygltf 2.7 throws on some files (std::out_of_range for a GLB buffer of byteLength 0)
    ok = binary ? loader.LoadBinaryFromMemory(&loaded.model, &err, &warn, patchedBytes.data(),
                                              static_cast<unsigned int>(patchedBytes.size()), baseDir.string())
                : loader.LoadASCIIFromString(&loaded.model, &err, &warn, patchedText.c_str(),
                                             static_cast<unsigned int>(patchedText.size()), baseDir.string());
  } catch (const std::exception& e) {
    err = fmt::format("tinygltf could not read it ({})", e.what());
  }
  if (!ok || !err.empty()) {
    std::string why = err.empty() ? "tinygltf could not load it" : err;
    while (!why.empty() && why.back() == '\n') why.pop_back();
    p.add("", why);
    p.throwIfAny();
  }
  if (!warn.empty()) loaded.warnings.push_back(fmt::format("{}: {}", name, warn));
  decompressMeshes(loaded, p);
  p.throwIfAny();
  parsing.reset();
  const PhaseTimer decoding(timings, "decode textures");
  decodeImages(loaded, p);
  p.throwIfAny();
  return loaded;
}

}  // namespace lightpack::gltf
