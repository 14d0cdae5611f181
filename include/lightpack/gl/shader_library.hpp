// GLSL sources by name, for Program and for `#include "name"`. The built-in library holds the
// files under shaders/, embedded into lightpack at build time; a user adds their own files and
// includes lightpack's ("lightpack/lighting.glsl") from them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace lightpack::gl {

/// The largest shader file addFile() reads (a GLSL file is kilobytes; this stops a wrong path).
inline constexpr std::uintmax_t kMaxShaderFileBytes = 16u << 20;

class ShaderLibrary {
 public:
  /// lightpack's own shaders (shaders/ in the source tree).
  static const ShaderLibrary& builtin();

  /// A library that starts with the built-in files, so user shaders can include them.
  static ShaderLibrary withBuiltins() { return builtin(); }

  void add(std::string name, std::string source);
  /// Adds a file from disk under `name` (default: its file name). lightpack::Error names the file
  /// and, for a relative path, where it was looked for.
  void addFile(const std::filesystem::path& path, std::string name = {});
  /// The source of `name`, or nullptr.
  const std::string* find(std::string_view name) const;
  std::vector<std::string> names() const;

 private:
  std::map<std::string, std::string, std::less<>> files_;
};

/// A stage source after `#include`s and `#define`s were resolved, with `#line L S` directives so
/// that compiler messages can be mapped back: source string S is files[S], and line L is
/// S * 100000 + the line in that file (so a driver that drops S still names the file).
struct AssembledSource {
  std::string text;
  std::vector<std::string> files;
  std::string version;  ///< the #version line's profile, e.g. "330 core" or "300 es"
};

/// The GLSL dialect a stage is assembled for: GLSL 3.30 core (desktop OpenGL 3.3) or GLSL ES 3.00
/// (WebGL 2, the web build). One source serves both; only the first lines differ.
enum class GlslTarget { Desktop, WebGL2 };
/// The target this build of lightpack compiles for (WebGL2 under emscripten).
GlslTarget nativeGlslTarget();
/// The lines a stage starts with for `target`: "#version 330 core", or "#version 300 es" and
/// highp precision statements for float, int and every sampler type lightpack uses, and
/// LP_TEXEL_TABLES_2D (texel tables in 2D textures: gl::TexelLayout::Rows2D).
std::string glslHeader(GlslTarget target);

/// Resolves `name` from `library`: the target's header first (glslHeader; a stage file's own
/// `#version 330 core` line is kept on the desktop and replaced for WebGL 2), then the `defines`
/// (NAME VALUE pairs, in order), then the file with every `#include "x"` expanded (recursively,
/// each file at most once, cycles and missing files rejected with file and line).
AssembledSource assemble(const ShaderLibrary& library, std::string_view name,
                         const std::vector<std::pair<std::string, std::string>>& defines,
                         GlslTarget target = nativeGlslTarget());

/// Rewrites a driver's compile log ("0:12(5): error: ..." from Mesa, "0(12) : error ..." from
/// NVIDIA, "ERROR: 0:12: ..." from AMD and glslang) so that each location names the file.
std::string mapCompileLog(const std::string& log, const std::vector<std::string>& files);

}  // namespace lightpack::gl
