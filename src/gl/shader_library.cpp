#include "lightpack/file_io.hpp"
#include "lightpack/gl/shader_library.hpp"

#include "lightpack/error.hpp"
#include "lightpack/gl/texel_layout.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <regex>
#include <sstream>

namespace lightpack::gl {

namespace detail {
std::vector<std::pair<std::string, std::string>> embeddedShaders();  // generated at build time
}

const ShaderLibrary& ShaderLibrary::builtin() {
  static const ShaderLibrary library = [] {
    ShaderLibrary l;
    for (auto& [name, source] : detail::embeddedShaders()) l.add(name, source);
    return l;
  }();
  return library;
}

void ShaderLibrary::add(std::string name, std::string source) { files_[std::move(name)] = std::move(source); }

void ShaderLibrary::addFile(const std::filesystem::path& path, std::string name) {
  add(name.empty() ? path.filename().string() : std::move(name), readFileCapped({path, kMaxShaderFileBytes, "shader file"}));
}

const std::string* ShaderLibrary::find(std::string_view name) const {
  const auto it = files_.find(name);
  return it == files_.end() ? nullptr : &it->second;
}

std::vector<std::string> ShaderLibrary::names() const {
  std::vector<std::string> out;
  for (const auto& entry : files_) out.push_back(entry.first);
  return out;
}

namespace {

// Line numbers in the assembled source are file index * kLineBase + line, and the source string
// number is the file index too. Two encodings because Mesa 22.3 reports errors inside
// expressions with source string 0 (seen in tests/gl: "0:4(13): `x' undeclared" for an
// included file) while keeping the line: the line alone still names the file.
constexpr int kLineBase = 100000;

// LP_INCLUDED_LIGHTPACK_PBR_GLSL for "lightpack/pbr.glsl".
std::string includeGuard(const std::string& file) {
  std::string guard = "LP_INCLUDED_";
  for (const char c : file) guard += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::toupper(c)) : '_';
  return guard;
}

struct Assembler {
  const ShaderLibrary& library;
  AssembledSource out;
  std::vector<std::string> stack;  // files being expanded, for cycle detection

  int indexOf(const std::string& file) {
    const auto it = std::find(out.files.begin(), out.files.end(), file);
    if (it != out.files.end()) return static_cast<int>(it - out.files.begin());
    out.files.push_back(file);
    return static_cast<int>(out.files.size() - 1);
  }

