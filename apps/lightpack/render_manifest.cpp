#include "render_manifest.hpp"

#include "cli.hpp"

#include "lightpack/error.hpp"
#include "lightpack/file_io.hpp"
#include "lightpack/scene_io.hpp"
#include "lightpack/image_io.hpp"
#include "lightpack/scene.hpp"
#include "lightpack/spelling.hpp"
#include "lightpack/tone_mapping.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

namespace lightpack::cli {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// The most a manifest may hold: a million lines of a few hundred bytes.
constexpr std::uintmax_t kMaxManifestBytes = 256u << 20;

const std::vector<std::string> kKeys = {"scene", "output", "camera", "turntable", "size", "exposure", "toneMap", "environment", "variant"};

std::string text(const json& line, const char* key) {
  if (!line[key].is_string()) throw Error(fmt::format("\"{}\" must be a string", key));
  return line[key].get<std::string>();
}

// A path of the manifest, relative to its folder.
std::string fromManifest(const fs::path& folder, const std::string& path) {
  return fs::path(path).is_absolute() || folder.empty() ? path : (folder / path).string();
}

// A whole number in [low, high] (not a float, not beyond an int), for `what`.
int wholeIn(const json& value, int low, int high, const std::string& what) {
  if (!value.is_number_integer() || value.get<long long>() < low || value.get<long long>() > high) {
    throw Error(fmt::format("{} must be a whole number from {} to {}", what, low, high));
  }
  return value.get<int>();
}

void readViews(const json& line, BatchJob& job) {
  if (line.contains("camera")) {
    const json& camera = line["camera"];
    if (camera.is_string() && camera != "all") job.views.camera = camera.get<std::string>();
    else if (camera.is_number()) job.views.camera = std::to_string(wholeIn(camera, 0, 1 << 20, "\"camera\" (an index)"));
    else throw Error("\"camera\" must be a camera's index or name (one render a line: not \"all\")");
  }
  if (line.contains("turntable")) {
    const json& t = line["turntable"];
    if (!t.is_array() || t.size() != 2) throw Error("\"turntable\" must be [K, N]: view K (0 to N-1) of N (2 to 3600)");
    job.views.turntable = wholeIn(t[1], 2, 3600, "\"turntable\"'s N");
    job.views.step = wholeIn(t[0], 0, job.views.turntable - 1, "\"turntable\"'s K");
  }
}

// The show options a line sets, each checked as the command line checks its option.
void readOptions(const json& line, const fs::path& folder, BatchJob& job) {
  if (line.contains("size")) {
    job.size = text(line, "size");
    try {
      parseSize(*job.size);  // the rule --size has
    } catch (const UsageError&) {
      throw Error(fmt::format("\"size\" \"{}\" must be WxH, 1 to {} on a side (\"320x240\")", *job.size, kMaxImageSide));
    }
  }
  if (line.contains("exposure")) {
    if (!line["exposure"].is_number()) throw Error("\"exposure\" must be a number (EV)");
    const float ev = line["exposure"].get<float>();
    if (const std::string problem = exposureProblem(ev); !problem.empty()) throw Error("\"exposure\" " + problem);
    job.exposure = ev;
  }
  if (line.contains("toneMap")) {
    job.toneMap = text(line, "toneMap");
    if (!toneMapperFor(*job.toneMap)) throw Error(fmt::format("\"toneMap\" \"{}\" must be {}", *job.toneMap, quotedEnumNames<ToneMapper>()));
  }
  if (line.contains("environment")) {
    const std::string environment = text(line, "environment");
    const bool builtIn = environment == kNeutralEnvironment || environment == "none";
    job.environment = builtIn ? environment : fromManifest(folder, environment);
    std::error_code unreadable;
    if (!builtIn && !fs::is_regular_file(*job.environment, unreadable)) {
      throw Error(fmt::format("\"environment\" {}: no such file", *job.environment));
    }
  }
  if (line.contains("variant")) job.variant = text(line, "variant");
}

// One line's job; throws Error for its first problem.
BatchJob jobOf(const json& line, const fs::path& folder) {
  if (!line.is_object()) throw Error("each line must be a JSON object");
  for (const auto& item : line.items()) {
    if (std::find(kKeys.begin(), kKeys.end(), item.key()) != kKeys.end()) continue;
    const std::string near = closestName(item.key(), kKeys);
    throw Error(fmt::format("unknown key \"{}\"{}", item.key(), near.empty() ? "" : " (did you mean \"" + near + "\"?)"));
  }
  for (const char* key : {"scene", "output"}) {
    if (!line.contains(key)) throw Error(fmt::format("\"{}\" is missing", key));
  }
  BatchJob job;
  job.scene = fromManifest(folder, text(line, "scene"));
  job.output = fromManifest(folder, text(line, "output"));
  imageFormatFor(job.output);  // an extension lightpack does not write is the line's problem
  readViews(line, job);
  readOptions(line, folder, job);
  return job;
}

// Where a line's picture goes: its {view} is the turntable's K.
std::string placeOfLine(const BatchJob& job) {
  View view;
  view.index = job.views.step.value_or(0);
  view.cameraName = "{camera}";
  return placeOf(withView(job.output, view));
}

}  // namespace

std::vector<BatchJob> readManifest(const std::string& path) {
  std::istringstream lines(readFileCapped({path, kMaxManifestBytes, "manifest"}));
  const fs::path folder = fs::path(path).parent_path();
  std::vector<BatchJob> jobs;
  std::vector<std::string> problems;
  std::set<std::string> outputs;
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = fmt::format("{}:{}", path, number);
    try {
      const json parsed = json::parse(line);
      BatchJob job = jobOf(parsed, folder);
      job.where = where;
      if (!outputs.insert(placeOfLine(job)).second) throw Error(fmt::format("\"output\" {} is written by an earlier line too", job.output));
      jobs.push_back(std::move(job));
    } catch (const json::parse_error& e) {
      problems.push_back(fmt::format("{}: not a JSON object (a syntax error at column {})", where, e.byte));
    } catch (const Error& e) {
      problems.push_back(fmt::format("{}: {}", where, e.what()));
    }
  }
  if (!problems.empty()) throw SceneError(problems);
  if (jobs.empty()) throw Error(path + ": the manifest has no lines");
  return jobs;
}

}  // namespace lightpack::cli
