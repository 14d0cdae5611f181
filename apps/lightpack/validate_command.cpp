// lightpack validate SCENE [--strict]: print every problem, exit 1 if there is any; warnings for
// values that are valid but probably a mistake, errors with --strict.
#include "cli.hpp"
#include "ui/wording.hpp"

#include "lightpack/scene_assets.hpp"
#include "lightpack/scene_io.hpp"

#include <cstdio>
#include <memory>

namespace lightpack::cli {

namespace {
struct ValidateArgs {
  std::string scene;
  bool strict = false;
};
}  // namespace

std::function<int()> addValidate(CLI::App& app) {
  auto args = std::make_shared<ValidateArgs>();
  CLI::App* command = app.add_subcommand("validate", "Check a scene file and its meshes and textures "
                                                     "(the format: docs/scene-format.md)");
  command->add_option("scene", args->scene, "Scene file (.json, .gltf or .glb)")->required();
  command->add_flag("--strict", args->strict, "Treat warnings (likely mistakes such as radians for degrees) as errors");
  return [args]() {
    // The scene file's problems first; its meshes and textures are checked once it is valid.
    const LoadedScene loaded = loadSceneFile(args->scene);
    for (const std::string& warning : loaded.warnings) std::printf("warning: %s\n", warning.c_str());
    if (args->strict && !loaded.warnings.empty()) {
      std::fprintf(stderr, "lightpack validate: %s: %s, and --strict makes them errors\n", args->scene.c_str(),
                   ui::count(loaded.warnings.size(), "warning").c_str());
      return kBadInput;
    }
    std::printf("%s: OK (%s, %s, %s)\n", args->scene.c_str(), ui::count(loaded.scene.lights.size(), "light").c_str(),
                ui::count(loaded.scene.materials.size(), "material").c_str(),
                ui::count(loaded.scene.objects.size(), "object").c_str());
    return kSuccess;
  };
}

}  // namespace lightpack::cli
