// Generational slots: the one implementation of handles in lightpack (sokol_gfx's pools, Filament's
// entity manager). A slot is an index into the owner's arrays; each time it is taken its
// generation grows, so a handle kept after its slot was freed (and perhaps taken again) is
// detected as stale instead of silently naming something else.
#pragma once

#include <cstdint>
#include <set>
#include <vector>

namespace lightpack {

/// A slot and the generation it was taken under. Compare, copy and store it freely; it never
/// dangles: a pool answers contains() = false once its slot was freed.
struct SlotHandle {
  std::uint32_t slot = 0;
  std::uint32_t generation = 0;  ///< 0 is never issued: a default handle is always stale
  friend bool operator==(const SlotHandle&, const SlotHandle&) = default;
};

/// Which slots are taken, under which generation. Taking gives the lowest free slot (so that a
/// loop over "1 + the highest taken slot" stays short); slots are never given back to memory.
class SlotPool {
 public:
  /// `slots` free slots to begin with (more are made as they are taken).
  explicit SlotPool(std::uint32_t slots = 0);

  /// Takes the lowest free slot (a new one when none is free).
  SlotHandle take();
  /// The slot take() would give.
  std::uint32_t nextFree() const { return free_.empty() ? slots() : *free_.begin(); }
  /// Takes `slot`, which must be free (making slots up to it).
  SlotHandle takeAt(std::uint32_t slot);
  /// Frees the slot of a handle contains() accepts; its generation stays, so the handle goes stale.
  void free(std::uint32_t slot);
  /// Frees every slot: every handle issued so far goes stale.
  void freeAll();

  bool contains(SlotHandle handle) const;
  bool taken(std::uint32_t slot) const { return slot < generations_.size() && taken_[slot]; }
  /// The generation of `slot`'s current (or last) holder; 0 for a slot never taken.
  std::uint32_t generation(std::uint32_t slot) const { return slot < generations_.size() ? generations_[slot] : 0; }

  /// Slots made so far, taken or free.
  std::uint32_t slots() const { return static_cast<std::uint32_t>(generations_.size()); }
  /// Slots taken.
  std::uint32_t takenCount() const { return slots() - static_cast<std::uint32_t>(free_.size()); }
  /// 1 + the highest taken slot (0 when none is): what a loop over the slots must cover.
  std::uint32_t end() const;

 private:
  void grow(std::uint32_t slots);

  std::vector<std::uint32_t> generations_;
  std::vector<bool> taken_;
  std::set<std::uint32_t> free_;  // the free slots, lowest first
};

}  // namespace lightpack
