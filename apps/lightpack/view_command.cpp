// lightpack view SCENE: orbit camera, edit every light live, save back.
#include "cli.hpp"
#include "view/viewer.hpp"

#include <memory>

namespace lightpack::cli {

namespace {
struct ViewArgs {
  view::ViewerOptions viewer;
  ui::ScriptOptions script;
};
}  // namespace

std::function<int()> addView(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* command = app.add_subcommand("view", "Show a scene in a window and edit its lights live");
  command->add_option("scene", args->viewer.scene, "Scene file (.json) or glTF file (.gltf, .glb)")->required();
  addRendererOption(*command, args->viewer.renderer);
  command->add_flag("--save", args->viewer.save, "Save the lights back to SCENE when the window closes (for scripts)");
  command->add_option("--save-as", args->viewer.saveAs, "Save the edited scene to this file when the window closes");
  ui::addScriptOptions(*command, args->script, /*plots=*/false);
  command->add_option("--select", args->viewer.select, "Start with light N selected (its editor open)")->check(CLI::NonNegativeNumber);
  command->add_flag("--shadow-maps", args->viewer.shadowMaps,
                    "Start with the shadow maps' debug view: every layer of the frame's maps over the 3D view");
  ui::addShowOptions(*command, args->viewer.show);
  return [args]() {
    return view::runViewer(args->viewer, args->script);
  };
}

}  // namespace lightpack::cli
