#include "lightpack/light_manager.hpp"

#include "lightpack/error.hpp"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace lightpack {

LightManager::LightManager(int capacity, LightFalloff falloff)
    : capacity_(capacity), table_(falloff, std::max(capacity, 0)) {
  if (capacity < 1) throw Error(fmt::format("LightManager capacity {} must be at least 1", capacity));
}

int LightManager::checkedSlotIndex(int index, const char* call) const {
  if (index < 0 || index >= capacity()) {
    throw Error(fmt::format("LightManager::{}: light {} is outside the capacity of {} lights (0..{})",
                            call, index, capacity(), capacity() - 1));
  }
  return index;
}

void LightManager::claimForSlotApi(int index, const char* call) {
  if (falloff() != LightFalloff::ConstantLinearQuadratic) {
    throw Error(fmt::format("LightManager::{}: the slot API packs the constant-linear-quadratic falloff, and this "
                            "LightManager uses the glTF falloff; add lights with add(Light)", call));
  }
  checkedSlotIndex(index, call);
  if (table_.isRecord(index)) return;
  if (table_.isTaken(index)) {
    throw Error(fmt::format("LightManager::{}: light {} is owned by a LightHandle; "
                            "change it with update(handle, light)", call, index));
  }
  table_.claimRecord(index);
}

// --- The lecture's slot API: each call writes packed fields of one slot ------------------------

void LightManager::setPosition(int index, glm::vec3 location, bool positional) {
  claimForSlotApi(index, "setPosition");
  table_.writeRecord(index, LightArray::Positions, glm::vec4(location, positional ? 1.0f : 0.0f));
}

void LightManager::setColor(int index, glm::vec3 color) {
  claimForSlotApi(index, "setColor");
  const float cosInner = table_.packed(index).color.w;
  table_.writeRecord(index, LightArray::Colors, glm::vec4(color, cosInner));
}

void LightManager::setSpotlight(int index, glm::vec3 axis, float outerDegrees, float innerDegrees) {
  checkedSlotIndex(index, "setSpotlight");
  // Reuse the light validator so the slot API and add() enforce the same rules.
  Light probe = Light::spot({0, 0, 0}, axis).withOuterAngle(outerDegrees).withInnerAngle(innerDegrees);
  const PackedLight packed = pack(probe, index);
  claimForSlotApi(index, "setSpotlight");
  table_.writeRecord(index, LightArray::SpotDirections, packed.spotDirection);
  table_.writeRecord(index, LightArray::Colors, glm::vec4(glm::vec3(table_.packed(index).color), packed.color.w));
}

void LightManager::clearSpotlight(int index) {
  claimForSlotApi(index, "clearSpotlight");
  table_.writeRecord(index, LightArray::SpotDirections, kDarkLight.spotDirection);
  table_.writeRecord(index, LightArray::Colors, glm::vec4(glm::vec3(table_.packed(index).color), kOmniCosInner));
}

void LightManager::setAttenuation(int index, const Attenuation& attenuation, std::optional<float> range) {
  checkedSlotIndex(index, "setAttenuation");
  Light probe = Light::point({0, 0, 0});
  probe.attenuation = attenuation;
  probe.range = range;
  const PackedLight packed = pack(probe, index);
  claimForSlotApi(index, "setAttenuation");
  table_.writeRecord(index, LightArray::Attenuations, packed.attenuation);
}

void LightManager::clearSlot(int index) {
  checkedSlotIndex(index, "clearSlot");
  if (table_.isTaken(index) && !table_.isRecord(index)) {
    throw Error(fmt::format("LightManager::clearSlot: light {} is owned by a LightHandle; "
                            "use remove(handle)", index));
  }
  if (table_.isRecord(index)) table_.freeRecord(index);
}

// --- Lights with handles -------------------------------------------------------------------------

LightHandle LightManager::add(const Light& light) {
  if (table_.size() >= capacity()) {
    throw Error(fmt::format(
        "LightManager is full: its capacity is {} lights (the shader's MAX_LIGHTS). Make a "
        "LightManager with a larger capacity, within the uniform budget, or keep the lights in texel "
        "tables: a gl::ClusteredLights (#include \"lightpack/clustered_lights.glsl\"), which takes thousands",
        capacity()));
  }
  return table_.add(light);
}

void LightManager::update(LightHandle handle, const Light& light) {
  if (!contains(handle)) throwStaleHandle("LightManager", "update", handle, "this LightManager");
  table_.update(handle, light);
}

void LightManager::remove(LightHandle handle) {
  if (!contains(handle)) throwStaleHandle("LightManager", "remove", handle, "this LightManager");
  table_.remove(handle);
}

const Light& LightManager::get(LightHandle handle) const {
  if (!contains(handle)) throwStaleHandle("LightManager", "get", handle, "this LightManager");
  return table_.get(handle);
}

// --- Packed data and change tracking -------------------------------------------------------------

PackedLight LightManager::packed(int index) const { return table_.packed(checkedSlotIndex(index, "packed")); }

std::optional<DirtyRange> LightManager::dirty(LightArray which) const {
  if (!uploadedOnce_) return DirtyRange{0, capacity()};  // the first upload writes every slot
  std::optional<DirtyRange> range;
  for (int slot = 0; slot < capacity(); ++slot) {
    if (table_.versionOf(slot, which) > uploadedVersion_) markDirty(range, slot, 1);
  }
  return range;
}

bool LightManager::anyDirty() const {
  if (countDirty()) return true;
  return std::any_of(std::begin(kLightArrayFields), std::end(kLightArrayFields),
                     [&](const LightArrayField& f) { return dirty(f.which).has_value(); });
}

void LightManager::markUploaded() {
  uploadedOnce_ = true;
  uploadedVersion_ = table_.version();
  uploadedCount_ = lightCount();
}

}  // namespace lightpack
