#include "lightpack/log.hpp"

#include <cstdio>
#include <mutex>

namespace lightpack {
namespace {

std::mutex sinkMutex;
LogSink currentSink;

void emit(LogLevel level, const std::string& message) {
  std::lock_guard lock(sinkMutex);
  if (currentSink) {
    currentSink(level, message);
  } else {
    (void)level;  // warnings are the only level; sinks receive it so that more can follow
    std::fprintf(stderr, "lightpack: warning: %s\n", message.c_str());
  }
}

}  // namespace

LogSink setLogSink(LogSink sink) {
  std::lock_guard lock(sinkMutex);
  LogSink previous = std::move(currentSink);
  currentSink = std::move(sink);
  return previous;
}

void logWarning(const std::string& message) { emit(LogLevel::Warning, message); }

}  // namespace lightpack
