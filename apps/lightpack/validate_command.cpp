// lightpack validate SCENE [--strict]: print every problem, exit 1 if there is any; warnings for
// values that are valid but probably a mistake, errors with --strict.
#include "cli.hpp"
#include "ui/wording.hpp"

#include "lightpack/gltf.hpp"
#include "lightpack/mesh.hpp"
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

// Which material each object with a glTF mesh is drawn with: the file's own, piece by piece, or
// the scene's for every piece (docs/scene-format.md#objects).
void printGltfMeshMaterials(const LoadedScene& loaded) {
  for (std::size_t i = 0; i < loaded.scene.objects.size(); ++i) {
    const SceneObject& object = loaded.scene.objects[i];
    if (!isGltfPath(object.mesh) || isBuiltinMesh(object.mesh)) continue;
    const auto parts = loaded.assets.meshParts.find(object.mesh);
    if (object.material.empty() && parts != loaded.assets.meshParts.end()) {
      std::printf("objects[%zu]: %s with its own materials (%s)\n", i, object.mesh.c_str(),
                  ui::count(parts->second.size(), "piece").c_str());
    } else {
      std::printf("objects[%zu]: %s with the scene's material \"%s\" for every piece\n", i, object.mesh.c_str(),
                  object.material.c_str());
    }
  }
}

}  // namespace

std::function<int()> addValidate(CLI::App& app) {
  auto args = std::make_shared<ValidateArgs>();
  CLI::App* command = app.add_subcommand("validate", "Check a scene file and its meshes and textures "
                                                     "(the format: docs/scene-format.md)");
  command->add_option("scene", args->scene, "Scene file (.json, .gltf or .glb)")->required();
  command->add_flag("--strict", args->strict, "Treat warnings (likely mistakes such as radians for degrees) as errors");
  return [args]() {
    // Every problem and every warning in one run: the values, the files they name, the warnings.
    const SceneCheck check = checkSceneFile(args->scene);
    for (const std::string& problem : check.problems) std::fprintf(stderr, "%s\n", problem.c_str());
    for (const std::string& warning : check.warnings) std::printf("warning: %s\n", warning.c_str());
    if (!check.problems.empty()) return kBadInput;
    if (args->strict && !check.warnings.empty()) {
      std::fprintf(stderr, "lightpack validate: %s: %s, and --strict makes them errors\n", args->scene.c_str(),
                   ui::count(check.warnings.size(), "warning").c_str());
      return kBadInput;
    }
    const LoadedScene& loaded = *check.loaded;
    std::printf("%s: OK (%s, %s, %s)\n", args->scene.c_str(), ui::count(loaded.scene.lights.size(), "light").c_str(),
                ui::count(loaded.scene.materials.size(), "material").c_str(),
                ui::count(loaded.scene.objects.size(), "object").c_str());
    printGltfMeshMaterials(loaded);
    return kSuccess;
  };
}

}  // namespace lightpack::cli
