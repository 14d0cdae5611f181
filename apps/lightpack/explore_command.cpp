// lightpack explore attenuation|spotlight: the lecture's two interactive tools.
#include "cli.hpp"
#include "explore/attenuation_model.hpp"
#include "explore/explorers.hpp"
#include "explore/spotlight_model.hpp"

#include <memory>

namespace lightpack::cli {

std::function<int()> addExplore(CLI::App& app) {
  auto tool = std::make_shared<std::string>();
  auto script = std::make_shared<ui::ScriptOptions>();
  CLI::App* command = app.add_subcommand("explore", "The lecture's attenuation and spotlight explorers (a window)");
  command->add_option("tool", *tool, "attenuation or spotlight")->required()->check(CLI::IsMember({"attenuation", "spotlight"}));
  ui::addScriptOptions(*command, *script, /*plots=*/true);
  auto joined = [](const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
  };
  command->footer("--set controls, attenuation: " + joined(explore::attenuation::controlNames()) +
                  "\n--set controls, spotlight: " + joined(explore::spotlight::controlNames()));
  return [tool, script]() {
    return *tool == "attenuation" ? explore::runAttenuationExplorer(*script) : explore::runSpotlightExplorer(*script);
  };
}

}  // namespace lightpack::cli
