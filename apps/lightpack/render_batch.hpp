// lightpack render with several scenes: the outputs a pattern names, and a batch that goes on past
// a bad input (docs/command-line.md#batches).
#pragma once

#include "render_views.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace lightpack::cli {

/// One render of a batch: a scene file and the image (or, with {view} or {camera}, the images) it
/// goes to; a manifest line may set its views, size and show options (render_manifest.hpp).
struct BatchJob {
  std::string scene;
  std::string output;
  ViewRequest views;
  std::optional<std::string> size;
  std::optional<float> exposure;
  std::optional<std::string> toneMap, environment, variant;
  std::string where;  ///< "jobs.jsonl:3" for a manifest's line, "" otherwise
};

/// One job per scene. `pattern`'s {name} becomes the scene file's name without its extension,
/// {index} its place in the list (0, 1, ...). One scene takes a pattern without either as it is;
/// several need one, and two may not write the same file (usage errors).
std::vector<BatchJob> batchJobs(const std::vector<std::string>& scenes, const std::string& pattern);

/// Every N-th job from the I-th, for "--shard I/N" (0 ≤ I < N): shards of one list partition it.
/// A usage error for anything else.
std::vector<BatchJob> shardOf(const std::vector<BatchJob>& jobs, const std::string& shard);

/// Runs `render` for each job (it returns the images it wrote), leaving out those whose output exists when `skipExisting`. A job
/// that fails (bad input, an option its scene cannot take, out of memory) prints its error and
/// the batch goes on; no OpenGL stops it. A progress line on a terminal, a summary at the end. kSuccess when every job
/// rendered or was left out, else kBadInput.
int runBatch(const std::vector<BatchJob>& jobs, bool skipExisting, const std::function<int(const BatchJob&)>& render);

}  // namespace lightpack::cli
