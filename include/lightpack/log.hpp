// Where lightpack's warnings go. Default: standard error, one line each. Tests and tools may
// install their own sink (to collect warnings or show them in a UI).
#pragma once

#include <functional>
#include <string>

namespace lightpack {

enum class LogLevel { Warning };

using LogSink = std::function<void(LogLevel, const std::string&)>;

/// Replaces the sink; returns the previous one. An empty sink restores the default.
LogSink setLogSink(LogSink sink);

void logWarning(const std::string& message);

}  // namespace lightpack
