#include "lightpack/light_manager.hpp"

#include "lightpack/error.hpp"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace lightpack {

namespace {

std::size_t at(LightArray which) { return static_cast<std::size_t>(which); }

glm::vec4 field(const PackedLight& p, LightArray which) {
  switch (which) {
    case LightArray::Positions: return p.position;
    case LightArray::Colors: return p.color;
    case LightArray::SpotDirections: return p.spotDirection;
    case LightArray::Attenuations: return p.attenuation;
  }
  return {};
}

constexpr LightArray kAllArrays[] = {LightArray::Positions, LightArray::Colors,
                                     LightArray::SpotDirections, LightArray::Attenuations};

}  // namespace

LightManager::LightManager(int capacity, LightFalloff falloff) : falloff_(falloff) {
  if (capacity < 1) throw Error(fmt::format("LightManager capacity {} must be at least 1", capacity));
  const auto n = static_cast<std::size_t>(capacity);
  slots_.resize(n);
  for (LightArray which : kAllArrays) {
    arrays_[at(which)].assign(n, field(kDarkLight, which));
    dirty_[at(which)] = DirtyRange{0, capacity};  // the first upload writes every slot
  }
}

int LightManager::lightCount() const {
  for (int i = capacity(); i > 0; --i) {
    if (slots_[static_cast<std::size_t>(i - 1)].owner != Owner::Free) return i;
  }
  return 0;
}

int LightManager::occupiedCount() const {
  return static_cast<int>(std::count_if(slots_.begin(), slots_.end(),
                                        [](const Slot& s) { return s.owner != Owner::Free; }));
}

int LightManager::checkedSlotIndex(int index, const char* call) const {
  if (index < 0 || index >= capacity()) {
    throw Error(fmt::format("LightManager::{}: light {} is outside the capacity of {} lights (0..{})",
                            call, index, capacity(), capacity() - 1));
  }
  return index;
}

void LightManager::claimForSlotApi(int index, const char* call) {
  if (falloff_ != LightFalloff::Lecture) {
    throw Error(fmt::format("LightManager::{}: the slot API packs the lecture's falloff, and this LightManager "
                            "uses the glTF falloff; add lights with add(Light)", call));
  }
  Slot& slot = slots_[static_cast<std::size_t>(checkedSlotIndex(index, call))];
  if (slot.owner == Owner::Handle) {
    throw Error(fmt::format("LightManager::{}: light {} is owned by a LightHandle; "
                            "change it with update(handle, light)", call, index));
  }
  if (slot.owner == Owner::Free) {
    const int before = lightCount();
    slot.owner = Owner::SlotApi;
    noteCountChange(before);
  }
}

void LightManager::write(int index, LightArray which, glm::vec4 value) {
  glm::vec4& stored = arrays_[at(which)][static_cast<std::size_t>(index)];
  if (stored == value) return;
  stored = value;
  markDirty(dirty_[at(which)], index, 1);
}

void LightManager::writePacked(int index, const PackedLight& value) {
  for (LightArray which : kAllArrays) write(index, which, field(value, which));
}

void LightManager::noteCountChange(int before) {
  if (lightCount() != before) countDirty_ = true;
}

void LightManager::setPosition(int index, glm::vec3 location, bool positional) {
  claimForSlotApi(index, "setPosition");
  write(index, LightArray::Positions, glm::vec4(location, positional ? 1.0f : 0.0f));
}

void LightManager::setColor(int index, glm::vec3 color) {
  claimForSlotApi(index, "setColor");
  const float cosInner = arrays_[at(LightArray::Colors)][static_cast<std::size_t>(index)].w;
  write(index, LightArray::Colors, glm::vec4(color, cosInner));
}

void LightManager::setSpotlight(int index, glm::vec3 axis, float outerDegrees, float innerDegrees) {
  checkedSlotIndex(index, "setSpotlight");
  // Reuse the light validator so the slot API and add() enforce the same rules.
  Light probe = Light::spot({0, 0, 0}, axis).withOuterAngle(outerDegrees).withInnerAngle(innerDegrees);
  const PackedLight packed = pack(probe, index);
  claimForSlotApi(index, "setSpotlight");
  const auto i = static_cast<std::size_t>(index);
  write(index, LightArray::SpotDirections, packed.spotDirection);
  write(index, LightArray::Colors, glm::vec4(glm::vec3(arrays_[at(LightArray::Colors)][i]), packed.color.w));
}

