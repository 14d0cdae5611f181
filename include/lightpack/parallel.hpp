// The one place lightpack runs work on several cores: decoding a scene's textures (the loading
// pipeline). Threads are made per call: a call's work (whole images) dwarfs starting them.
#pragma once

#include <cstddef>
#include <functional>

namespace lightpack {

/// The threads parallelFor uses: LIGHTPACK_THREADS when set to a count ≥ 1 (1: one after
/// another, for measuring), else the hardware's.
int workerCount();

/// Runs work(i) for every i in [0, count) on up to workerCount() threads and returns when all
/// are done. An exception thrown by work is rethrown here, the one of the lowest i, so that a
/// failure reads the same at any thread count; work for other i still runs.
void parallelFor(std::size_t count, const std::function<void(std::size_t)>& work);

}  // namespace lightpack
