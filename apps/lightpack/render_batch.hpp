// lightpack render with several scenes: the outputs a pattern names, and a batch that goes on past
// a bad input (docs/command-line.md#batches).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace lightpack::cli {

/// One render of a batch: a scene file and the image it goes to.
struct BatchJob {
  std::string scene;
  std::string output;
};

/// One job per scene. `pattern`'s {name} becomes the scene file's name without its extension,
/// {index} its place in the list (0, 1, ...). One scene takes a pattern without either as it is;
/// several need one, and two may not write the same file (usage errors).
std::vector<BatchJob> batchJobs(const std::vector<std::string>& scenes, const std::string& pattern);

/// Runs `render` for each job, leaving out those whose output exists when `skipExisting`. A job
/// that fails (bad input, an option its scene cannot take, out of memory) prints its error and
/// the batch goes on; no OpenGL stops it. A progress line on a terminal, a summary at the end. kSuccess when every job
/// rendered or was left out, else kBadInput.
int runBatch(const std::vector<BatchJob>& jobs, bool skipExisting, const std::function<void(const BatchJob&)>& render);

}  // namespace lightpack::cli
