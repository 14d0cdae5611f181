#include "lightpack/light_table.hpp"

#include "lightpack/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>

namespace lightpack {

namespace {

// What a free or record slot shows as its Light: black, so that it adds nothing and is never
// assigned to a cluster.
const Light kNoLight = Light::point({0, 0, 0}).withIntensity(0);

}  // namespace

void throwStaleHandle(const char* owner, const char* call, LightHandle handle, const char* source) {
  throw Error(fmt::format("{}::{}: stale handle (slot {}, generation {}): its light was removed or it never came "
                          "from {}", owner, call, handle.slot, handle.generation, source));
}

std::uint64_t LightTable::FreshId::next() {
  static std::atomic<std::uint64_t> last{0};
  return ++last;
}

LightTable::LightTable(LightFalloff falloff, int slots) : falloff_(falloff) { makeSlots(slots); }

void LightTable::makeSlots(int slots) {
  const auto n = static_cast<std::size_t>(slots);
  if (n <= lights_.size()) return;
  lights_.resize(n, kNoLight);
  record_.resize(n, 0);
  excluded_.resize(n, 0);
  slotVersions_.resize(n, 0);
  for (const LightArrayField& f : kLightArrayFields) {
    packed_[index(f.which)].resize(n, kDarkLight.*f.member);
    fieldVersions_[index(f.which)].resize(n, 0);
  }
}

void LightTable::writeField(int slot, LightArray which, glm::vec4 value) {
  const auto s = static_cast<std::size_t>(slot);
  glm::vec4& stored = packed_[index(which)][s];
  if (stored == value) return;
  stored = value;
  fieldVersions_[index(which)][s] = slotVersions_[s] = ++version_;
}

void LightTable::writePacked(int slot, const PackedLight& packed) {
  for (const LightArrayField& f : kLightArrayFields) writeField(slot, f.which, packed.*f.member);
}

// Stores an already validated light (its packed record: dark while the slot is excluded).
void LightTable::store(int slot, const Light& light) {
  const auto s = static_cast<std::size_t>(slot);
  if (!(lights_[s] == light)) {
    lights_[s] = light;
    slotVersions_[s] = ++version_;
  }
  writePacked(slot, excluded_[s] ? kDarkLight : pack(light, slot, falloff_));
}

LightHandle LightTable::add(const Light& light) {
  requireValid(light, static_cast<int>(pool_.nextFree()), falloff_);  // before anything changes
  const LightHandle handle = pool_.take();
  makeSlots(static_cast<int>(handle.slot) + 1);
  store(static_cast<int>(handle.slot), light);
  return handle;
}

int LightTable::requireHandle(LightHandle handle, const char* call) const {
  if (!contains(handle)) throwStaleHandle("LightTable", call, handle, "this LightTable");
  return static_cast<int>(handle.slot);
}

void LightTable::update(LightHandle handle, const Light& light) {
  const int slot = requireHandle(handle, "update");
  requireValid(light, slot, falloff_);
  store(slot, light);
}

void LightTable::release(int slot) {
  const auto s = static_cast<std::size_t>(slot);
  pool_.free(static_cast<std::uint32_t>(slot));
  record_[s] = 0;
  excluded_[s] = 0;
  if (!(lights_[s] == kNoLight)) {
    lights_[s] = kNoLight;
    slotVersions_[s] = ++version_;
  }
  writePacked(slot, kDarkLight);
}

void LightTable::remove(LightHandle handle) { release(requireHandle(handle, "remove")); }

const Light& LightTable::get(LightHandle handle) const {
  return lights_[static_cast<std::size_t>(requireHandle(handle, "get"))];
}

void LightTable::assign(std::span<const Light> lights) {
  for (std::size_t i = 0; i < lights.size(); ++i) requireValid(lights[i], static_cast<int>(i), falloff_);
  makeSlots(static_cast<int>(lights.size()));
  const auto slots = std::max<std::size_t>(pool_.slots(), lights.size());
  for (std::uint32_t s = 0; s < slots; ++s) {
    if (s >= lights.size()) {
      if (pool_.taken(s)) release(static_cast<int>(s));
      continue;
    }
    if (pool_.taken(s)) pool_.free(s);
    pool_.takeAt(s);  // a new generation: earlier handles go stale
    record_[s] = 0;
    store(static_cast<int>(s), lights[s]);
  }
}

PackedLight LightTable::packed(int slot) const {
  PackedLight out;
  for (const LightArrayField& f : kLightArrayFields) out.*f.member = packed_[index(f.which)][static_cast<std::size_t>(slot)];
  return out;
}

void LightTable::exclude(int slot, bool excluded) {
  const auto s = static_cast<std::size_t>(slot);
  if ((excluded_[s] != 0) == excluded || !pool_.taken(static_cast<std::uint32_t>(slot)) || record_[s]) return;
  excluded_[s] = excluded ? 1 : 0;
  slotVersions_[s] = ++version_;
  store(slot, lights_[s]);
}

void LightTable::includeAll() {
  for (int s = 0; s < slots(); ++s) exclude(s, false);
}

void LightTable::claimRecord(int slot) {
  if (slot < 0 || isTaken(slot)) throw Error(fmt::format("LightTable::claimRecord: slot {} is not free", slot));
  makeSlots(slot + 1);
  pool_.takeAt(static_cast<std::uint32_t>(slot));
  record_[static_cast<std::size_t>(slot)] = 1;
}

void LightTable::requireRecord(int slot, const char* call) const {
  if (slot < 0 || slot >= slots() || !isRecord(slot)) {
    throw Error(fmt::format("LightTable::{}: slot {} is not a record slot (claimRecord)", call, slot));
  }
}

void LightTable::writeRecord(int slot, LightArray which, glm::vec4 value) {
  requireRecord(slot, "writeRecord");
  writeField(slot, which, value);
}

void LightTable::freeRecord(int slot) {
  requireRecord(slot, "freeRecord");
  release(slot);
}

}  // namespace lightpack
