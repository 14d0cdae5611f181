#include "lightpack/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <exception>
#include <thread>
#include <vector>

namespace lightpack {

int workerCount() {
#ifdef __EMSCRIPTEN__
  return 1;  // the web build has no threads (no SharedArrayBuffer): it decodes one image after another
#endif
  if (const char* forced = std::getenv("LIGHTPACK_THREADS")) {
    char* end = nullptr;
    const long n = std::strtol(forced, &end, 10);
    if (end != forced && *end == '\0' && n >= 1) return static_cast<int>(std::min(n, 256L));
  }
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void parallelFor(std::size_t count, const std::function<void(std::size_t)>& work) {
  std::vector<std::exception_ptr> failures(count);
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        work(i);
      } catch (...) {
        failures[i] = std::current_exception();
      }
    }
  };
  const std::size_t threads = std::min<std::size_t>(count, static_cast<std::size_t>(workerCount()));
  std::vector<std::thread> pool;
  pool.reserve(threads);  // so that adding a thread cannot throw with others running
  for (std::size_t t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(worker);
    } catch (...) {  // no more threads to be had: the ones made do the work
      break;
    }
  }
  worker();  // this thread works too
  for (std::thread& thread : pool) thread.join();
  for (const std::exception_ptr& failure : failures) {
    if (failure) std::rethrow_exception(failure);
  }
}

}  // namespace lightpack
