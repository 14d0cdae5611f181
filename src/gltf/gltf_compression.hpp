// Compressed glTF geometry (private to lightpack::core): EXT_meshopt_compression buffer views and
// KHR_draco_mesh_compression primitives, decoded into the model so that the accessor readers
// see plain data (docs/scene-format.md#compressed-meshes). Not in the web build.
#pragma once

#include "gltf/gltf_model.hpp"

namespace lightpack::gltf {

/// The most a compressed file may decode into, all its fallback buffers and Draco meshes'
/// attributes and indices together: checked before each is allocated.
inline constexpr std::uint64_t kMaxDecodedBufferBytes = 1ull << 30;

/// True where this build reads the two extensions (not the web build).
bool decodesCompressedMeshes();

/// EXT_meshopt_compression or KHR_draco_mesh_compression.
inline bool isCompressedMeshExtension(const std::string& name) {
  return name == "EXT_meshopt_compression" || name == "KHR_draco_mesh_compression";
}

/// An EXT_meshopt_compression fallback buffer that carries no data (`"fallback": true`, no uri).
bool isEmptyFallbackBuffer(const Json& buffer);

/// What tinygltf 2.7 refuses and the extensions allow, patched in the document it parses: each
/// EXT_meshopt_compression fallback buffer (`"fallback": true`, no uri) gets a data URI of 4 zero
/// bytes, and a Draco primitive's accessors without a bufferView get the extension's. True when
/// it changed `root`.
bool patchForTinygltf(Json& root);

/// Decodes every compressed buffer view into its buffer (a fallback buffer gets the byteLength
/// `loaded.json` gives it) and every Draco primitive into a buffer of its own (its accessors then
/// read floats and 32-bit indices from it). Each problem names the view or primitive.
void decompressMeshes(LoadedModel& loaded, Problems& p);

}  // namespace lightpack::gltf
