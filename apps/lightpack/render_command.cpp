// lightpack render SCENE... -o OUT.png|OUT.exr|OUT.pfm [--size WxH] [--renderer ...] [--debug light-count|shadow-maps]
//                  [--camera all|N|NAME] [--turntable N] [--manifest FILE] [--shard I/N] [--timings] [--skip-existing]:
// one render, or a batch in one process (render_batch.hpp, render_views.hpp, render_manifest.hpp)
#include "cli.hpp"
#include "render_batch.hpp"
#include "render_manifest.hpp"
#include "render_views.hpp"
#include "ui/legend.hpp"
#include "ui/shadow_sheet.hpp"
#include "ui/show_options.hpp"
#include "ui/timed_frame.hpp"
#include "ui/timings_table.hpp"
#include "ui/wording.hpp"

#include "lightpack/error.hpp"
#include "lightpack/file_io.hpp"
#include "lightpack/gl/context.hpp"
#include "lightpack/gl/renderer.hpp"
#include "lightpack/image_io.hpp"
#include "lightpack/scene_assets.hpp"
#include "lightpack/scene_io.hpp"
#include "lightpack/tone_mapping.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <utility>

namespace lightpack::cli {

namespace {

// The most a render may need, stated in --help: beyond it (or beyond the memory this machine has
// free) the render is refused before it starts rather than failing half way.
constexpr double kMemoryCapBytes = 16.0 * (1u << 30);

// How a render samples its pixels: MSAA samples, and the supersampling factor on each side.
struct PixelSampling {
  int samples = 1;
  int supersample = 1;
};

// Bytes a render of `size` into `format` needs at its peak: the RGBA32F image drawn (16 B per
// pixel, supersample² as many pixels), the image written and what the encoder holds beside it
// (PNG: 8-bit pixels, stb's filtered rows and zlib output; EXR: tinyexr's planar copy and
// compressed blocks), plus one tile's framebuffer and read-back (kMaxTileSide², RGBA32F colour +
// depth, and the read copy) and its multisample target (kMaxMultisampleTileSide², 20 B a sample).
double bytesNeeded(glm::ivec2 size, ImageFormat format, PixelSampling sampling) {
  const double pixels = static_cast<double>(size.x) * size.y;
  const double drawn = sampling.supersample > 1 ? pixels * sampling.supersample * sampling.supersample * 16 : 0;
  const double encoder = format == ImageFormat::Png ? 12 : format == ImageFormat::Exr ? 32 : isEightBit(format) ? 8 : 0;
  const glm::ivec2 big = size * sampling.supersample;
  const auto tileOf = [&](int side) { return static_cast<double>(std::min(big.x, side)) * std::min(big.y, side); };
  const double multisample = sampling.samples > 1 ? tileOf(gl::kMaxMultisampleTileSide) * sampling.samples * 20 : 0;
  return drawn + pixels * (16 + encoder) + tileOf(gl::kMaxTileSide) * (16 + 4 + 16) + multisample;
}

// MemAvailable from /proc/meminfo, in bytes; 0 where it cannot be read.
double memoryAvailable() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kib = 0;
  while (meminfo >> key >> kib) {
    if (key == "MemAvailable:") return kib * 1024;
    meminfo.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  return 0;
}

// Refuses, before anything starts, sizes the output format cannot hold or that need more memory
// than the cap or than this machine has free.
void checkSize(glm::ivec2 size, ImageFormat format, PixelSampling sampling) {
  if (const std::string problem = imageSizeProblem(format, size.x, size.y); !problem.empty()) {
    throw UsageError("--size: " + problem);
  }
  const double needed = bytesNeeded(size, format, sampling), available = memoryAvailable();
  const auto gib = [](double bytes) { return bytes / (1u << 30); };
  const std::string what = fmt::format("--size {}x{}{}", size.x, size.y,
                                       sampling.supersample > 1 ? fmt::format(" with --supersample {}", sampling.supersample) : "");
  if (needed > kMemoryCapBytes) {
    throw UsageError(fmt::format("{} needs {:.1f} GiB, more than lightpack render's cap of {:.0f} GiB", what,
                                 gib(needed), gib(kMemoryCapBytes)));
  }
  if (available > 0 && needed > available) {
    throw Error(fmt::format("{} needs {:.1f} GiB; this machine has {:.1f} GiB free", what, gib(needed), gib(available)));
  }
}

// The shadow maps of a frame of `size` (render --debug shadow-maps); an error when no light of
// `sceneName` casts a shadow.
Image shadowMaps(gl::Renderer& renderer, const Scene& scene, glm::ivec2 size, const std::string& sceneName) {
  renderer.render(scene.camera, size);
  Image sheet = ui::shadowMapSheet(renderer, scene.lights);
  if (sheet.width == 0) throw Error(fmt::format("{}: no light casts a shadow (set \"shadow\": true on one)", sceneName));
  std::printf("shadow maps: %zu, %d layers of %d²\n", renderer.shadowPlan()->maps.size(), renderer.shadowPlan()->layers,
              renderer.shadowPlan()->layerSize);
  return sheet;
}

struct RenderArgs {
  std::vector<std::string> scenes;
  std::string manifest;   ///< --manifest: the jobs instead of `scenes` and `output`
  std::string shard;      ///< --shard I/N
  ViewRequest views;      ///< --camera, --turntable
  std::string output;  ///< a file, or with several scenes a pattern with {name} or {index}
  bool skipExisting = false;
  std::string size = "1280x720";
  std::string renderer = "auto";
  std::string debug;
  int supersample = 1;
  bool legend = false;
  bool timings = false;
  ui::ShowOptions show;
};

using Job = BatchJob;

// The picture `args` ask for: the scene, its light counts or its shadow maps.
Image picture(gl::Renderer& renderer, const Scene& scene, glm::ivec2 size, const RenderArgs& args, const Job& job,
              const std::string& output) {
  const ImageFormat format = imageFormatFor(output);
  if (args.debug == "light-count") {
    float most = 0;
    Image image;
    if (isEightBit(format)) {
      image = renderer.renderHeatMap(scene.camera, size, 0, &most);
      if (args.legend) ui::addHeatMapLegend(image, most);
    } else {
      image = renderer.renderLightCounts(scene.camera, size);
      for (std::size_t p = 0; p < image.rgba.size(); p += 4) most = std::max(most, image.rgba[p]);
    }
    std::printf("light count: at most %g lights evaluated per pixel\n", static_cast<double>(most));
    return image;
  }
  if (args.debug == "shadow-maps") return shadowMaps(renderer, scene, size, job.scene);
  // 8-bit output is exposed and tone-mapped (each sample, before their average); EXR and PFM
  // keep the shader's linear values.
  gl::Sampling sampling{args.show.samples, std::nullopt};
  if (isEightBit(format)) sampling.display = gl::DisplayMapping{scene.exposure, scene.toneMap};
  Image image = renderer.render(scene.camera, size * args.supersample, sampling);
  return args.supersample > 1 ? boxDownsampled(image, args.supersample) : image;
}
// What the renders of one command share: the context (made for the first picture) and the
// programs its renderers compiled (destroyed first: members go in reverse order).
struct GlSession {
  std::unique_ptr<gl::Context> context;
  std::shared_ptr<gl::ProgramCache> programs;
};

// The scene's renderer in the session's context (made for the first picture), lit by the
// scene's environment; each phase goes to `timings` when set.
std::unique_ptr<gl::Renderer> sessionRenderer(const LoadedScene& loaded, gl::RendererKind kind, const RenderArgs& args,
                                              const Job& job, GlSession& gl, PhaseTimes* timings) {
  if (!gl.context) {
    const PhaseTimer timer(timings, "OpenGL context");
    gl.context = gl::createHeadlessContext();
    ui::checkSamples(args.show.samples);
    gl.programs = std::make_shared<gl::ProgramCache>();
  }
  std::unique_ptr<gl::Renderer> renderer;
  try {
    gl::RendererOptions options;
    options.programs = gl.programs;
    renderer = ui::makeTimedRenderer(kind, loaded.scene, loaded.assets, timings, options);
  } catch (const Error& e) {
    const bool forward = kind == gl::RendererKind::Forward;
    throw Error(fmt::format("{}: {}{}", job.scene, e.what(), forward ? " (try --renderer clustered, or auto)" : ""));
  }
  ui::lightWithEnvironmentTimed(*renderer, loaded.scene, timings, args.show);
  return renderer;
}

// `args` with what a manifest line sets for its job.
RenderArgs withOverrides(const RenderArgs& args, const Job& job) {
  RenderArgs out = args;
  if (job.size) out.size = *job.size;
  if (job.exposure) out.show.exposure = job.exposure;
  if (job.toneMap) out.show.toneMap = job.toneMap;
  if (job.environment) out.show.environment = job.environment;
  if (job.variant) out.show.variant = job.variant;
  return out;
}

// Each view's file; an error when two views would write the same one (a turntable with only
// {camera}, two cameras of one name).
std::vector<std::string> viewOutputs(const Job& job, const std::vector<View>& views) {
  std::vector<std::string> outputs;
  std::set<std::string> places;
  for (const View& view : views) {
    outputs.push_back(withView(job.output, view));
    if (!places.insert(placeOf(outputs.back())).second) {
      throw Error(fmt::format("{}: two of its views would both write {} (name them by {{view}})", job.scene, outputs.back()));
    }
    if (namesViews(job.output)) checkFolderExists(outputs.back());
  }
  return outputs;
}

// Loads one job's scene and draws and writes each of its views (those whose file exists are
// left out with --skip-existing); prints what it wrote (and the first's phases with --timings).
// Returns the images written.
int renderOne(const RenderArgs& base, const Job& job, GlSession& gl) {
  const auto start = std::chrono::steady_clock::now();
  const RenderArgs args = withOverrides(base, job);
  const glm::ivec2 size = parseSize(args.size);
  checkSize(size, imageFormatFor(job.output), {args.show.samples, args.supersample});  // before the scene loads
  if (!namesViews(job.output)) checkFolderExists(job.output);
  PhaseTimes phases;
  PhaseTimes* timings = args.timings ? &phases : nullptr;
  LoadedScene loaded = ui::loadToShow(job.scene, args.show, timings);
  if (args.debug.empty()) ui::lightWithDefaultRig(loaded.scene, args.show, job.scene, "lightpack render");
  const std::vector<View> views = viewsOf(loaded.scene, job.views);
  const std::vector<std::string> outputs = viewOutputs(job, views);
  // The light-count view of the forward renderer is one flat colour (every light everywhere):
  // unless one is named, it shows what the clustered renderer evaluates per pixel.
  const bool counts = args.debug == "light-count";
  const gl::RendererKind kind = counts && args.renderer == "auto" ? gl::RendererKind::Clustered
                                                                  : gl::rendererKindFor(args.renderer, loaded.scene.lights.size());
  std::unique_ptr<gl::Renderer> renderer;
  int written = 0;
  for (std::size_t v = 0; v < views.size(); ++v) {
    std::error_code unreadable;
    if (args.skipExisting && namesViews(job.output) && std::filesystem::exists(outputs[v], unreadable)) continue;
    if (!renderer) renderer = sessionRenderer(loaded, kind, args, job, gl, timings);
    loaded.scene.camera = views[v].camera;
    const auto draw = [&] { return picture(*renderer, loaded.scene, size, args, job, outputs[v]); };
    const Image image = written == 0 ? ui::timedFirstFrame(*renderer, draw, timings) : draw();
    {
      const PhaseTimer timer(written == 0 ? timings : nullptr, "write");
      writeImage(outputs[v], image);
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("wrote %s (%dx%d, %s, %s, %s renderer, %.0f ms)\n", outputs[v].c_str(), image.width, image.height,
                ui::count(loaded.scene.lights.size(), "light").c_str(), ui::count(loaded.scene.objects.size(), "object").c_str(),
                gl::toString(renderer->kind()), ms);
    if (timings && written == 0) ui::printTimings(phases, ms);
    ++written;
  }
  return written;
}

// The command's jobs: the manifest's lines, or a job per scene (usage errors for what goes together).
std::vector<BatchJob> jobsOf(const RenderArgs& args) {
  if (!args.manifest.empty()) {
    if (!args.scenes.empty() || !args.output.empty() || !args.views.camera.empty() || args.views.turntable) {
      throw UsageError("--manifest gives the scenes, outputs and views: no scene, -o, --camera or --turntable beside it");
    }
    return readManifest(args.manifest);
  }
  if (args.scenes.empty()) throw UsageError("no scene given: lightpack render SCENE... -o OUT.png (or --manifest FILE)");
  if (args.output.empty()) throw UsageError("--output is required: -o OUT.png (or --manifest FILE)");
  if (args.views.many() && !namesViews(args.output)) {
    throw UsageError(fmt::format("-o {}: several views of a scene need {{view}} or {{camera}} in it (-o 'out/{{name}}-{{view}}.png')",
                                 args.output));
  }
  std::vector<BatchJob> jobs = batchJobs(args.scenes, args.output);
  for (BatchJob& job : jobs) job.views = args.views;
  return jobs;
}

}  // namespace

std::function<int()> addRender(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* command = app.add_subcommand("render", "Render scene files to images, headless: one, or a batch in one process (-o with {name} or {index})");
  command->add_option("scenes", args->scenes, "Scene files (.json, .gltf or .glb): one, or a batch rendered in one process");
  command->add_option("-o,--output", args->output,
                      "Output image: .png (8-bit sRGB, with alpha), .jpg or .webp (8-bit, lossy at quality 90; WebP with alpha), "
                      ".exr or .pfm (linear float); for several scenes a pattern "
                      "with {name} (the scene file's name without its extension) or {index} (0, 1, ...); for several "
                      "views of a scene {view} (0, 1, ...) or {camera} (the camera's name, else its index)");
  command->add_option("--camera", args->views.camera,
                      "Which of a glTF file's cameras: all, an index N (0 is the first) or a name (default: the first)");
  command->add_option("--turntable", args->views.turntable,
                      "N views of each camera, turned by 1/N of a circle more each, about the vertical through its target")
      ->check(CLI::Range(2, 3600));
  command->add_option("--manifest", args->manifest,
                      "A batch as JSON lines, one render a line: {\"scene\": ..., \"output\": ...} with optional camera, "
                      "turntable [K, N], size, exposure, toneMap, environment, variant; paths relative to the manifest");
  command->add_option("--shard", args->shard,
                      "I/N: only every N-th job from the I-th (0 <= I < N), so N machines split a batch with no coordination");
  command->add_flag("--skip-existing", args->skipExisting, "Leave out the renders whose output exists (resume a batch)");
  command->add_option("--size", args->size, "Image size WxH, 1 to 32768 on a side; beyond the GL's framebuffer limit it is drawn in "
                  "tiles; refused if it needs over 16 GiB (16 B a pixel, PNG 28, JPEG and WebP 24, EXR 48) or the memory free")->capture_default_str();
  addRendererOption(*command, args->renderer);
  command->add_option("--debug", args->debug,
                      "light-count: a heat map of the lights each pixel evaluates (.pfm/.exr: R = evaluated, "
                      "G = lights that add something); shadow-maps: the frame's shadow maps, a row per shadowed "
                      "light (its layer, six cube faces or four cascades), grey from each layer's nearest to farthest depth")
      ->check(CLI::IsMember({"light-count", "shadow-maps"}));
  command->add_option("--supersample", args->supersample,
                      "Draw N times larger on each side (in tiles, each with --samples inside) and box-filter down: "
                      "offline pictures cleaner than MSAA alone; 1 to 8")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  command->add_flag("--timings", args->timings,
                    "Print how long each phase took: read and parse, meshes, decode textures (on every core), "
                    "build texture arrays, renderer (GPU upload and mipmaps), environment, compile and link "
                    "programs, first frame, write (docs/loading.md)");
  command->add_flag("--legend", args->legend,
                    "With --debug light-count and a .png: a colour bar, 0 to the largest count, in the picture");
  ui::addShowOptions(*command, args->show);

  return [args]() -> int {
    const glm::ivec2 size = parseSize(args->size);  // checked before anything loads
    if (args->legend && (args->debug.empty() || (args->manifest.empty() && lowercaseExtension(args->output) != ".png"))) {
      throw UsageError("--legend goes with --debug light-count and a .png output");
    }
    if (args->legend) ui::checkLegendFits(size.x, size.y);
    try {
      if (!args->output.empty()) imageFormatFor(args->output);
    } catch (const Error& e) {
      throw UsageError(e.what());
    }
    if (args->supersample > 1 && !args->debug.empty()) throw UsageError("--supersample does not go with --debug");
    std::vector<BatchJob> jobs = jobsOf(*args);
    if (!args->shard.empty()) jobs = shardOf(jobs, args->shard);
    GlSession gl;
    if (jobs.size() == 1 && !args->skipExisting && args->manifest.empty()) {  // one render: its errors are the command's
      renderOne(*args, jobs[0], gl);
      return kSuccess;
    }
    return runBatch(jobs, args->skipExisting, [&](const BatchJob& job) { return renderOne(*args, job, gl); });
  };
}

}  // namespace lightpack::cli
