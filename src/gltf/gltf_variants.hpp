// KHR_materials_variants both ways (private to lightpack::core): the variants' names at the
// root, each primitive's material under each variant (docs/scene-format.md#gltf).
#pragma once

#include "gltf/gltf_model.hpp"

#include <string>
#include <vector>

namespace lightpack::gltf {

/// The names in extensions.KHR_materials_variants.variants ("#variant<i>" for one without).
std::vector<std::string> importVariantNames(const Json& root, Problems& p);

/// meshes[mesh].primitives[primitive]'s material key under each of `variantCount` variants ("" where
/// no mapping names the variant); `materials` are the materials' keys by glTF index. Empty when
/// the primitive has no mappings.
std::vector<std::string> importVariantMaterials(const Json& root, int mesh, std::size_t primitive,
                                                const std::vector<std::string>& materials, std::size_t variantCount,
                                                Problems& p);

/// The root extension object for `names`: {"variants": [{"name": ...}, ...]}.
Json variantsJson(const std::vector<std::string>& names);

/// A primitive's extension object for its materials under each variant: one mapping per material,
/// listing the variants that use it ({"mappings": [{"material": i, "variants": [...]}]}), or null
/// when no variant maps the primitive. `materialIndex` gives a material key's glTF index.
Json variantMappingsJson(const std::vector<std::string>& variantMaterials, const std::map<std::string, int>& materialIndex);

}  // namespace lightpack::gltf