  // Appends `name`'s lines from `firstLine` (1-based) on, expanding includes.
  void expand(const std::string& name, const std::string& source, int firstLine) {
    const int index = indexOf(name);
    stack.push_back(name);
    std::istringstream lines(source);
    std::string line;
    int number = 0;
    static const std::regex include(R"re(^\s*#\s*include\s*"([^"]+)"\s*(//.*)?$)re");
    static const std::regex version(R"(^\s*#\s*version\b)");
    out.text += fmt::format("#line {} {}\n", index * kLineBase + firstLine, index);
    while (std::getline(lines, line)) {
      ++number;
      if (number < firstLine) continue;
      if (number >= kLineBase) throw Error(fmt::format("{}: more than {} lines", name, kLineBase - 1));
      std::smatch match;
      if (std::regex_match(line, match, include)) {
        const std::string target = match[1];
        if (std::find(stack.begin(), stack.end(), target) != stack.end()) {
          throw Error(fmt::format("{}:{}: #include \"{}\" is a cycle", name, number, target));
        }
        const std::string* text = library.find(target);
        if (!text) throw Error(fmt::format("{}:{}: #include \"{}\": no such shader file", name, number, target));
        // Each file once per compiled path, by the preprocessor rather than here: an #include
        // inside #ifdef is then expanded only where its branch is taken.
        const std::string guard = includeGuard(target);
        out.text += fmt::format("#ifndef {0}\n#define {0}\n", guard);
        expand(target, *text, 1);
        out.text += "#endif\n";
        out.text += fmt::format("#line {} {}\n", index * kLineBase + number + 1, index);
      } else if (std::regex_search(line, version)) {
        throw Error(fmt::format("{}:{}: #version belongs only on the first line of a stage file", name, number));
      } else {
        out.text += line;
        out.text += '\n';
      }
    }
    stack.pop_back();
  }
};

}  // namespace

GlslTarget nativeGlslTarget() {
#if defined(__EMSCRIPTEN__)
  return GlslTarget::WebGL2;
#else
  return GlslTarget::Desktop;
#endif
}

std::string glslHeader(GlslTarget target) {
  if (target == GlslTarget::Desktop) return "#version 330 core\n";
  // GLSL ES gives float and int a default precision in vertex shaders only, and samplers other
  // than sampler2D / samplerCube none at all (GLSL ES 3.00, section 4.5.4): lightpack computes in
  // highp everywhere, as desktop GLSL does.
  std::string header = "#version 300 es\n";
  for (const char* type : {"float", "int", "sampler2D", "sampler2DArray", "sampler2DArrayShadow", "usampler2D",
                           "isampler2D", "sampler3D", "samplerCube"}) {
    header += fmt::format("precision highp {};\n", type);
  }
  return header + "#define LP_TEXEL_TABLES_2D 1\n";  // no buffer textures (texel_table.glsl)
}

AssembledSource assemble(const ShaderLibrary& library, std::string_view name,
                         const std::vector<std::pair<std::string, std::string>>& defines, GlslTarget target) {
  const std::string* source = library.find(name);
  if (!source) throw Error(fmt::format("no shader file named \"{}\"", name));
  // A stage file's own #version line (a user's file written for 330 core) is kept on the desktop;
  // for WebGL 2 only "330 core" is accepted, and becomes the ES header. lightpack's files have none.
  const std::string first = source->substr(0, source->find('\n'));
  static const std::regex versionLine(R"(^\s*#\s*version\s+(\d+(\s+\w+)?)\s*$)");
  std::smatch match;
  const bool ownVersion = std::regex_match(first, match, versionLine);
  std::string header = glslHeader(target);
  if (ownVersion && target == GlslTarget::Desktop) {
    header = first + "\n";
  } else if (ownVersion && match[1] != "330 core") {
    throw Error(fmt::format("{}:1: #version {} cannot be compiled for WebGL 2 (leave #version out, or write "
                            "330 core: lightpack writes the right line for each target)", name, match[1].str()));
  }
  Assembler assembler{library, {}, {}};
  assembler.out.version = header.substr(9, header.find('\n') - 9);
  // Constants the GLSL shares with C++ come from C++, as MAX_LIGHTS does (texel_table.glsl).
  assembler.out.text = header + fmt::format("#define LP_TEXEL_ROW_BITS {}\n", kTexelTableRowBits);
  for (const auto& [key, value] : defines) assembler.out.text += fmt::format("#define {} {}\n", key, value);
  assembler.expand(std::string(name), *source, ownVersion ? 2 : 1);
  return std::move(assembler.out);
}

std::string mapCompileLog(const std::string& log, const std::vector<std::string>& files) {
  // "file:line" for a reported source string number and line (see kLineBase).
  auto where = [&](const std::string& sourceText, const std::string& lineText) {
    std::size_t source = std::stoul(sourceText);
    unsigned long line = std::stoul(lineText);
    if (line >= static_cast<unsigned long>(kLineBase)) {
      source = line / kLineBase;
      line %= kLineBase;
    }
    const std::string file = source < files.size() ? files[source] : "<source " + sourceText + ">";
    return fmt::format("{}:{}", file, line);
  };
  static const std::regex mesa(R"(^(\d+):(\d+)\((\d+)\): (.*)$)");
  static const std::regex nvidia(R"(^(\d+)\((\d+)\) : (.*)$)");
  static const std::regex amd(R"(^(ERROR|WARNING): (\d+):(\d+): (.*)$)");
  std::istringstream lines(log);
  std::string line, result;
  while (std::getline(lines, line)) {
    std::smatch m;
    if (std::regex_match(line, m, mesa)) {
      line = fmt::format("{}:{}: {}", where(m[1], m[2]), m[3].str(), m[4].str());
    } else if (std::regex_match(line, m, nvidia)) {
      line = fmt::format("{}: {}", where(m[1], m[2]), m[3].str());
    } else if (std::regex_match(line, m, amd)) {
      line = fmt::format("{}: {}: {}", m[1].str(), where(m[2], m[3]), m[4].str());
    }
    if (!line.empty()) result += line + "\n";
  }
  return result;
}

}  // namespace lightpack::gl
