// Writes every shipped stage file (shaders/*.vert, *.frag), assembled as Program would assemble
// it (includes resolved, MAX_LIGHTS injected), into DIR, so that glslangValidator can check it.
#include "lightpack/gl/shader_library.hpp"
#include "lightpack/packing.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: dump_shaders DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  const auto& library = lightpack::gl::ShaderLibrary::builtin();
  int written = 0;
  for (const std::string& name : library.names()) {
    if (!name.ends_with(".vert") && !name.ends_with(".frag")) continue;
    const auto source = lightpack::gl::assemble(
        library, name, {{"MAX_LIGHTS", std::to_string(lightpack::kDefaultMaxLights)}});
    std::ofstream(dir / name) << source.text;
    std::printf("%s\n", (dir / name).c_str());
    ++written;
  }
  return written > 0 ? 0 : 1;
}
