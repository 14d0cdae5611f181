// lightpack explore attenuation|spotlight: the lecture's two interactive tools.
#include "cli.hpp"
#include "explore/explorers.hpp"

#include <memory>

namespace lightpack::cli {

std::function<int()> addExplore(CLI::App& app) {
  auto tool = std::make_shared<std::string>();
  auto script = std::make_shared<ui::ScriptOptions>();
  CLI::App* command = app.add_subcommand("explore", "The lecture's attenuation and spotlight explorers (a window)");
  command->add_option("tool", *tool, "attenuation or spotlight")->required()->check(CLI::IsMember({"attenuation", "spotlight"}));
  ui::addScriptOptions(*command, *script, /*plots=*/true);
  return [tool, script]() {
    return *tool == "attenuation" ? explore::runAttenuationExplorer(*script) : explore::runSpotlightExplorer(*script);
  };
}

}  // namespace lightpack::cli
