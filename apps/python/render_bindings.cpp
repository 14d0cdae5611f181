// lightpack.Renderer: one headless OpenGL context that renders scenes into numpy arrays, with
// `lightpack render`'s defaults (4 samples, the default rig or studio environment for an unlit
// scene) and its batch's reuse: the programs compiled once, and the last scene's renderer (its
// meshes and textures on the GPU) kept while that scene's objects stay the same
// (docs/python.md#rendering).
#include "bindings.hpp"

#include "ui/environment_light.hpp"
#include "ui/show_options.hpp"

#include "lightpack/gl/context.hpp"
#include "lightpack/gl/multisample.hpp"
#include "lightpack/gl/renderer.hpp"
#include "lightpack/file_io.hpp"
#include "lightpack/image_io.hpp"
#include "lightpack/packing.hpp"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <chrono>
#include <mutex>

namespace lightpack::python {

namespace {

// Whether render's dtype (a name or a numpy dtype) asks for uint8; float32 is the other choice.
bool isUint8(const py::object& dtype) {
  std::string name;
  try {
    name = py::str(py::dtype::from_args(dtype));
  } catch (const py::error_already_set&) {
    name = py::str(dtype);
  }
  if (name != "float32" && name != "uint8") throw Error(fmt::format("dtype \"{}\" must be \"float32\" or \"uint8\"", name));
  return name == "uint8";
}

// The largest side Renderer takes: lightpack render's --size limit.
constexpr int kMaxSide = 32768;

// The pixels of `image` as H × W × C: float32 linear, or uint8 as the PNG writer encodes them
// (sRGB colour, linear alpha, straight: a partly covered pixel's colour divided by its alpha).
py::array imageArray(const Image& image, bool alpha, bool srgb8) {
  const py::ssize_t h = image.height, w = image.width, channels = alpha ? 4 : 3;
  if (!srgb8) {
    py::array_t<float> out({h, w, channels});
    float* data = out.mutable_data();
    for (py::ssize_t p = 0; p < h * w; ++p) {
      for (py::ssize_t c = 0; c < channels; ++c) data[p * channels + c] = image.rgba[static_cast<std::size_t>(p * 4 + c)];
    }
    return out;
  }
  py::array_t<std::uint8_t> out({h, w, channels});
  std::uint8_t* data = out.mutable_data();
  for (py::ssize_t p = 0; p < h * w; ++p) {
    const float* pixel = &image.rgba[static_cast<std::size_t>(p * 4)];
    const float a = std::clamp(pixel[3], 0.0f, 1.0f);
    const float straight = a > 0 && a < 1 ? 1 / a : 1;
    for (py::ssize_t c = 0; c < 3; ++c) data[p * channels + c] = linearToSrgb8(pixel[c] * straight);
    if (alpha) data[p * channels + 3] = static_cast<std::uint8_t>(std::lround(a * 255));
  }
  return out;
}

class Renderer {
 public:
  Renderer(int width, int height, std::string rendererName, int samples)
      : size_(width, height), rendererName_(std::move(rendererName)), samples_(samples) {
    if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide) {
      throw Error(fmt::format("size {}x{}: each side must be 1 to {}", width, height, kMaxSide));
    }
    gl::rendererKindFor(rendererName_, 0);  // an unknown name fails here, not at the first render
    context_ = gl::createHeadlessContext();
    gl::checkSampleCount(samples_);
    programs_ = std::make_shared<gl::ProgramCache>();
  }
  ~Renderer() { close(); }
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Frees the GL objects (while their context is current, on whichever thread) and the context.
  void close() {
    const std::lock_guard<std::mutex> one(drawing_);
    if (!context_) return;
    try {
      context_->makeCurrent();
    } catch (const Error&) {  // no longer possible: the objects say they could not be deleted
    }
    renderer_.reset();
    rendererAssets_.reset();
    environment_.reset();
    environmentShown_.reset();
    programs_.reset();
    context_.reset();
  }

  py::array render(const EditableScene& scene, const std::shared_ptr<Camera>& camera, const py::object& dtype, bool alpha,
                   bool defaultLights) {
    const bool srgb8 = isUint8(dtype);
    return imageArray(draw(scene, camera, srgb8, defaultLights), alpha, srgb8);
  }
  // What `lightpack render SCENE -o PATH` writes: PNG exposed, tone-mapped and sRGB-encoded, EXR and PFM linear.
  void renderFile(const EditableScene& scene, const std::filesystem::path& path, const std::shared_ptr<Camera>& camera,
                  bool defaultLights) {
    const ImageFormat format = imageFormatFor(path);
    if (const std::string problem = imageSizeProblem(format, size_.x, size_.y); !problem.empty()) throw Error(path.string() + ": " + problem);
    checkFolderExists(path);
    const Image image = draw(scene, camera, isEightBit(format), defaultLights);
    const py::gil_scoped_release unlocked;
    writeImage(path, image);
  }