void LightManager::clearSpotlight(int index) {
  claimForSlotApi(index, "clearSpotlight");
  const auto i = static_cast<std::size_t>(index);
  write(index, LightArray::SpotDirections, kDarkLight.spotDirection);
  write(index, LightArray::Colors, glm::vec4(glm::vec3(arrays_[at(LightArray::Colors)][i]), kOmniCosInner));
}

void LightManager::setAttenuation(int index, const Attenuation& attenuation, std::optional<float> range) {
  checkedSlotIndex(index, "setAttenuation");
  Light probe = Light::point({0, 0, 0});
  probe.attenuation = attenuation;
  probe.range = range;
  const PackedLight packed = pack(probe, index);
  claimForSlotApi(index, "setAttenuation");
  write(index, LightArray::Attenuations, packed.attenuation);
}

void LightManager::clearSlot(int index) {
  Slot& slot = slots_[static_cast<std::size_t>(checkedSlotIndex(index, "clearSlot"))];
  if (slot.owner == Owner::Handle) {
    throw Error(fmt::format("LightManager::clearSlot: light {} is owned by a LightHandle; "
                            "use remove(handle)", index));
  }
  const int before = lightCount();
  slot.owner = Owner::Free;
  writePacked(index, kDarkLight);
  noteCountChange(before);
}

LightHandle LightManager::add(const Light& light) {
  const auto free = std::find_if(slots_.begin(), slots_.end(),
                                 [](const Slot& s) { return s.owner == Owner::Free; });
  if (free == slots_.end()) {
    throw Error(fmt::format(
        "LightManager is full: its capacity is {} lights (the shader's MAX_LIGHTS). Make a "
        "LightManager with a larger capacity, within the uniform budget, or keep the lights in a "
        "gl::ClusteredLights (#include \"lightpack/clustered_lights.glsl\"), which takes thousands",
        capacity()));
  }
  const int index = static_cast<int>(free - slots_.begin());
  const PackedLight packed = pack(light, index, falloff_);  // validates before anything changes
  const int before = lightCount();
  free->owner = Owner::Handle;
  free->light = light;
  ++free->generation;
  writePacked(index, packed);
  noteCountChange(before);
  return LightHandle{static_cast<std::uint32_t>(index), free->generation};
}

void throwStaleHandle(const char* owner, const char* call, LightHandle handle, const char* source) {
  throw Error(fmt::format("{}::{}: stale handle (slot {}, generation {}): its light was removed or it never came "
                          "from {}", owner, call, handle.slot, handle.generation, source));
}

int LightManager::requireHandle(LightHandle handle, const char* call) const {
  if (!contains(handle)) {
    throwStaleHandle("LightManager", call, handle, "this LightManager");
  }
  return static_cast<int>(handle.slot);
}

bool LightManager::contains(LightHandle handle) const {
  if (handle.slot >= slots_.size() || handle.generation == 0) return false;
  const Slot& slot = slots_[handle.slot];
  return slot.owner == Owner::Handle && slot.generation == handle.generation;
}

void LightManager::update(LightHandle handle, const Light& light) {
  const int index = requireHandle(handle, "update");
  const PackedLight packed = pack(light, index, falloff_);
  slots_[handle.slot].light = light;
  writePacked(index, packed);
}

void LightManager::remove(LightHandle handle) {
  const int index = requireHandle(handle, "remove");
  const int before = lightCount();
  slots_[handle.slot].owner = Owner::Free;
  slots_[handle.slot].light = Light{};
  writePacked(index, kDarkLight);
  noteCountChange(before);
}

const Light& LightManager::get(LightHandle handle) const {
  return slots_[static_cast<std::size_t>(requireHandle(handle, "get"))].light;
}

std::span<const glm::vec4> LightManager::array(LightArray which) const { return arrays_[at(which)]; }

PackedLight LightManager::packed(int index) const {
  const auto i = static_cast<std::size_t>(checkedSlotIndex(index, "packed"));
  return PackedLight{arrays_[at(LightArray::Positions)][i], arrays_[at(LightArray::Colors)][i],
                     arrays_[at(LightArray::SpotDirections)][i], arrays_[at(LightArray::Attenuations)][i]};
}

std::optional<DirtyRange> LightManager::dirty(LightArray which) const { return dirty_[at(which)]; }

bool LightManager::anyDirty() const {
  return countDirty_ || std::any_of(std::begin(dirty_), std::end(dirty_),
                                    [](const std::optional<DirtyRange>& d) { return d.has_value(); });
}

void LightManager::markUploaded() {
  for (auto& d : dirty_) d.reset();
  countDirty_ = false;
}

}  // namespace lightpack
