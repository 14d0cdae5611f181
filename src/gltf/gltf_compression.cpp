#include "gltf/gltf_compression.hpp"

#include <fmt/format.h>

#ifdef LIGHTPACK_HAS_MESH_DECODERS
#include <draco/compression/decode.h>
#include <meshoptimizer.h>
#endif

#include <cmath>
#include <cstring>
#include <limits>
#include <set>

namespace lightpack::gltf {

bool isEmptyFallbackBuffer(const Json& buffer) {
  const Json& ext = extensionOf(buffer, "EXT_meshopt_compression");
  return !buffer.contains("uri") && ext.is_object() && ext.contains("fallback") && ext["fallback"].is_boolean() &&
         ext["fallback"].get<bool>();
}

namespace {

// The accessors of a Draco primitive's `prim` (its indices and compressed attributes) that have
// no bufferView get the extension's: tinygltf refuses an indices accessor without one.
bool pointDracoAccessorsAtTheirView(Json& root, const Json& prim) {
  const Json& ext = extensionOf(prim, "KHR_draco_mesh_compression");
  if (!ext.contains("bufferView") || !root.contains("accessors") || !root["accessors"].is_array()) return false;
  std::vector<Json> used{prim.contains("indices") ? prim["indices"] : Json()};
  if (ext.contains("attributes") && ext["attributes"].is_object() && prim.contains("attributes") && prim["attributes"].is_object()) {
    for (const auto& [name, id] : ext["attributes"].items()) used.push_back(prim["attributes"].contains(name) ? prim["attributes"][name] : Json());
  }
  bool changed = false;
  for (const Json& index : used) {
    if (!index.is_number_unsigned() || index.get<std::size_t>() >= root["accessors"].size()) continue;
    Json& accessor = root["accessors"][index.get<std::size_t>()];
    if (accessor.is_object() && !accessor.contains("bufferView")) accessor["bufferView"] = ext["bufferView"], changed = true;
  }
  return changed;
}

}  // namespace

bool patchForTinygltf(Json& root) {
  bool changed = false;
  if (root.contains("buffers") && root["buffers"].is_array()) {
    for (Json& buffer : root["buffers"]) {
      if (!isEmptyFallbackBuffer(buffer)) continue;
      buffer["uri"] = "data:application/octet-stream;base64,AAAAAA==";  // 4 zero bytes: tinygltf decodes no empty URI
      buffer["byteLength"] = 4;
      changed = true;
    }
  }
  if (!root.contains("meshes") || !root["meshes"].is_array()) return changed;
  for (const Json& mesh : root["meshes"]) {
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
    for (const Json& prim : mesh["primitives"]) {
      if (extensionOf(prim, "KHR_draco_mesh_compression").is_object()) changed = pointDracoAccessorsAtTheirView(root, prim) || changed;
    }
  }
  return changed;
}

#ifndef LIGHTPACK_HAS_MESH_DECODERS

bool decodesCompressedMeshes() { return false; }
void decompressMeshes(LoadedModel&, Problems&) {}  // the extensions are not read: a file needing them is refused

#else

bool decodesCompressedMeshes() { return true; }

namespace {

// A non-negative whole-number member of `object` (10240 or 10240.0; or `fallback` where absent),
// at most 2^62; -1 where it is not one.
std::int64_t uintMember(const Json& object, const char* key, std::int64_t fallback = -1) {
  if (!object.contains(key)) return fallback;
  const Json& v = object[key];
  if (v.is_number_unsigned()) return static_cast<std::int64_t>(std::min<std::uint64_t>(v.get<std::uint64_t>(), 1ull << 62));
  if (!v.is_number_float()) return -1;
  const double d = v.get<double>();
  return d >= 0 && d == std::floor(d) ? static_cast<std::int64_t>(std::min(d, 0x1p62)) : -1;
}

// A string member of `object`, `fallback` where absent, "" where it is not a string.
std::string stringMember(const Json& object, const char* key, const char* fallback) {
  if (!object.contains(key)) return fallback;
  return object[key].is_string() ? object[key].get<std::string>() : "";
}

// The bytes [offset, offset + length) of buffer `index`, or nullptr (reported) where they are not all there.
const unsigned char* bytesOf(const tinygltf::Model& m, std::int64_t index, std::int64_t offset, std::int64_t length,
                             const std::string& where, Problems& p) {
  if (index < 0 || index >= static_cast<std::int64_t>(m.buffers.size())) {
    p.add(where + ".buffer", "is not a buffer index");
    return nullptr;
  }
  const std::vector<unsigned char>& data = m.buffers[static_cast<std::size_t>(index)].data;
  if (offset < 0 || length < 0 || static_cast<std::uint64_t>(offset) + static_cast<std::uint64_t>(length) > data.size()) {
    p.add(where, fmt::format("reads bytes {}..{} of buffers[{}], which has {}", offset, offset + length, index, data.size()));
    return nullptr;
  }
  return data.data() + offset;
}

// What a file may still decode into (kMaxDecodedBufferBytes in all: fallback buffers and Draco's
// attributes and indices together), taken before each allocation.
struct Budget {
  std::uint64_t left = kMaxDecodedBufferBytes;
  std::set<std::size_t> sized, refused;  // fallback buffers given their bytes, and refused them (said once)
  bool take(std::uint64_t bytes, const std::string& where, Problems& p) {
    if (bytes > left) {
      p.add(where, fmt::format("would decode past the {} MiB a file may decode into", kMaxDecodedBufferBytes >> 20));
      return false;
    }
    left -= bytes;
    return true;
  }
};

// Room for `size` bytes at `offset` of buffer `index`; an empty fallback buffer first gets the
// byteLength its JSON gives it (from `budget`). nullptr (reported) where that is not possible.
unsigned char* roomIn(LoadedModel& loaded, std::size_t index, std::uint64_t offset, std::uint64_t size, const std::string& where,
                      Budget& budget, Problems& p) {
  std::vector<unsigned char>& data = loaded.model.buffers[index].data;
  const Json& buffers = loaded.json["buffers"];  // an array: tinygltf made buffers[index] from it
  const Json& declaredBuffer = buffers.is_array() && index < buffers.size() ? buffers[index] : buffers;
  if (isEmptyFallbackBuffer(declaredBuffer) && !budget.sized.contains(index)) {  // still as patchForTinygltf left it
    if (budget.refused.contains(index)) return nullptr;  // said once
    const std::int64_t declared = uintMember(declaredBuffer, "byteLength");
    const std::string at = fmt::format("buffers[{}].byteLength", index);
    if (declared < 0) p.add(at, "is not a whole number of bytes");
    if (declared < 0 || !budget.take(static_cast<std::uint64_t>(declared), at, p)) {
      budget.refused.insert(index);
      return nullptr;
    }
    data.assign(static_cast<std::size_t>(declared), 0);
    budget.sized.insert(index);
  }
  if (offset > data.size() || size > data.size() - offset) {
    p.add(where, fmt::format("decodes {} bytes at {} of buffers[{}], which has {}", size, offset, index, data.size()));
    return nullptr;
  }
  return data.data() + offset;
}

// Decodes bufferViews[v]'s EXT_meshopt_compression `ext` into the view's own bytes.
void decodeMeshoptView(LoadedModel& loaded, std::size_t v, const Json& ext, Budget& budget, Problems& p) {
  const std::string where = fmt::format("bufferViews[{}].extensions.EXT_meshopt_compression", v);
  const std::int64_t stride = uintMember(ext, "byteStride"), n = uintMember(ext, "count"), length = uintMember(ext, "byteLength");
  const std::string mode = stringMember(ext, "mode", ""), filter = stringMember(ext, "filter", "NONE");
  if (stride <= 0 || stride > 256 || n < 0 || n > (1 << 28) || length < 0 || uintMember(ext, "byteOffset", 0) < 0) {
    return p.add(where, "needs whole numbers: byteLength, byteStride (1 to 256), count (at most 2^28), byteOffset (0 or more)");
  }
  if (filter != "NONE" && filter != "OCTAHEDRAL" && filter != "QUATERNION" && filter != "EXPONENTIAL") {
    return p.add(where + ".filter", fmt::format("\"{}\" is not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL", filter));
  }
  const bool indices = mode == "TRIANGLES" || mode == "INDICES";
  if ((mode == "ATTRIBUTES" && stride % 4 != 0) || (indices && stride != 2 && stride != 4) || (mode == "TRIANGLES" && n % 3 != 0) ||
      (!indices && mode != "ATTRIBUTES")) {
    return p.add(where, fmt::format("mode \"{}\" with byteStride {} and count {} is not one the extension allows", mode, stride, n));
  }
  const std::int64_t from = uintMember(ext, "buffer");
  static const Json none = Json::array();
  const Json& buffers = loaded.json.contains("buffers") && loaded.json["buffers"].is_array() ? loaded.json["buffers"] : none;
  if (from >= 0 && from < static_cast<std::int64_t>(buffers.size()) && isEmptyFallbackBuffer(buffers[static_cast<std::size_t>(from)])) {
    return p.add(where + ".buffer", "names a fallback buffer, which holds no compressed data");
  }
  const tinygltf::BufferView& view = loaded.model.bufferViews[v];
  const auto size = static_cast<std::uint64_t>(stride * n);
  if (view.buffer < 0 || view.buffer >= static_cast<int>(loaded.model.buffers.size())) {
    return p.add(fmt::format("bufferViews[{}].buffer", v), "is not a buffer index");
  }
  if (size > view.byteLength) return p.add(where, fmt::format("decodes {} bytes into a view of {}", size, view.byteLength));
  // The room first: sizing a fallback buffer reallocates it, so no pointer into it is taken before.
  unsigned char* out = roomIn(loaded, static_cast<std::size_t>(view.buffer), view.byteOffset, size, where, budget, p);
  const unsigned char* source = out ? bytesOf(loaded.model, from, uintMember(ext, "byteOffset", 0), length, where, p) : nullptr;
  if (!source) return;
  const auto count_ = static_cast<std::size_t>(n), stride_ = static_cast<std::size_t>(stride), length_ = static_cast<std::size_t>(length);
  const int status = mode == "ATTRIBUTES" ? meshopt_decodeVertexBuffer(out, count_, stride_, source, length_)
                     : mode == "TRIANGLES" ? meshopt_decodeIndexBuffer(out, count_, stride_, source, length_)
                                           : meshopt_decodeIndexSequence(out, count_, stride_, source, length_);
  if (status != 0) return p.add(where, fmt::format("is corrupt (meshoptimizer's decoder says {})", status));
  if (filter == "OCTAHEDRAL" && !indices && (stride == 4 || stride == 8)) {
    meshopt_decodeFilterOct(out, count_, stride_);
  } else if (filter == "QUATERNION" && !indices && stride == 8) {
    meshopt_decodeFilterQuat(out, count_, stride_);
  } else if (filter == "EXPONENTIAL" && !indices) {
    meshopt_decodeFilterExp(out, count_, stride_);
  } else if (filter != "NONE") {
    p.add(where, fmt::format("filter \"{}\" does not go with mode \"{}\" and byteStride {}", filter, mode, stride));
  }
}

// The decoded Draco mesh of a primitive's extension, or nullptr (reported).
std::unique_ptr<draco::Mesh> dracoMesh(const tinygltf::Model& m, const Json& ext, const std::string& where, Problems& p) {
  const std::int64_t v = uintMember(ext, "bufferView");
  if (v < 0 || v >= static_cast<std::int64_t>(m.bufferViews.size())) {
    p.add(where + ".bufferView", "is not a bufferView index");
    return nullptr;
  }
  const tinygltf::BufferView& view = m.bufferViews[static_cast<std::size_t>(v)];
  const unsigned char* bytes = bytesOf(m, view.buffer, static_cast<std::int64_t>(view.byteOffset), static_cast<std::int64_t>(view.byteLength),
                                       fmt::format("bufferViews[{}]", v), p);
  if (!bytes) return nullptr;
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bytes), view.byteLength);
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) {
    p.add(where, fmt::format("is not a Draco mesh ({})", decoded.status().error_msg_string()));
    return nullptr;
  }
  return std::move(decoded).value();
}

