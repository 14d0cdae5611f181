// Writes every shipped stage file (shaders/*.vert, *.frag), assembled as Program would assemble
// it, into DIR/TARGET/VARIANT/, so that glslangValidator can check it: for the desktop (GLSL 3.30)
// and for WebGL 2 (GLSL ES 3.00, whose stricter rules the desktop compiler would not enforce),
// each with the define sets the renderers compile (MAX_LIGHTS injected in all). Multisample
// textures are desktop only (OpenGL ES 3.1): their stage and variants are not written for WebGL 2.
#include "lightpack/gl/shader_library.hpp"
#include "lightpack/packing.hpp"
#include "src/gl/shadow_maps.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {
using Defines = std::vector<std::pair<std::string, std::string>>;

std::vector<std::pair<std::string, Defines>> variants() {
  const std::pair<std::string, std::string> maxLights{"MAX_LIGHTS", std::to_string(lightpack::kDefaultMaxLights)};
  Defines shadows = lightpack::gl::shadowDefines();
  shadows.push_back(maxLights);
  return {{"plain", {maxLights}},
          {"pbr", {maxLights, {"LP_SHADING_PBR", "1"}, {"LP_FALLOFF_GLTF", "1"}}},
          {"counts", {maxLights, {"LP_COUNT_LIGHTS", "1"}}},
          {"early_out", {maxLights, {"LP_EARLY_OUT", "1"}, {"LP_BRUTE_FORCE", "1"}}},
          {"shadows", shadows},
          {"environment", {maxLights, {"LP_ENVIRONMENT", "1"}, {"LP_SHADING_PBR", "1"}}},
          {"environment_blinn_phong", {maxLights, {"LP_ENVIRONMENT", "1"}}},
          {"clearcoat", {maxLights, {"LP_SHADING_PBR", "1"}, {"LP_CLEARCOAT", "1"}}},
          {"specular_textures", {maxLights, {"LP_SHADING_PBR", "1"}, {"LP_SPECULAR_TEXTURES", "1"}}},
          {"extensions_all", {maxLights, {"LP_SHADING_PBR", "1"}, {"LP_CLEARCOAT", "1"}, {"LP_SPECULAR_TEXTURES", "1"},
                              {"LP_ENVIRONMENT", "1"}, {"LP_EARLY_OUT", "1"}}},
          {"multisample", {maxLights, {"LP_MULTISAMPLE", "1"}}},
          {"multisample_average", {maxLights, {"LP_MULTISAMPLE", "1"}, {"LP_RAW_AVERAGE", "1"}}}};
}

bool desktopOnly(const std::string& variant, const std::string& stage) {
  return variant.starts_with("multisample") || stage == "depth_range.frag";
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: dump_shaders DIR\n");
    return 2;
  }
  using lightpack::gl::GlslTarget;
  const auto& library = lightpack::gl::ShaderLibrary::builtin();
  int written = 0;
  for (const auto& [target, targetName] : {std::pair{GlslTarget::Desktop, "desktop"}, std::pair{GlslTarget::WebGL2, "webgl2"}}) {
    for (const auto& [variant, defines] : variants()) {
      const std::filesystem::path dir = std::filesystem::path(argv[1]) / targetName / variant;
      std::filesystem::create_directories(dir);
      for (const std::string& name : library.names()) {
        if (!name.ends_with(".vert") && !name.ends_with(".frag")) continue;
        if (target == GlslTarget::WebGL2 && desktopOnly(variant, name)) continue;
        std::ofstream(dir / name) << lightpack::gl::assemble(library, name, defines, target).text;
        std::printf("%s\n", (dir / name).c_str());
        ++written;
      }
    }
  }
  return written > 0 ? 0 : 1;
}
