// LightManager: the lecture's LightManager, which owns the packed light arrays of the
// uniform-array layout and knows which parts changed since they were last uploaded. It is a thin
// adapter over a LightTable of `capacity` slots (light_table.hpp): the table stores and versions
// the lights; the manager adds the lecture's fixed capacity, its slot API and dirty ranges.
//
// Two ways to fill it:
//  - the lecture's slot API, which writes packed values of slot `index` directly
//    (setPosition, setColor, setSpotlight, setAttenuation);
//  - add(Light) / update / remove with typed handles (slot + generation), so that a handle kept
//    after its light was removed is detected instead of silently editing another light.
// A slot written through the slot API belongs to that API until clearSlot(); a slot that a
// handle owns rejects the slot API (use update()). The slot API packs the lecture's falloff only.
//
// The shader loops over lightCount() = 1 + the highest occupied slot; free slots below it hold
// kDarkLight, which adds exactly nothing.
#pragma once

#include "lightpack/dirty_range.hpp"
#include "lightpack/light.hpp"
#include "lightpack/light_table.hpp"
#include "lightpack/packing.hpp"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace lightpack {

class LightManager {
 public:
  /// `capacity` is MAX_LIGHTS of the shader it feeds (default: the lecture's 8), ≥ 1. The
  /// lights are packed for `falloff`; the shader must be built for the same one
  /// (gl::lightDefines() says which).
  explicit LightManager(int capacity = kDefaultMaxLights,
                        LightFalloff falloff = LightFalloff::ConstantLinearQuadratic);

  int capacity() const { return capacity_; }
  LightFalloff falloff() const { return table_.falloff(); }
  /// 1 + the highest occupied slot: the shader's lightCount.
  int lightCount() const { return table_.slotCount(); }
  /// How many slots are occupied (by handles or by the slot API).
  int occupiedCount() const { return table_.size(); }
  /// The table behind the manager (what gl::UniformArrayLights reads).
  const LightTable& table() const { return table_; }

  // --- The lecture's slot API -------------------------------------------------------------
  /// xyz = location (positional) or the direction *to* the light (directional); w = positional.
  void setPosition(int index, glm::vec3 location, bool positional);
  /// Linear RGB times intensity. Keeps the slot's cos(innerAngle) in w.
  void setColor(int index, glm::vec3 color);
  /// Spot axis (normalized here) and half-angles in degrees; innerDegrees == outerDegrees is a
  /// hard edge.
  void setSpotlight(int index, glm::vec3 axis, float outerDegrees, float innerDegrees);
  /// Makes the slot omnidirectional again (cosines -2 / -1).
  void clearSpotlight(int index);
  /// A0, A1, A2 and an optional range (the packer's fr is computed here).
  void setAttenuation(int index, const Attenuation& attenuation,
                      std::optional<float> range = std::nullopt);
  /// Frees a slot written through the slot API.
  void clearSlot(int index);

  // --- Lights with handles ----------------------------------------------------------------
  /// Validates and packs `light` into the lowest free slot. Throws lightpack::Error when the
  /// light is invalid or every slot is taken (naming the capacity and the clustered renderer).
  LightHandle add(const Light& light);
  /// Replaces the light behind `handle`; only the arrays whose values changed become dirty.
  void update(LightHandle handle, const Light& light);
  void remove(LightHandle handle);
  bool contains(LightHandle handle) const { return table_.contains(handle); }
  const Light& get(LightHandle handle) const;

  // --- Packed data and change tracking ----------------------------------------------------
  /// capacity() elements each; upload the first lightCount().
  std::span<const glm::vec4> array(LightArray which) const { return table_.array(which); }
  PackedLight packed(int index) const;
  /// The changed slots of one array since markUploaded() (the table's versions since then);
  /// nullopt when nothing changed. Before the first markUploaded(): every slot.
  std::optional<DirtyRange> dirty(LightArray which) const;
  /// True when lightCount() changed since markUploaded().
  bool countDirty() const { return !uploadedOnce_ || uploadedCount_ != lightCount(); }
  bool anyDirty() const;
  void markUploaded();

 private:
  int checkedSlotIndex(int index, const char* call) const;
  void claimForSlotApi(int index, const char* call);

  int capacity_;
  LightTable table_;
  bool uploadedOnce_ = false;
  std::uint64_t uploadedVersion_ = 0;
  int uploadedCount_ = 0;
};

}  // namespace lightpack