// Appends `bytes` to the model as a buffer and view of their own; the view's index.
int appendView(tinygltf::Model& m, std::vector<unsigned char> bytes) {
  tinygltf::BufferView view;
  view.buffer = static_cast<int>(m.buffers.size());
  view.byteLength = bytes.size();
  m.buffers.emplace_back().data = std::move(bytes);
  m.bufferViews.push_back(view);
  return static_cast<int>(m.bufferViews.size()) - 1;
}

// True (with room taken from `budget`) where accessor `a` expects `count` elements of `bytes` in all.
bool fits(const tinygltf::Model& m, int a, std::size_t count, std::uint64_t bytes, const std::string& where, Budget& budget, Problems& p) {
  const tinygltf::Accessor& accessor = m.accessors[static_cast<std::size_t>(a)];
  if (accessor.count != count) {
    p.add(where, fmt::format("accessors[{}] has count {}, the Draco mesh {}", a, accessor.count, count));
    return false;
  }
  return budget.take(bytes, where, p);
}

// Points accessor `a` at `values` (floats or uint32s).
template <class T>
void pointAccessor(tinygltf::Model& m, int a, const std::vector<T>& values, int componentType) {
  tinygltf::Accessor& accessor = m.accessors[static_cast<std::size_t>(a)];
  std::vector<unsigned char> bytes(values.size() * sizeof(T));
  std::memcpy(bytes.data(), values.data(), bytes.size());
  accessor.bufferView = appendView(m, std::move(bytes));
  accessor.byteOffset = 0;
  accessor.componentType = componentType;
  accessor.normalized = false;
  accessor.sparse.isSparse = false;
}

