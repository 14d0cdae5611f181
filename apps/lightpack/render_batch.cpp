#include "render_batch.hpp"

#include "cli.hpp"

#include "lightpack/gl/context.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <new>
#include <set>
#include <sstream>
#include <system_error>

#include <unistd.h>

namespace lightpack::cli {

namespace {

bool onTerminal() { return isatty(fileno(stderr)) != 0; }

// "[12/100] 2.3 images/s, 38 s left" on the terminal's last line (cleared before the next job
// prints anything); the rate counts the images drawn, not those left out, and the time left
// assumes one image a job.
void showProgress(std::size_t done, std::size_t total, std::size_t drawn, double seconds) {
  if (!onTerminal()) return;
  const double rate = seconds > 0 ? static_cast<double>(drawn) / seconds : 0;
  const double left = rate > 0 ? static_cast<double>(total - done) / rate : 0;
  std::fprintf(stderr, "\r\033[K[%zu/%zu] %.1f images/s, %.0f s left%s", done, total, rate, left, done == total ? "\n" : "");
}
void clearProgress() {
  if (onTerminal()) std::fprintf(stderr, "\r\033[K");
}

}  // namespace

std::vector<BatchJob> batchJobs(const std::vector<std::string>& scenes, const std::string& pattern) {
  const bool patterned = pattern.find("{name}") != std::string::npos || pattern.find("{index}") != std::string::npos;
  if (scenes.size() > 1 && !patterned) {
    throw UsageError(fmt::format("-o {}: with {} scenes the output needs {{name}} or {{index}} (-o 'out/{{name}}.png')",
                                 pattern, scenes.size()));
  }
  std::vector<BatchJob> jobs;
  std::set<std::string> outputs;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const std::string name = std::filesystem::path(scenes[i]).stem().string();
    BatchJob job;
    job.scene = scenes[i];
    job.output = replacedAll(replacedAll(pattern, "{name}", name), "{index}", std::to_string(i));
    if (!outputs.insert(job.output).second) {
      throw UsageError(fmt::format("-o {}: {} and an earlier scene would both write {} (use {{index}})", pattern,
                                   scenes[i], job.output));
    }
    jobs.push_back(std::move(job));
  }
  return jobs;
}

std::vector<BatchJob> shardOf(const std::vector<BatchJob>& jobs, const std::string& shard) {
  unsigned long index = 0, count = 0;
  char slash = 0, rest = 0;
  std::istringstream in(shard);
  if (!(in >> index >> slash >> count) || slash != '/' || (in >> rest) || shard.find('-') != std::string::npos || count == 0 ||
      index >= count) {
    throw UsageError(fmt::format("--shard {}: must be I/N with 0 <= I < N (the first of 4 shards is 0/4; "
                                 "a 1-based array index K is (K-1)/N)", shard));
  }
  std::vector<BatchJob> out;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (i % count == index) out.push_back(jobs[i]);  // no i += count: a huge N would wrap around
  }
  return out;
}

int runBatch(const std::vector<BatchJob>& jobs, bool skipExisting, const std::function<int(const BatchJob&)>& render) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  std::size_t failed = 0, skipped = 0, images = 0;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    std::error_code unreadable;
    // A job of several views leaves out each view that exists (render does), not the whole job.
    if (skipExisting && !namesViews(jobs[i].output) && std::filesystem::exists(jobs[i].output, unreadable)) {
      ++skipped;
    } else {
      clearProgress();
      try {
        const int written = render(jobs[i]);
        images += static_cast<std::size_t>(written);
        skipped += written == 0 ? 1 : 0;  // every view it has was there already
      } catch (const gl::ContextError&) {
        throw;  // no OpenGL: no scene can be drawn
      } catch (const Error& e) {  // this scene's problem (a --variant it lacks, say): said, and the batch goes on
        if (!jobs[i].where.empty()) printError("render", jobs[i].where + ": this line failed:");  // its manifest line
        printBadInput("render", e);
        ++failed;
      } catch (const std::bad_alloc&) {
        printError("render", jobs[i].scene + ": out of memory");
        ++failed;
      }
    }
    showProgress(i + 1, jobs.size(), images, elapsed());
  }
  const std::size_t rendered = jobs.size() - failed - skipped;
  std::printf("rendered %zu of %zu scenes%s in %.1f s (%.2f images/s)%s%s\n", rendered, jobs.size(),
              images != rendered ? fmt::format(" ({} images)", images).c_str() : "", elapsed(),
              static_cast<double>(images) / std::max(elapsed(), 1e-9),
              failed ? fmt::format("; {} failed", failed).c_str() : "",
              skipped ? fmt::format("; {} left out (their output exists)", skipped).c_str() : "");
  return failed ? kBadInput : kSuccess;
}

}  // namespace lightpack::cli
