// How long the phases of a piece of work took: loading a scene (read and parse, decode the
// textures, build the texture arrays), making a renderer, a first frame (lightpack render
// --timings, lightpack bench --load).
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace lightpack {

struct PhaseTime {
  std::string phase;
  double ms = 0;  ///< wall-clock milliseconds
};

/// Milliseconds by phase, in the order the phases first ran; a phase that runs again adds to
/// its entry.
class PhaseTimes {
 public:
  void add(const std::string& phase, double ms);
  const std::vector<PhaseTime>& phases() const { return phases_; }
  /// The entry of `phase`, 0 when it never ran.
  double of(const std::string& phase) const;
  double total() const;

 private:
  std::vector<PhaseTime> phases_;
};

/// Adds the wall-clock time from its construction to its end to `times` under `phase`; with no
/// `times` (nullptr) it measures nothing, so a caller passes its optional collector through.
class PhaseTimer {
 public:
  PhaseTimer(PhaseTimes* times, std::string phase) : times_(times), phase_(std::move(phase)) {}
  ~PhaseTimer() {
    if (times_) times_->add(phase_, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count());
  }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  PhaseTimes* times_;
  std::string phase_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace lightpack