// Decodes meshes[mesh].primitives[k]'s KHR_draco_mesh_compression `ext` and points the
// primitive's compressed accessors at the decoded values.
void decodeDracoPrimitive(tinygltf::Model& m, std::size_t mesh, std::size_t k, const Json& ext, Budget& budget, Problems& p) {
  const std::string where = fmt::format("meshes[{}].primitives[{}].extensions.KHR_draco_mesh_compression", mesh, k);
  const std::unique_ptr<draco::Mesh> decoded = dracoMesh(m, ext, where, p);
  if (!decoded) return;
  const tinygltf::Primitive& prim = m.meshes[mesh].primitives[k];
  const auto points = static_cast<std::size_t>(decoded->num_points());
  if (!ext.contains("attributes") || !ext["attributes"].is_object()) return p.add(where + ".attributes", "is missing");
  for (const auto& [name, id] : ext["attributes"].items()) {
    const auto accessor = prim.attributes.find(name);
    const bool validId = id.is_number_unsigned() && id.get<std::uint64_t>() <= std::numeric_limits<std::uint32_t>::max();
    const draco::PointAttribute* attribute = validId ? decoded->GetAttributeByUniqueId(id.get<std::uint32_t>()) : nullptr;
    if (accessor == prim.attributes.end() || accessor->second < 0 || accessor->second >= static_cast<int>(m.accessors.size()) || !attribute) {
      p.add(where + ".attributes." + name, "names no attribute of both the primitive and the Draco mesh");
      continue;
    }
    const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(m.accessors[static_cast<std::size_t>(accessor->second)].type));
    if (components <= 0 || components > 4 || attribute->num_components() != components) {
      p.add(where + ".attributes." + name, fmt::format("has {} components, its accessor {}", attribute->num_components(), components));
      continue;
    }
    const std::string at = where + ".attributes." + name;
    const std::size_t floats = points * static_cast<std::size_t>(components);
    if (!fits(m, accessor->second, points, floats * sizeof(float), at, budget, p)) continue;
    std::vector<float> values(floats);
    bool converted = true;
    for (draco::PointIndex i(0); i < decoded->num_points(); ++i) {
      converted = converted && attribute->ConvertValue<float>(attribute->mapped_index(i), static_cast<std::int8_t>(components),
                                                              &values[i.value() * static_cast<std::size_t>(components)]);
    }
    if (!converted) {
      p.add(at, "has values Draco cannot convert to floats");
      continue;
    }
    pointAccessor(m, accessor->second, values, TINYGLTF_COMPONENT_TYPE_FLOAT);
  }
  if (prim.indices < 0 || prim.indices >= static_cast<int>(m.accessors.size())) return p.add(where, "needs the primitive's indices accessor");
  const auto corners = 3 * static_cast<std::size_t>(decoded->num_faces());
  if (!fits(m, prim.indices, corners, corners * sizeof(std::uint32_t), where, budget, p)) return;
  std::vector<std::uint32_t> indices;
  indices.reserve(corners);
  for (draco::FaceIndex f(0); f < decoded->num_faces(); ++f) {
    for (int c = 0; c < 3; ++c) indices.push_back(decoded->face(f)[c].value());
  }
  pointAccessor(m, prim.indices, indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
}

}  // namespace

