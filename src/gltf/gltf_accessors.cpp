// Reading glTF accessors with every byte they span checked against its buffer view and buffer.
#include "gltf_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

namespace lightpack::gltf {

namespace {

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

}  // namespace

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

}  // namespace lightpack::gltf
