// lightpack convert SCENE.json OUT.gltf|OUT.glb [--embed] [--variant NAME]: a scene as glTF 2.0 with
// KHR_lights_punctual, for other tools; warns about what glTF cannot express.
#include "cli.hpp"
#include "ui/show_options.hpp"
#include "ui/wording.hpp"

#include "lightpack/error.hpp"
#include "lightpack/gltf.hpp"
#include "lightpack/scene_assets.hpp"

#include <cstdio>
#include <memory>
#include <optional>

namespace lightpack::cli {

namespace {
struct ConvertArgs {
  std::string scene, output;
  bool embed = false;
  std::optional<std::string> variant;
};
}  // namespace

std::function<int()> addConvert(CLI::App& app) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* command = app.add_subcommand("convert", "Write a scene as glTF 2.0 (.gltf or .glb) with KHR_lights_punctual");
  command->add_option("scene", args->scene, "Scene file (.json, .gltf or .glb)")->required();
  command->add_option("output", args->output, "Output: .glb, or .gltf (with OUT.bin beside it unless --embed)")->required();
  command->add_flag("--embed", args->embed, ".gltf: put the buffer in a data URI instead of OUT.bin");
  command->add_option("--variant", args->variant,
                      "Make this material variant (KHR_materials_variants) the file's default; the variants stay");
  return [args]() {
    if (!isGltfPath(args->output)) throw UsageError("output \"" + args->output + "\" must end in .gltf or .glb");
    LoadedScene loaded = loadSceneFile(args->scene);
    if (args->variant) ui::applyVariant(loaded.scene, *args->variant);
    // What the input has that lightpack does not read (and whether it is written back), then what
    // glTF cannot say.
    for (const std::string& warning : loaded.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
    for (const std::string& warning : writeGltf(loaded.scene, loaded.assets, args->output, args->embed)) {
      std::fprintf(stderr, "warning: %s\n", warning.c_str());
    }
    std::printf("wrote %s (%s, %s)\n", args->output.c_str(), ui::count(loaded.scene.lights.size(), "light").c_str(),
                ui::count(loaded.scene.objects.size(), "object").c_str());
    return kSuccess;
  };
}

}  // namespace lightpack::cli
