#include "gltf/gltf_variants.hpp"

#include <fmt/format.h>

#include <map>
#include <optional>

namespace lightpack::gltf {

namespace {

const Json* variantsExtension(const Json& owner) {
  if (!owner.is_object() || !owner.contains("extensions") || !owner["extensions"].is_object()) return nullptr;
  const Json& extensions = owner["extensions"];
  return extensions.contains("KHR_materials_variants") ? &extensions["KHR_materials_variants"] : nullptr;
}

// An index field: a non-negative integer below `count`, else a problem at `where`.
std::optional<std::size_t> indexIn(const Json& value, std::size_t count, const std::string& where, const char* what, Problems& p) {
  if (!value.is_number_integer() || value.get<long long>() < 0 || static_cast<std::size_t>(value.get<long long>()) >= count) {
    p.add(where, fmt::format("is not a {} index (there are {})", what, count));
    return std::nullopt;
  }
  return static_cast<std::size_t>(value.get<long long>());
}

}  // namespace

std::vector<std::string> importVariantNames(const Json& root, Problems& p) {
  std::vector<std::string> names;
  const Json* extension = variantsExtension(root);
  if (!extension) return names;
  const std::string where = "extensions.KHR_materials_variants.variants";
  if (!extension->is_object() || !extension->contains("variants") || !(*extension)["variants"].is_array()) {
    p.add(where, "is missing or not an array");
    return names;
  }
  for (const Json& variant : (*extension)["variants"]) {
    const std::size_t i = names.size();
    const bool named = variant.is_object() && variant.contains("name") && variant["name"].is_string();
    if (!named) p.add(fmt::format("{}[{}].name", where, i), "is missing or not a string");
    names.push_back(named ? variant["name"].get<std::string>() : fmt::format("#variant{}", i));
  }
  return names;
}

std::vector<std::string> importVariantMaterials(const Json& root, int mesh, std::size_t primitive,
                                                const std::vector<std::string>& materials, std::size_t variantCount,
                                                Problems& p) {
  // The primitive exists: tinygltf read it from this document.
  const Json* extension = variantsExtension(root.at("meshes").at(static_cast<std::size_t>(mesh)).at("primitives").at(primitive));
  if (!extension) return {};
  const std::string where = fmt::format("meshes[{}].primitives[{}].extensions.KHR_materials_variants.mappings", mesh, primitive);
  if (!extension->is_object() || !extension->contains("mappings") || !(*extension)["mappings"].is_array()) {
    p.add(where, "is missing or not an array");
    return {};
  }
  std::vector<std::string> out(variantCount);
  std::size_t m = 0;
  for (const Json& mapping : (*extension)["mappings"]) {
    const std::string at = fmt::format("{}[{}]", where, m++);
    if (!mapping.is_object() || !mapping.contains("material") || !mapping.contains("variants") || !mapping["variants"].is_array()) {
      p.add(at, "needs \"material\" and a \"variants\" array");
      continue;
    }
    const auto material = indexIn(mapping["material"], materials.size(), at + ".material", "material", p);
    std::size_t k = 0;
    for (const Json& variant : mapping["variants"]) {
      const auto v = indexIn(variant, variantCount, fmt::format("{}.variants[{}]", at, k++), "variant", p);
      if (!v || !material) continue;
      if (!out[*v].empty()) p.add(fmt::format("{}.variants[{}]", at, k - 1), fmt::format("maps variant {} a second time", *v));
      else out[*v] = materials[*material];
    }
  }
  return out;
}

Json variantsJson(const std::vector<std::string>& names) {
  Json variants = Json::array();
  for (const std::string& name : names) variants.push_back({{"name", name}});
  return {{"variants", variants}};
}

Json variantMappingsJson(const std::vector<std::string>& variantMaterials, const std::map<std::string, int>& materialIndex) {
  std::map<int, Json> variantsOf;  // by material index, in index order
  for (std::size_t v = 0; v < variantMaterials.size(); ++v) {
    const auto it = materialIndex.find(variantMaterials[v]);
    if (variantMaterials[v].empty() || it == materialIndex.end()) continue;
    variantsOf[it->second].push_back(v);
  }
  if (variantsOf.empty()) return nullptr;
  Json mappings = Json::array();
  for (const auto& [material, variants] : variantsOf) mappings.push_back({{"material", material}, {"variants", variants}});
  return {{"mappings", mappings}};
}

}  // namespace lightpack::gltf
