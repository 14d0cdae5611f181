// The table `--timings` prints: each phase of a load and first frame, in milliseconds.
#pragma once

#include "lightpack/timings.hpp"

namespace lightpack::ui {

/// Prints each phase of `phases` and their sum beside `wallMs`, the whole command's time (what
/// no phase covers: starting, checks, messages).
void printTimings(const PhaseTimes& phases, double wallMs);

}  // namespace lightpack::ui
