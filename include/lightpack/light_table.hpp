// LightTable: where lights live, once (docs/light-layouts.md#the-light-table). Every renderer and
// every GPU layout reads one table:
//
//   LightTable table(LightFalloff::Gltf);
//   LightHandle lamp = table.add(Light::point({0, 2, 0}).withRange(5));
//   gl::UniformArrayLights uniforms(8);   // the lecture's MAX_LIGHTS vec4 arrays, or
//   gl::TexelTableLights texels;          // thousands of lights in texel tables
//   table.update(lamp, moved);            // each layout uploads only what changed since *it* last looked
//
// A slot holds a Light (validated under the table's falloff when it is stored) and its packed
// record (packing.hpp), kept per field (LightArray) so that the uniform arrays upload as they
// are. Change tracking is a version counter: every change of a slot's packed fields stamps them
// with the table's next version, and a reader remembers the version it last uploaded, so any
// number of readers (one per program, pass or GL table) follow one table without copies.
//
// Two things a slot may be besides a light:
//  - free: it packs as kDarkLight (adds exactly nothing);
//  - excluded (`exclude`): the light is kept, but its packed record is kDarkLight, because another
//    loop draws it (the shadowed lights, shaders/lightpack/shadowed_lights.glsl); clustering
//    leaves it out.
// And one for the lecture's LightManager: a *record* slot, written field by field
// (claimRecord/writeRecord), which holds no Light. Only uniform arrays read those; the texel
// tables, which cull by a light's range, refuse a table that holds one.
#pragma once

#include "lightpack/light.hpp"
#include "lightpack/packing.hpp"
#include "lightpack/slot_pool.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace lightpack {

/// A light held by a LightTable (or a LightManager, or a gl::ClusteredLights).
using LightHandle = SlotHandle;

/// Throws the stale-handle Error: "<owner>::<call>: stale handle (slot 3, generation 2): its
/// light was removed or it never came from <source>".
[[noreturn]] void throwStaleHandle(const char* owner, const char* call, LightHandle handle, const char* source);

class LightTable {
 public:
  /// `slots` free slots to begin with (a LightManager's capacity); more are made as lights come.
  explicit LightTable(LightFalloff falloff = LightFalloff::ConstantLinearQuadratic, int slots = 0);
  // A copy (or a table moved or assigned into) is another table to the readers: it gets an id of
  // its own (FreshId), so that a reader never takes its versions for the ones it saw of the original.

  LightFalloff falloff() const { return falloff_; }
  /// Tells tables apart (a reader fed by two tables must not mix their versions); never 0.
  std::uint64_t id() const { return id_.value; }

  // --- Lights with handles -------------------------------------------------------------------
  /// Validates `light` (lightpack::Error: "light 3: …", naming the slot it would take) and stores
  /// it in the lowest free slot.
  LightHandle add(const Light& light);
  /// Replaces the light behind `handle` (validated first); only the fields that change get a new version.
  void update(LightHandle handle, const Light& light);
  void remove(LightHandle handle);
  bool contains(LightHandle handle) const { return pool_.contains(handle) && !record_[handle.slot]; }
  const Light& get(LightHandle handle) const;
  /// Replaces every light: light i goes to slot i, and every earlier handle goes stale. Each is
  /// validated (naming its index) before anything changes; a slot whose packed record stays the
  /// same keeps its version, and an excluded slot that still holds a light stays excluded.
  void assign(std::span<const Light> lights);

  // --- What the layouts read -------------------------------------------------------------------
  /// Lights held (record slots included).
  int size() const { return static_cast<int>(pool_.takenCount()); }
  /// 1 + the highest taken slot: the count a layout's loop covers.
  int slotCount() const { return static_cast<int>(pool_.end()); }
  /// Slots made so far (≥ slotCount()); the spans below have this many elements.
  int slots() const { return static_cast<int>(pool_.slots()); }
  /// Every slot's Light, in slot order; a free or record slot holds a black point light.
  std::span<const Light> lights() const { return lights_; }
  /// Every slot's field `which`: kDarkLight's where a slot is free or excluded.
  std::span<const glm::vec4> array(LightArray which) const { return packed_[index(which)]; }
  PackedLight packed(int slot) const;
  /// True when `slot` holds a light (or a record).
  bool isTaken(int slot) const { return pool_.taken(static_cast<std::uint32_t>(slot)); }
  bool isRecord(int slot) const { return slot >= 0 && slot < slots() && record_[static_cast<std::size_t>(slot)] != 0; }

  // --- Excluded slots (drawn by another loop) ----------------------------------------------------
  void exclude(int slot, bool excluded);
  bool excluded(int slot) const { return excluded_[static_cast<std::size_t>(slot)] != 0; }
  /// One byte per slot, 1 where it is excluded (ClusterAssigner's `leftOut`).
  std::span<const std::uint8_t> exclusions() const { return excluded_; }
  /// Makes every slot included again.
  void includeAll();

  // --- Change tracking -------------------------------------------------------------------------
  /// The version of the last change (0: nothing was ever stored).
  std::uint64_t version() const { return version_; }
  /// The version at which `slot`'s field `which` last changed.
  std::uint64_t versionOf(int slot, LightArray which) const { return fieldVersions_[index(which)][static_cast<std::size_t>(slot)]; }
  /// The version at which anything of `slot` last changed (its fields or its Light).
  std::uint64_t versionOf(int slot) const { return slotVersions_[static_cast<std::size_t>(slot)]; }

  // --- Record slots (the lecture's LightManager slot API) ------------------------------------------
  /// Takes the free `slot` as a record: its fields are kDarkLight's until written. Throws
  /// lightpack::Error when the slot is taken.
  void claimRecord(int slot);
  /// Writes one field of a record slot (lightpack::Error for a slot that is not one).
  void writeRecord(int slot, LightArray which, glm::vec4 value);
  /// Frees a record slot (lightpack::Error for a slot that is not one).
  void freeRecord(int slot);

 private:
  static std::size_t index(LightArray which) { return static_cast<std::size_t>(which); }
  void makeSlots(int slots);
  int requireHandle(LightHandle handle, const char* call) const;
  void store(int slot, const Light& light);
  void writePacked(int slot, const PackedLight& packed);
  void writeField(int slot, LightArray which, glm::vec4 value);
  void release(int slot);
  void requireRecord(int slot, const char* call) const;

  // An id no other table has, a copy included: copying or moving one makes a new one.
  struct FreshId {
    std::uint64_t value = next();
    FreshId() = default;
    FreshId(const FreshId&) : value(next()) {}
    FreshId& operator=(const FreshId&) {
      value = next();
      return *this;
    }
    static std::uint64_t next();
  };

  LightFalloff falloff_;
  FreshId id_;
  SlotPool pool_;
  std::vector<Light> lights_;
  std::vector<std::uint8_t> record_;
  std::vector<std::uint8_t> excluded_;
  std::array<std::vector<glm::vec4>, kLightArrayCount> packed_;
  std::array<std::vector<std::uint64_t>, kLightArrayCount> fieldVersions_;
  std::vector<std::uint64_t> slotVersions_;
  std::uint64_t version_ = 0;
};

}  // namespace lightpack
