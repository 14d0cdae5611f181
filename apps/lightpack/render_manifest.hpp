// lightpack render --manifest FILE: a batch as JSON lines, one render a line
// (docs/command-line.md#manifests).
#pragma once

#include "render_batch.hpp"

#include <string>
#include <vector>

namespace lightpack::cli {

/// The manifest's jobs, one per non-empty line: {"scene": S, "output": O} and, optionally,
/// "camera" (an index or a name), "turntable" ([K, N]: view K of N), "size" ("WxH"), "exposure",
/// "toneMap", "environment", "variant". Paths are relative to the manifest's folder. Throws
/// lightpack::Error listing every problem, each as "FILE:LINE: ...", before anything renders.
std::vector<BatchJob> readManifest(const std::string& path);

}  // namespace lightpack::cli