void decompressMeshes(LoadedModel& loaded, Problems& p) {
  const Json& root = loaded.json;
  Budget budget;
  if (root.contains("bufferViews") && root["bufferViews"].is_array()) {
    for (std::size_t v = 0; v < root["bufferViews"].size() && v < loaded.model.bufferViews.size(); ++v) {
      const Json& ext = gltf::extensionOf(root["bufferViews"][v], "EXT_meshopt_compression");
      if (ext.is_object()) {
        decodeMeshoptView(loaded, v, ext, budget, p);
        continue;
      }
      // A view of a fallback buffer with no data must be decoded: else it would read zeros.
      const auto b = static_cast<std::size_t>(loaded.model.bufferViews[v].buffer);
      if (root.contains("buffers") && root["buffers"].is_array() && b < root["buffers"].size() && isEmptyFallbackBuffer(root["buffers"][b])) {
        p.add(fmt::format("bufferViews[{}]", v), fmt::format("lies in buffers[{}], a fallback buffer with no data, and has no "
                                                             "EXT_meshopt_compression object to decode it from", b));
      }
    }
  }
  if (!root.contains("meshes") || !root["meshes"].is_array()) return;
  for (std::size_t mesh = 0; mesh < root["meshes"].size() && mesh < loaded.model.meshes.size(); ++mesh) {
    const Json& prims = root["meshes"][mesh].contains("primitives") ? root["meshes"][mesh]["primitives"] : Json();
    for (std::size_t k = 0; prims.is_array() && k < prims.size() && k < loaded.model.meshes[mesh].primitives.size(); ++k) {
      const Json& ext = gltf::extensionOf(prims[k], "KHR_draco_mesh_compression");
      if (ext.is_object()) decodeDracoPrimitive(loaded.model, mesh, k, ext, budget, p);
    }
  }
}

#endif

}  // namespace lightpack::gltf
