#include "ui/timings_table.hpp"

#include "lightpack/parallel.hpp"

#include <cstdio>

namespace lightpack::ui {

void printTimings(const PhaseTimes& phases, double wallMs) {
  std::printf("timings (ms; textures decoded on %d thread%s, LIGHTPACK_THREADS sets it):\n", workerCount(),
              workerCount() == 1 ? "" : "s");
  for (const PhaseTime& p : phases.phases()) std::printf("  %-32s %9.1f\n", p.phase.c_str(), p.ms);
  std::printf("  %-32s %9.1f  (the command: %.1f)\n", "sum", phases.total(), wallMs);
}

}  // namespace lightpack::ui
