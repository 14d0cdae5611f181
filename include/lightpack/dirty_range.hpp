// The deferred upload's bookkeeping, shared by LightManager (which slots of a light array
// changed) and gl::Program (which elements of a uniform changed): one contiguous range that
// grows to cover every change since the last upload.
#pragma once

#include <algorithm>
#include <optional>

namespace lightpack {

/// Elements [first, first + count) changed since the last upload.
struct DirtyRange {
  int first = 0;
  int count = 0;
  int end() const { return first + count; }
  friend bool operator==(const DirtyRange&, const DirtyRange&) = default;
};

/// Grows `range` (nullopt: nothing changed yet) to cover [first, first + count).
inline void markDirty(std::optional<DirtyRange>& range, int first, int count) {
  if (!range) {
    range = DirtyRange{first, count};
    return;
  }
  const int begin = std::min(range->first, first);
  range = DirtyRange{begin, std::max(range->end(), first + count) - begin};
}

}  // namespace lightpack
