// lightpack: the command line (docs/command-line.md). Each subcommand lives in its own file.
#include "cli.hpp"

#include <cstdio>

int main(int argc, char** argv) {
  using namespace lightpack::cli;
  CLI::App app{"lightpack: real-time multi-light shading with OpenGL", "lightpack"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "lightpack " LIGHTPACK_VERSION);
  std::vector<std::pair<CLI::App*, std::function<int()>>> commands;
  auto add = [&](std::function<int()> (*adder)(CLI::App&)) {
    const std::size_t before = app.get_subcommands({}).size();
    auto run = adder(app);
    commands.emplace_back(app.get_subcommands({})[before], std::move(run));
  };
  add(addRender);
  add(addValidate);
  add(addInfo);
  add(addBench);
  add(addExplore);
  add(addView);
  add(addConvert);
  add(addAssignment);
  const auto known = [&](const std::string& name) {
    for (const auto& [command, run] : commands) {
      if (command->get_name() == name) return true;
    }
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {
    std::fprintf(stderr, "lightpack: \"%s\" is not a command (render, validate, view, explore, convert, info, bench, assignment); see lightpack --help\n", argv[1]);
    return kUsage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and a hint
    return kUsage;
  }
  for (auto& [command, run] : commands) {
    if (command->parsed()) return runGuarded(command->get_name(), run);
  }
  return kUsage;
}
