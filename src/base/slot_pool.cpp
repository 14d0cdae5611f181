#include "lightpack/slot_pool.hpp"

#include <cassert>

namespace lightpack {

SlotPool::SlotPool(std::uint32_t slots) { grow(slots); }

void SlotPool::grow(std::uint32_t slots) {
  for (std::uint32_t s = this->slots(); s < slots; ++s) {
    generations_.push_back(0);
    taken_.push_back(false);
    free_.insert(free_.end(), s);
  }
}

SlotHandle SlotPool::take() { return takeAt(nextFree()); }

SlotHandle SlotPool::takeAt(std::uint32_t slot) {
  grow(slot + 1);
  assert(!taken_[slot] && "SlotPool::takeAt: the slot is taken");
  free_.erase(slot);
  taken_[slot] = true;
  return SlotHandle{slot, ++generations_[slot]};
}

void SlotPool::free(std::uint32_t slot) {
  assert(taken(slot) && "SlotPool::free: the slot is not taken");
  taken_[slot] = false;
  free_.insert(slot);
}

void SlotPool::freeAll() {
  for (std::uint32_t s = 0; s < slots(); ++s) {
    if (taken_[s]) free(s);
  }
}

bool SlotPool::contains(SlotHandle handle) const {
  return handle.generation != 0 && taken(handle.slot) && generations_[handle.slot] == handle.generation;
}

std::uint32_t SlotPool::end() const {
  for (std::uint32_t s = slots(); s > 0; --s) {
    if (taken_[s - 1]) return s;
  }
  return 0;
}

}  // namespace lightpack
