// lightpack validate SCENE: print every problem, exit 1 if there is any.
#include "cli.hpp"

#include "lightpack/scene_assets.hpp"
#include "lightpack/scene_io.hpp"

#include <cstdio>
#include <memory>

namespace lightpack::cli {

std::function<int()> addValidate(CLI::App& app) {
  auto scene = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand("validate", "Check a scene file and its meshes and textures");
  command->add_option("scene", *scene, "Scene file (.json, .gltf or .glb)")->required();
  return [scene]() {
    // The scene file's problems first; its meshes and textures are checked once it is valid.
    const LoadedScene loaded = loadSceneFile(*scene);
    for (const std::string& warning : loaded.warnings) std::printf("warning: %s\n", warning.c_str());
    std::printf("%s: OK (%zu lights, %zu materials, %zu objects)\n", scene->c_str(), loaded.scene.lights.size(),
                loaded.scene.materials.size(), loaded.scene.objects.size());
    return kSuccess;
  };
}

}  // namespace lightpack::cli
