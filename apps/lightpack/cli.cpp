#include "cli.hpp"

#include "lightpack/error.hpp"
#include "lightpack/gl/context.hpp"
#include "lightpack/gl/renderer.hpp"
#include "lightpack/scene_io.hpp"

#include <cstdio>
#include <regex>

namespace lightpack::cli {

glm::ivec2 parseSize(const std::string& text) {
  static const std::regex pattern(R"(^(\d{1,9})x(\d{1,9})$)");
  std::smatch m;
  if (!std::regex_match(text, m, pattern)) {
    throw UsageError("--size \"" + text + "\" must look like 1280x720");
  }
  const int w = std::stoi(m[1]), h = std::stoi(m[2]);
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide) {
    throw UsageError("--size " + text + " must be 1 to " + std::to_string(kMaxImageSide) + " on a side");
  }
  return {w, h};
}

void addRendererOption(CLI::App& command, std::string& renderer) {
  std::vector<std::string> names(gl::kRendererNames.begin(), gl::kRendererNames.end());
  names.emplace_back("auto");
  command.add_option("--renderer", renderer,
                     "forward (the lecture's uniform arrays), clustered (thousands of lights), bruteforce, or "
                     "auto (forward while the lights fit 8, clustered above)")
      ->check(CLI::IsMember(names))
      ->capture_default_str();
}

void printError(const std::string& command, const std::string& message) {
  std::fprintf(stderr, "lightpack %s: %s\n", command.c_str(), message.c_str());
}

void printBadInput(const std::string& command, const Error& e) {
  // A scene file's problems are printed one a line, each naming its file and place.
  if (const auto* scene = dynamic_cast<const SceneError*>(&e)) {
    for (const std::string& problem : scene->problems()) std::fprintf(stderr, "%s\n", problem.c_str());
  } else {
    printError(command, e.what());
  }
}

int runGuarded(const std::string& command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    printError(command, e.what());
    return kUsage;
  } catch (const gl::ContextError& e) {
    printError(command, std::string("no usable OpenGL: ") + e.what());
    return kNoOpenGL;
  } catch (const Error& e) {
    printBadInput(command, e);
    return kBadInput;
  } catch (const std::bad_alloc&) {
    printError(command, "out of memory");
    return kBadInput;
  }
}

}  // namespace lightpack::cli
