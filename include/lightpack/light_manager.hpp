// LightManager: owns the packed light arrays of the classic layout (the lecture's LightManager)
// and knows which parts changed since they were last uploaded.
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
#include "lightpack/packing.hpp"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace lightpack {

/// A light owned by a LightManager. Compare, copy and store it freely; it never dangles:
/// a handle whose light was removed is reported as stale.
struct LightHandle {
  std::uint32_t slot = 0;
  std::uint32_t generation = 0;  ///< 0 is never issued: a default handle is always stale
  friend bool operator==(const LightHandle&, const LightHandle&) = default;
};

/// Throws the stale-handle Error: "<owner>::<call>: stale handle (slot 3, generation 2): its
/// light was removed or it never came from <source>" (LightManager and gl::ClusteredLights).
[[noreturn]] void throwStaleHandle(const char* owner, const char* call, LightHandle handle, const char* source);

/// The four uniform arrays of the classic layout, plus lightCount.
enum class LightArray { Positions, Colors, SpotDirections, Attenuations };
inline constexpr int kLightArrayCount = 4;

class LightManager {
 public:
  /// `capacity` is MAX_LIGHTS of the shader it feeds (default: the lecture's 8), ≥ 1. The
  /// lights are packed for `falloff`; the shader must be built for the same one
  /// (gl::lightDefines() says which).
  explicit LightManager(int capacity = kDefaultMaxLights, LightFalloff falloff = LightFalloff::Lecture);

  int capacity() const { return static_cast<int>(slots_.size()); }
  LightFalloff falloff() const { return falloff_; }
  /// 1 + the highest occupied slot: the shader's lightCount.
  int lightCount() const;
  /// How many slots are occupied (by handles or by the slot API).
  int occupiedCount() const;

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
  bool contains(LightHandle handle) const;
  const Light& get(LightHandle handle) const;

  // --- Packed data and change tracking ----------------------------------------------------
  /// capacity() elements each; upload the first lightCount().
  std::span<const glm::vec4> array(LightArray which) const;
  PackedLight packed(int index) const;
  /// The changed slots of one array since markUploaded(); nullopt when nothing changed.
  std::optional<DirtyRange> dirty(LightArray which) const;
  /// True when lightCount() changed since markUploaded().
  bool countDirty() const { return countDirty_; }
  bool anyDirty() const;
  void markUploaded();

 private:
  enum class Owner : std::uint8_t { Free, SlotApi, Handle };
  struct Slot {
    Owner owner = Owner::Free;
    std::uint32_t generation = 0;
    Light light{};  // meaningful when owner == Handle
  };

  int checkedSlotIndex(int index, const char* call) const;
  int requireHandle(LightHandle handle, const char* call) const;
  void claimForSlotApi(int index, const char* call);
  void write(int index, LightArray which, glm::vec4 value);
  void writePacked(int index, const PackedLight& value);
  void noteCountChange(int before);

  LightFalloff falloff_ = LightFalloff::Lecture;
  std::vector<Slot> slots_;
  std::vector<glm::vec4> arrays_[kLightArrayCount];
  std::optional<DirtyRange> dirty_[kLightArrayCount];
  bool countDirty_ = true;
};

}  // namespace lightpack