  py::dict bench(const EditableScene& scene, int frames, int warmup);

  glm::ivec2 size() const { return size_; }
  py::dict info() {
    const gl::ContextInfo& i = open().info();
    return py::dict(py::arg("platform") = i.platform, py::arg("vendor") = i.vendor, py::arg("renderer") = i.renderer,
                    py::arg("version") = i.version, py::arg("programs") = programs_->size());
  }
  std::string repr() const {
    return fmt::format("<lightpack.Renderer {}x{} {} samples={} {}>", size_.x, size_.y, rendererName_, samples_,
                       context_ ? "on " + context_->info().renderer : "(closed)");
  }

 private:
  gl::Context& open() const {
    if (!context_) throw Error("the Renderer is closed");
    return *context_;
  }
  Image draw(const EditableScene& source, const std::shared_ptr<Camera>& camera, bool display, bool defaultLights);
  gl::Renderer& rendererFor(const EditableScene& source, const Scene& scene);
  void lightWithEnvironment(const Scene& scene);

  glm::ivec2 size_;
  std::string rendererName_;
  int samples_;
  // One picture at a time: the context is made current for it, on the calling thread, and released after.
  std::mutex drawing_;
  // Destroyed in reverse order: the renderer and the programs before their context.
  std::unique_ptr<gl::Context> context_;
  std::shared_ptr<gl::ProgramCache> programs_;
  std::unique_ptr<gl::Renderer> renderer_;
  std::uint64_t rendererSerial_ = 0;
  std::size_t forwardCapacity_ = 0;
  std::shared_ptr<const SceneAssets> rendererAssets_;  // what it was made from, kept while it lives
  std::shared_ptr<const gl::EnvironmentMaps> environment_;
  std::optional<std::pair<SceneEnvironment, std::filesystem::path>> environmentShown_;
};

// The renderer of the last scene when it is this one (same objects, same kind): its lights,
// ambient light and materials replaced; else a new one (the programs come from the cache).
gl::Renderer& Renderer::rendererFor(const EditableScene& source, const Scene& scene) {
  const gl::RendererKind kind = gl::rendererKindFor(rendererName_, scene.lights.size());
  // A forward renderer's uniform arrays hold the lights it was made for (at least kDefaultMaxLights).
  const bool fits = kind != gl::RendererKind::Forward || scene.lights.size() <= forwardCapacity_;
  if (renderer_ && rendererSerial_ == source.serial && renderer_->kind() == kind && fits) {
    renderer_->setLights(scene.lights);
    renderer_->setAmbient(scene.ambient);
    renderer_->setMaterials(scene.materials);
    return *renderer_;
  }
  renderer_.reset();
  environmentShown_.reset();
  gl::RendererOptions options;
  options.programs = programs_;
  renderer_ = gl::makeRenderer(kind, scene, *source.assets, options);
  rendererAssets_ = source.assets;
  rendererSerial_ = source.serial;
  forwardCapacity_ = std::max<std::size_t>(kDefaultMaxLights, scene.lights.size());
  return *renderer_;
}

// The scene's environment light, prefiltered when it changed (ui::environmentMaps keeps the
// disk cache `lightpack render` uses).
void Renderer::lightWithEnvironment(const Scene& scene) {
  if (!scene.environment) {
    if (environmentShown_) renderer_->setEnvironment(nullptr);
    environmentShown_.reset();
    return;
  }
  const auto wanted = std::make_pair(*scene.environment, scene.baseDir);
  if (environmentShown_ && environmentShown_->first.file == wanted.first.file && environmentShown_->second == wanted.second) {
    if (environmentShown_ == wanted) return;
  } else {
    environment_ = ui::environmentMaps(wanted.first, wanted.second);
  }
  renderer_->setEnvironment(environment_, wanted.first.intensity, wanted.first.rotation, wanted.first.background);
  environmentShown_ = wanted;
}

// The scene's picture at the renderer's size: linear, or with `display` exposed and tone-mapped
// for 8-bit output (gl::Sampling::display).
Image Renderer::draw(const EditableScene& source, const std::shared_ptr<Camera>& camera, bool display, bool defaultLights) {
  Scene scene = source.assembled();
  if (camera) scene.camera = *camera;
  requireValid(scene);
  if (defaultLights) {
    const std::string added = ui::addDefaultLighting(scene, source.path);
    if (!added.empty()) warn(fmt::format("{} has no lights and no ambient light; lit by {} (default_lights=False keeps it dark)",
                                         source.path.empty() ? "the scene" : source.path, added));
  }
  const py::gil_scoped_release unlocked;  // other Python threads run while this one draws
  const std::lock_guard<std::mutex> one(drawing_);
  open().makeCurrent();
  struct Released {  // so that the next picture may be drawn from another thread
    gl::Context& context;
    ~Released() { context.release(); }
  } released{*context_};
  gl::Renderer& renderer = rendererFor(source, scene);
  lightWithEnvironment(scene);
  gl::Sampling sampling{samples_, std::nullopt};
  if (display) sampling.display = gl::DisplayMapping{scene.exposure, scene.toneMap};
  return renderer.render(scene.camera, size_, sampling);
}

// Frame times of `scene` at the renderer's size: `warmup` renders, then the median, least and
// most of `frames` (each drawn and read back, as render() does), and the last frame's FrameStats.
py::dict Renderer::bench(const EditableScene& scene, int frames, int warmup) {
  if (frames < 1 || frames > 100000 || warmup < 0 || warmup > 100000) {
    throw Error(fmt::format("frames {} must be 1 to 100000 and warmup {} 0 to 100000", frames, warmup));
  }
  std::vector<double> ms;
  for (int i = 0; i < warmup + frames; ++i) {
    const auto start = std::chrono::steady_clock::now();
    draw(scene, nullptr, false, true);
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // Ctrl-C stops a long run
    if (i >= warmup) ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  const gl::FrameStats& stats = renderer_->stats();
  return py::dict(py::arg("renderer") = gl::toString(renderer_->kind()), py::arg("width") = size_.x, py::arg("height") = size_.y,
                  py::arg("samples") = samples_, py::arg("frames") = frames, py::arg("median_ms") = ms[ms.size() / 2],
                  py::arg("min_ms") = ms.front(), py::arg("max_ms") = ms.back(), py::arg("assign_ms") = stats.assignMs,
                  py::arg("depth_pass_ms") = stats.depthPassMs, py::arg("shadow_pass_ms") = stats.shadowPassMs,
                  py::arg("program_build_ms") = stats.programBuildMs, py::arg("light_indices") = stats.indexCount);
}

}  // namespace

void addRendering(py::module_& module) {
  py::class_<Renderer> renderer(module, "Renderer",
                                "One headless OpenGL context that renders scenes into numpy arrays (docs/python.md#rendering)");
  renderer.def(py::init<int, int, std::string, int>(), py::arg("width"), py::arg("height"), py::kw_only(),
               py::arg("renderer") = "auto", py::arg("samples") = 4,
               "renderer: \"auto\" (forward while the lights fit, else clustered), \"forward\", \"clustered\" or "
               "\"bruteforce\"; samples: MSAA samples per pixel (llvmpipe offers 1 and 4). Raises ContextError "
               "without OpenGL 3.3.");
  renderer.def("render", &Renderer::render, py::arg("scene"), py::arg("camera") = nullptr, py::kw_only(),
               py::arg("dtype") = py::str("float32"), py::arg("alpha") = false, py::arg("default_lights") = true,
               "The scene as H × W × 3 (× 4 with alpha) pixels, top row first: float32 linear (as lightpack render "
               "writes .exr/.pfm), or dtype=\"uint8\": exposed, tone-mapped and sRGB-encoded (as it writes .png). "
               "An unlit scene gets lightpack render's default lights unless default_lights=False.");
  renderer.def("render_file", &Renderer::renderFile, py::arg("scene"), py::arg("path"), py::arg("camera") = nullptr, py::kw_only(),
               py::arg("default_lights") = true,
               "Writes what lightpack render SCENE -o PATH writes (.png 8-bit sRGB, .exr or .pfm linear), byte for byte.");
  renderer.def("bench", &Renderer::bench, py::arg("scene"), py::kw_only(), py::arg("frames") = 10, py::arg("warmup") = 2,
               "Frame times as a dict: median_ms, min_ms, max_ms of `frames` renders (drawn and read back) after "
               "`warmup`, with the renderer's kind and the last frame's assign_ms, depth_pass_ms, shadow_pass_ms, "
               "program_build_ms and light_indices.");
  renderer.def_property_readonly("info", &Renderer::info, "The OpenGL context: platform, vendor, renderer, version; programs compiled");
  renderer.def_property_readonly("width", [](const Renderer& r) { return r.size().x; });
  renderer.def_property_readonly("height", [](const Renderer& r) { return r.size().y; });
  renderer.def("close", &Renderer::close, "Frees the context and what it holds now (rendering after raises InputError)");
  renderer.def("__enter__", [](py::object self) { return self; });
  renderer.def("__exit__", [](Renderer& r, const py::args&) { r.close(); });
  renderer.def("__repr__", &Renderer::repr);
}

}  // namespace lightpack::python
