// lightpack bench: frame times over the grid scene (bench/grid_scene.hpp) for each
// renderer and light count. Frame time is the median of --frames frames after --warmup frames,
// each ended by glFinish; the lights move a little every frame so that assignment runs each time.
#include "bench_load.hpp"
#include "cli.hpp"
#include "ui/environment_light.hpp"
#include "ui/show_options.hpp"

#include "lightpack/error.hpp"
#include "lightpack/gl/context.hpp"
#include "lightpack/gl/light_uniforms.hpp"
#include "lightpack/gl/multisample.hpp"
#include "lightpack/gl/presenter.hpp"
#include "lightpack/gl/renderer.hpp"
#include "bench/grid_scene.hpp"
#include "lightpack/mesh.hpp"

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

namespace lightpack::cli {

namespace {

struct BenchArgs {
  std::string renderers = "forward,bruteforce,clustered";
  std::string lights = "8,64,256,1024,4096";
  std::string size = "1280x720";
  int frames = 10;
  int warmup = 2;
  bool json = false;
  int tileSize = ClusterConfig{}.tileSize;
  int slices = ClusterConfig{}.slices;
  int boundedSlices = ClusterConfig{}.boundedSlices;
  bool noDepthBounds = false;
  bool compare = false;
  std::string filament;
  std::string shading = toString(ShadingModel::BlinnPhong);
  std::string falloff = toString(LightFalloff::ConstantLinearQuadratic);
  std::string loop = "early-out";
  std::string texelLayout = "native";
  std::string shadows = "0";
  std::string samples = "1";
  std::string environment = "none";  // comma-separated: none, neutral or panorama files, alternating
  std::string clearcoat = "0";        // comma-separated clear coats of the grid's PBR material, alternating
  std::string prefilterFaces;         // comma-separated face sizes: time the prefilter alone
  std::string load;                   // a scene or glTF file: time its loading pipeline (bench_load.cpp)
  GridOptions grid() const {
    return {*enumNamed<ShadingModel>(shading), *enumNamed<LightFalloff>(falloff)};  // both checked by IsMember
  }
};

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream s(list);
  for (std::string item; std::getline(s, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

// One renderer at one light count: the timed frames and the light-count pairs after them.
struct RunResult {
  double msMedian = 0, msMin = 0, assignMedian = 0, depthPassMedian = 0, shadowPassMedian = 0, evaluated = 0, affecting = 0;
};

// The grid scene with its first `shadowed` lights turned into shadowed spot lights: 3 units above
// their place, pointing down, a 45° cone reaching the ground as far as the light did (docs/shadows.md).
Scene gridWithShadows(int lights, int shadowed, const BenchArgs& args) {
  Scene scene = makeGridScene(lights, args.grid());
  for (int i = 0; i < std::min(shadowed, lights); ++i) {
    Light& l = scene.lights[static_cast<std::size_t>(i)];
    Light spot = Light::spot(l.position + glm::vec3(0, 3, 0), {0, -1, 0}).withOuterAngle(45).withInnerAngle(35);
    spot.color = l.color;
    spot.intensity = l.intensity;
    spot.attenuation = l.attenuation;
    spot.range = l.range ? std::optional(*l.range + 3) : std::nullopt;
    spot.shadow = ShadowSettings{};
    l = spot;
  }
  return scene;
}

// An environment of --environment: its name and its maps (nullptr for none).
struct BenchEnvironment {
  std::string name;
  std::shared_ptr<const gl::EnvironmentMaps> maps;
};

// One configuration of a run: the loop, (clustered, brute force) where the light tables live,
// the samples per pixel (MSAA; above 1 a frame includes resolving them, tone-mapped, into one),
// the environment light and the clear coat of the grid's material (0: none, the program without
// KHR_materials_clearcoat's code).
struct Variant {
  gl::LightLoop loop;
  gl::TexelLayout tables;
  int samples = 1;
  const BenchEnvironment* environment = nullptr;
  float clearcoat = 0;
};

RunResult runOne(gl::RendererKind kind, Variant variant, int lights, int shadowed, glm::ivec2 size,
                 const BenchArgs& args, const SceneAssets& assets) {
  Scene original = gridWithShadows(lights, shadowed, args);
  for (auto& [name, material] : original.materials) material.material.clearcoat = variant.clearcoat;
  Scene scene = original;
  gl::RendererOptions options;
  options.clusters.tileSize = args.tileSize;
  options.clusters.slices = args.slices;
  options.clusters.boundedSlices = args.boundedSlices;
  options.clusters.depthBounds = !args.noDepthBounds;
  options.loop = variant.loop;
  options.texelLayout = variant.tables;
  options.finishShadowPasses = shadowed > 0;  // shadow ms: until the GPU has drawn the maps
  const auto renderer = gl::makeRenderer(kind, scene, assets, options);
  if (variant.environment->maps) renderer->setEnvironment(variant.environment->maps);
  gl::Framebuffer target(size);
  std::optional<gl::MultisampleTarget> samples;
  if (variant.samples > 1) samples.emplace(size, variant.samples);
  gl::ImagePresenter resolver;
  std::vector<double> frameMs, assignMs, depthPassMs, shadowPassMs;
  for (int frame = 0; frame < args.warmup + args.frames; ++frame) {
    animateGridLights(scene, original, frame);
    const auto start = std::chrono::steady_clock::now();
    renderer->setLights(scene.lights);
    if (samples) samples->bind(); else target.bind();
    renderer->draw(scene.camera, size);
    if (samples) {
      target.bind();
      resolver.resolveForDisplay(*samples, {0, 0, size.x, size.y}, 0, ToneMapper::None, /*linearOutput=*/true);
    }
    glFinish();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (frame >= args.warmup) {
      frameMs.push_back(ms);
      assignMs.push_back(renderer->stats().assignMs);
      depthPassMs.push_back(renderer->stats().depthPassMs);
      shadowPassMs.push_back(renderer->stats().shadowPassMs);
    }
  }
  RunResult r;
  target.bind();
  const Image pairs = renderer->renderLightCounts(scene.camera, size);
  for (std::size_t p = 0; p < pairs.rgba.size(); p += 4) r.evaluated += pairs.rgba[p], r.affecting += pairs.rgba[p + 1];
  r.msMedian = median(frameMs);
  r.msMin = *std::min_element(frameMs.begin(), frameMs.end());
  r.assignMedian = median(assignMs);
  r.depthPassMedian = median(depthPassMs);
  r.shadowPassMedian = median(shadowPassMs);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return r;
}

// Every layout × loop × sample count × environment × clear coat, in that nesting order.
std::vector<Variant> variantsOf(const std::vector<gl::TexelLayout>& layouts, const std::vector<gl::LightLoop>& loops,
                                const std::vector<int>& sampleCounts, const std::vector<BenchEnvironment>& environments,
                                const std::vector<float>& clearcoats) {
  std::vector<Variant> variants;
  for (const gl::TexelLayout layout : layouts) {
    for (const gl::LightLoop loop : loops) {
      for (const int samples : sampleCounts) {
        for (const BenchEnvironment& environment : environments) {
          for (const float coat : clearcoats) variants.push_back({loop, layout, samples, &environment, coat});
        }
      }
    }
  }
  return variants;
}

const char* loopName(gl::LightLoop loop) { return loop == gl::LightLoop::EarlyOut ? "early-out" : "branchless"; }
const char* layoutName(gl::TexelLayout layout) { return layout == gl::TexelLayout::Rows2D ? "rows2d" : "buffer"; }

void printRun(const char* renderer, Variant variant, int lights, int shadowed, glm::ivec2 size, const BenchArgs& args,
              const RunResult& r) {
  if (args.json) {
    std::printf("{\"renderer\": \"%s\", \"lights\": %d, \"shading\": \"%s\", \"falloff\": \"%s\", \"width\": %d, "
                "\"height\": %d, \"frames\": %d, \"ms_median\": %.3f, \"ms_min\": %.3f, \"assign_ms_median\": %.3f, "
                "\"depth_pass_ms_median\": %.3f, \"pairs_evaluated\": %.0f, \"pairs_affecting\": %.0f, \"ns_per_pair\": %.3f, "
                "\"loop\": \"%s\", \"texel_layout\": \"%s\", \"samples\": %d, \"environment\": \"%s\", \"clearcoat\": %g, \"shadows\": %d, "
                "\"shadow_pass_ms_median\": %.3f}\n", renderer,
                lights, args.shading.c_str(), args.falloff.c_str(), size.x, size.y, args.frames, r.msMedian, r.msMin,
                r.assignMedian, r.depthPassMedian, r.evaluated, r.affecting, r.evaluated > 0 ? r.msMedian * 1e6 / r.evaluated : 0.0,
                loopName(variant.loop), layoutName(variant.tables), variant.samples, variant.environment->name.c_str(),
                static_cast<double>(variant.clearcoat), shadowed, r.shadowPassMedian);
  } else {
    std::printf("| %s | %s | %s | %d | %s | %g | %d | %.1f | %.1f | %.2f | %.2f | %.0f | %.0f | %.2f | %.2f | %d | %.2f |\n", renderer,
                loopName(variant.loop), layoutName(variant.tables), variant.samples, variant.environment->name.c_str(),
                static_cast<double>(variant.clearcoat), lights, r.msMedian, r.msMin, r.assignMedian, r.depthPassMedian, r.evaluated, r.affecting,
                r.affecting > 0 ? r.evaluated / r.affecting : 0.0, r.evaluated > 0 ? r.msMedian * 1e6 / r.evaluated : 0.0,
                shadowed, r.shadowPassMedian);
  }
  std::fflush(stdout);
}

// --clearcoat: factors in [0, 1], for the PBR grid only (a Blinn-Phong material has no coat).
std::vector<float> parseClearcoats(const BenchArgs& args) {
  std::vector<float> coats;
  for (const std::string& item : split(args.clearcoat)) {
    char* end = nullptr;
    const float coat = std::strtof(item.c_str(), &end);
    if (end != item.c_str() + item.size() || !(coat >= 0 && coat <= 1)) {  // split() keeps no empty item
      throw ui::UsageError(fmt::format("--clearcoat: {} is not a number in [0, 1]", item));
    }
    if (coat > 0 && args.shading != toString(ShadingModel::Pbr)) {
      throw ui::UsageError("--clearcoat above 0 needs --shading pbr: a blinn-phong material has no clear coat");
    }
    coats.push_back(coat);
  }
  if (coats.empty()) throw ui::UsageError("--clearcoat: give one factor or more, e.g. 0,1");
  return coats;
}

// A comma-separated list of whole numbers in [lo, hi] for `option`; `what` says what they count.
std::vector<int> parseCounts(const std::string& list, const char* option, long lo, long hi, const char* what) {
  std::vector<int> counts;
  for (const std::string& item : split(list)) {
    char* end = nullptr;
    const long value = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || value < lo || value > hi) {
      throw UsageError(fmt::format("{} \"{}\" must be {} to {}{}", option, item, lo, hi, what));
    }
    counts.push_back(static_cast<int>(value));
  }
  if (counts.empty()) throw UsageError(fmt::format("{} needs at least one count", option));
  return counts;
}

std::vector<gl::RendererKind> parseRenderers(const std::string& list) {
  std::vector<gl::RendererKind> kinds;
  for (const std::string& r : split(list)) {
    if (r == "auto") throw UsageError("--renderers takes forward, bruteforce or clustered");
    try {
      kinds.push_back(gl::rendererKindFor(r, 0));
    } catch (const Error& e) {
      throw UsageError(e.what());
    }
  }
  return kinds;
}

std::vector<gl::TexelLayout> parseLayouts(const std::string& list) {
  std::vector<gl::TexelLayout> layouts;
  for (const std::string& l : split(list)) {
    if (l != "buffer" && l != "rows2d" && l != "native") throw UsageError("--texel-layout \"" + l + "\" must be buffer, rows2d or native");
    layouts.push_back(l == "native" ? gl::nativeTexelLayout() : l == "rows2d" ? gl::TexelLayout::Rows2D : gl::TexelLayout::BufferTexture);
  }
  if (layouts.empty()) throw UsageError("--texel-layout needs buffer, rows2d or both");
  return layouts;
}

std::vector<gl::LightLoop> parseLoops(const std::string& list) {
  std::vector<gl::LightLoop> loops;
  for (const std::string& l : split(list)) {
    if (l != "branchless" && l != "early-out") throw UsageError("--loop \"" + l + "\" must be branchless or early-out");
    loops.push_back(l == "early-out" ? gl::LightLoop::EarlyOut : gl::LightLoop::Branchless);
  }
  if (loops.empty()) throw UsageError("--loop needs branchless, early-out or both");
  return loops;
}

// This run's results by (renderer, lights), first loop and shadow count only: what the goals compare.
using Results = std::map<std::pair<std::string, int>, RunResult>;

// "1.23 (goal ≤ 1.50): holds" — one goal's line.
void printGoal(const std::string& what, double value, double goal) {
  std::printf("%s = %.2f (goal ≤ %.2f): %s\n", what.c_str(), value, goal, value <= goal ? "holds" : "misses");
}

// The clustered path's goals (docs/clustered.md#goals), as ratios of this run's frames; a goal
// whose runs are missing from the sweep is left out. `filament`: the peer's ms by light count.
void printGoals(const Results& results, const std::map<int, double>& filament) {
  auto ms = [&](const char* renderer, int n) {
    const auto it = results.find({renderer, n});
    return it == results.end() ? -1.0 : it->second.msMedian;
  };
  auto ratio = [&](const char* a, int n, const char* b, int m, double goal) {
    if (ms(a, n) > 0 && ms(b, m) > 0) printGoal(fmt::format("{}({}) / {}({})", a, n, b, m), ms(a, n) / ms(b, m), goal);
  };
  ratio("clustered", 4096, "forward", 8, 1.5);
  ratio("clustered", 8, "forward", 8, 1.1);
  for (const auto& [key, r] : results) {
    if (key.first != "clustered" || r.affecting <= 0) continue;
    printGoal(fmt::format("evaluated / affecting, clustered({})", key.second), r.evaluated / r.affecting, 1.5);
    if (key.second == 4096) printGoal("assignment / frame, clustered(4096)", r.assignMedian / r.msMedian, 0.1);
  }
  for (const auto& [n, peerMs] : filament) {
    if (ms("clustered", n) > 0) printGoal(fmt::format("clustered({}) / Filament({})", n, n), ms("clustered", n) / peerMs, 0.3);
  }
}

// --filament "8=67.5,256=99.9": the peer's frame times by light count.
std::map<int, double> parseFilament(const std::string& list) {
  std::map<int, double> out;
  for (const std::string& item : split(list)) {
    int n = 0;
    double ms = 0;
    char tail = 0;
    if (std::sscanf(item.c_str(), "%d=%lf%c", &n, &ms, &tail) != 2 || n < 1 || !(ms > 0)) {
      throw UsageError("--filament \"" + item + "\" must look like 256=99.9 (lights=ms)");
    }
    out[n] = ms;
  }
  return out;
}

// --prefilter-faces: each panorama of --environment prefiltered on the GPU at each face size
// (the other settings EnvironmentFilter's defaults), with no cache: the environment light's
// load cost, as docs/environment.md#prefiltering tabulates it.
int timePrefilter(const BenchArgs& args, const std::string& renderer) {
  const std::vector<int> faces = parseCounts(args.prefilterFaces, "--prefilter-faces", 1, 8192, " (texels on a cube face's side)");
  const std::vector<std::string> names = split(args.environment);
  if (std::all_of(names.begin(), names.end(), [](const std::string& n) { return n == "none"; })) {
    throw ui::UsageError("--prefilter-faces needs --environment neutral or a panorama file to filter");
  }
  std::printf("%s: environment prefilter, no cache\n| environment | face | levels | GGX samples | irradiance | ms |\n"
              "|---|---|---|---|---|---|\n", renderer.c_str());
  for (const std::string& name : names) {
    if (name == "none") continue;
    const bool neutral = name == kNeutralEnvironment;
    const Image panorama = environmentPanorama({neutral ? name : std::filesystem::absolute(name).string()}, {});
    for (const int face : faces) {
      gl::EnvironmentFilter filter;
      filter.faceSize = face;
      const gl::EnvironmentMaps maps(panorama, filter);
      std::printf("| %s | %d² | %d | %d | %d² × %d | %.0f |\n", name.c_str(), face, filter.levels, filter.specularSamples,
                  filter.irradianceSize, filter.irradianceSamples, maps.prefilterMs());
    }
  }
  return kSuccess;
}

int runBench(const BenchArgs& args) {
  const glm::ivec2 size = parseSize(args.size);
  if (!args.load.empty()) return timeLoads(args.load, args.frames, size, args.json);
  if (size.x > gl::kMaxTileSide || size.y > gl::kMaxTileSide) {
    // A benchmark frame is one framebuffer, not tiles: a tiled frame would time the stitching.
    throw UsageError(fmt::format("--size {}x{}: bench draws one framebuffer, at most {} on a side", size.x, size.y,
                                 gl::kMaxTileSide));
  }
  const std::vector<int> counts = parseCounts(args.lights, "--lights", 1, 1000000, "");
  const std::vector<gl::RendererKind> kinds = parseRenderers(args.renderers);
  const std::vector<gl::LightLoop> loops = parseLoops(args.loop);
  const std::vector<gl::TexelLayout> layouts = parseLayouts(args.texelLayout);
  const std::vector<int> shadowCounts =
      parseCounts(args.shadows, "--shadows", 0, kMaxShadowedLights, " (a frame's budget of shadowed spot lights)");
  const std::map<int, double> filament = parseFilament(args.filament);
  const std::vector<int> sampleCounts = parseCounts(args.samples, "--samples", 1, 64, " (samples per pixel)");
  const std::vector<float> clearcoats = parseClearcoats(args);
  const auto context = gl::createHeadlessContext();
  if (!args.prefilterFaces.empty()) return timePrefilter(args, context->info().renderer);
  for (const int count : sampleCounts) ui::checkSamples(count);
  std::vector<BenchEnvironment> environments;  // prefiltered once, before the runs
  for (const std::string& name : split(args.environment)) {
    const bool neutral = name == kNeutralEnvironment;
    environments.push_back({name, name == "none" ? nullptr : ui::environmentMaps({neutral ? name : std::filesystem::absolute(name).string()}, {})});
  }
  if (environments.empty()) throw ui::UsageError("--environment: name none, neutral or a panorama file");
  GLint budget = 0;
  glGetIntegerv(GL_MAX_FRAGMENT_UNIFORM_VECTORS, &budget);
  if (!args.json) {
    std::printf("%s, %dx%d, %s shading, %s falloff, %s, median of %d frames after %d warm-up\n",
                context->info().renderer.c_str(), size.x, size.y, args.shading.c_str(), args.falloff.c_str(),
                ("environment " + args.environment).c_str(), args.frames,
                args.warmup);
    std::printf("| renderer | loop | tables | samples | environment | clearcoat | lights | ms median | ms min | assign ms | pre-pass ms | "
                "pairs evaluated | pairs affecting | evaluated / affecting | ns / pair | shadows | shadow ms |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  }
  const SceneAssets assets = builtinAssets(makeGridScene(1, args.grid()));
  Results results;
  for (const int n : counts) {
    for (const gl::RendererKind kind : kinds) {
      if (kind == gl::RendererKind::Forward && !gl::fitsUniformBudget(n, budget)) {
        if (!args.json) std::printf("| forward | — | — | — | — | — | %d | — | — | — | — | — | — | does not fit %d uniform vec4 | — | — | — |\n", n, budget);
        continue;
      }
      // Loops, table layouts and shadow counts alternate within a renderer and light count, so
      // that their ratios come from neighbouring frames. The forward renderer has no tables.
      const auto tables = kind == gl::RendererKind::Forward ? std::vector{gl::nativeTexelLayout()} : layouts;
      for (const int shadowed : shadowCounts) {
        for (const Variant& variant : variantsOf(tables, loops, sampleCounts, environments, clearcoats)) {
          const RunResult r = runOne(kind, variant, n, shadowed, size, args, assets);
          printRun(gl::toString(kind), variant, n, shadowed, size, args, r);
          results.try_emplace({gl::toString(kind), n}, r);
        }
      }
    }
  }
  if (args.compare) printGoals(results, filament);
  return kSuccess;
}

}  // namespace

std::function<int()> addBench(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* command = app.add_subcommand("bench", "Frame-time sweeps over the grid scene");
  command->add_option("--renderers,--renderer", args->renderers, "Comma-separated: forward, bruteforce, clustered")
      ->capture_default_str();
  command->add_option("--lights", args->lights, "Comma-separated light counts")->capture_default_str();
  command->add_option("--size", args->size, "Image size WxH, at most 4096 on a side")->capture_default_str();
  command->add_option("--frames", args->frames, "Timed frames per run (median and minimum)")
      ->check(CLI::Range(1, 100000))->capture_default_str();
  command->add_option("--warmup", args->warmup, "Untimed frames first")->check(CLI::Range(0, 1000))->capture_default_str();
  command->add_flag("--json", args->json, "One JSON object per run instead of a table");
  command->add_option("--tile-size", args->tileSize, "Clustered: pixels on a side of a tile")
      ->check(CLI::Range(4, 512))->capture_default_str();
  command->add_option("--slices", args->slices, "Clustered: depth slices over the view (without depth bounds)")
      ->check(CLI::Range(1, 1024))->capture_default_str();
  command->add_option("--bounded-slices", args->boundedSlices, "Clustered: depth slices per tile, between its depth bounds")
      ->check(CLI::Range(1, 1024))->capture_default_str();
  command->add_flag("--compare", args->compare, "After the runs: the clustered goals' ratios from this run, and which hold");
  command->add_option("--filament", args->filament, "With --compare: Filament's ms by light count, e.g. 8=67.5,256=99.9");
  command->add_flag("--no-depth-bounds", args->noDepthBounds, "Clustered: no depth pre-pass; the view's slices for every tile");
  command->add_option("--shading", args->shading, "The grid's material: blinn-phong (the lecture's) or pbr")
      ->check(CLI::IsMember({toString(ShadingModel::BlinnPhong), toString(ShadingModel::Pbr)}))->capture_default_str();
  command->add_option("--falloff", args->falloff,
                      "The lights' falloff: constant-linear-quadratic (the lecture's; \"lecture\" is read too) or gltf")
      ->check(CLI::IsMember(enumNames<LightFalloff>(true)))->capture_default_str();
  command->add_option("--shadows", args->shadows,
                      "Comma-separated counts of shadowed lights: the grid's first N lights become shadowed spot "
                      "lights (at most 16)")->capture_default_str();
  command->add_option("--texel-layout", args->texelLayout,
                      "Clustered and bruteforce: where the light tables live, buffer (buffer textures), rows2d (the "
                      "web build's 2D textures), native, or both (comma-separated)")->capture_default_str();
  command->add_option("--environment", args->environment,
                      "Comma-separated environment lights to alternate: none, neutral or .hdr/.exr panoramas (prefiltered "
                      "before the runs)")->capture_default_str();
  command->add_option("--prefilter-faces", args->prefilterFaces,
                      "Comma-separated cube face sizes: time only the prefilter of each --environment at each (no "
                      "cache), then stop");
  command->add_option("--load", args->load,
                      "A scene or glTF file: time its loading pipeline instead (read and parse, meshes, decode "
                      "textures, import, build texture arrays, renderer, environment, compile and link, first frame "
                      "at --size with 1 sample), --frames times in one process (docs/loading.md)");
  command->add_option("--clearcoat", args->clearcoat,
                      "Comma-separated clear coats (KHR_materials_clearcoat's factor, 0 to 1) of the grid's material to "
                      "alternate; above 0 needs --shading pbr")->capture_default_str();
  command->add_option("--samples", args->samples,
                      "Comma-separated samples per pixel (MSAA; the counts this GL offers): a frame above 1 includes "
                      "the resolve")->capture_default_str();
  command->add_option("--loop", args->loop, "The per-light loop: branchless (the lecture's), early-out, or both (comma-separated)")
      ->capture_default_str();
  return [args]() { return runBench(*args); };
}

}  // namespace lightpack::cli
