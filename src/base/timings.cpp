#include "lightpack/timings.hpp"

#include <algorithm>

namespace lightpack {

void PhaseTimes::add(const std::string& phase, double ms) {
  const auto it = std::find_if(phases_.begin(), phases_.end(), [&](const PhaseTime& p) { return p.phase == phase; });
  if (it != phases_.end()) it->ms += ms;
  else phases_.push_back({phase, ms});
}

double PhaseTimes::of(const std::string& phase) const {
  const auto it = std::find_if(phases_.begin(), phases_.end(), [&](const PhaseTime& p) { return p.phase == phase; });
  return it == phases_.end() ? 0 : it->ms;
}

double PhaseTimes::total() const {
  double sum = 0;
  for (const PhaseTime& p : phases_) sum += p.ms;
  return sum;
}

}  // namespace lightpack
