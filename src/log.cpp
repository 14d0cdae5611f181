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
    std::fprintf(stderr, "lightpack: %s%s\n", level == LogLevel::Warning ? "warning: " : "", message.c_str());
  }
}

}  // namespace

LogSink setLogSink(LogSink sink) {
  std::lock_guard lock(sinkMutex);
  LogSink previous = std::move(currentSink);
  currentSink = std::move(sink);
  return previous;
}

void logInfo(const std::string& message) { emit(LogLevel::Info, message); }
void logWarning(const std::string& message) { emit(LogLevel::Warning, message); }

}  // namespace lightpack
