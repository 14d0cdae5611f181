// lightpack view SCENE: orbit camera, edit every light live, save back.
#include "cli.hpp"
#include "explore/explorers.hpp"
#include "ui/show_options.hpp"

#include <memory>

namespace lightpack::cli {

namespace {
struct ViewArgs {
  std::string scene;
  std::string renderer = "auto";
  std::string saveAs;
  bool save = false;
  bool shadowMaps = false;
  int select = -1;
  ui::ScriptOptions script;
  ui::ShowOptions show;
};
}  // namespace

std::function<int()> addView(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* command = app.add_subcommand("view", "Show a scene in a window and edit its lights live");
  command->add_option("scene", args->scene, "Scene file (.json)")->required();
  addRendererOption(*command, args->renderer);
  command->add_flag("--save", args->save, "Save the lights back to SCENE when the window closes (for scripts)");
  command->add_option("--save-as", args->saveAs, "Save the edited scene to this file when the window closes");
  ui::addScriptOptions(*command, args->script, /*plots=*/false);
  command->add_option("--select", args->select, "Start with light N selected (its editor open)")->check(CLI::NonNegativeNumber);
  command->add_flag("--shadow-maps", args->shadowMaps,
                    "Start with the shadow maps' debug view: every layer of the frame's maps over the 3D view");
  ui::addShowOptions(*command, args->show);
  return [args]() {
    return explore::runViewer({args->scene, args->renderer, args->saveAs, args->save, args->select, args->show,
                               args->shadowMaps},
                              args->script);
  };
}

}  // namespace lightpack::cli
