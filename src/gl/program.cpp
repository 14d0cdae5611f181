#include "lightpack/gl/program.hpp"

#include "lightpack/error.hpp"
#include "lightpack/log.hpp"

#include <fmt/format.h>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cstring>
#include <regex>

namespace lightpack::gl {

namespace {

struct TypeFacts {
  GLenum type;
  const char* name;
  int bytes;    // size of one element in the cache
  int vectors;  // vec4 slots one element takes in the uniform budget
};

constexpr TypeFacts kTypes[] = {
    {GL_FLOAT, "float", 4, 1},           {GL_FLOAT_VEC2, "vec2", 8, 1},
    {GL_FLOAT_VEC3, "vec3", 12, 1},      {GL_FLOAT_VEC4, "vec4", 16, 1},
    {GL_INT, "int", 4, 1},               {GL_BOOL, "bool", 4, 1},
    {GL_INT_VEC2, "ivec2", 8, 1},        {GL_INT_VEC3, "ivec3", 12, 1},
    {GL_INT_VEC4, "ivec4", 16, 1},
    {GL_FLOAT_MAT3, "mat3", 36, 3},      {GL_FLOAT_MAT4, "mat4", 64, 4},
    {GL_SAMPLER_2D, "sampler2D", 4, 0},  {GL_SAMPLER_2D_ARRAY, "sampler2DArray", 4, 0},
    {GL_SAMPLER_CUBE, "samplerCube", 4, 0},
#if !defined(__EMSCRIPTEN__)  // buffer and multisample textures (OpenGL ES 3.0 has neither)
    {GL_SAMPLER_2D_MULTISAMPLE, "sampler2DMS", 4, 0},
    {GL_SAMPLER_BUFFER, "samplerBuffer", 4, 0}, {GL_INT_SAMPLER_BUFFER, "isamplerBuffer", 4, 0},
    {GL_UNSIGNED_INT_SAMPLER_BUFFER, "usamplerBuffer", 4, 0},
#endif
    {GL_INT_SAMPLER_2D, "isampler2D", 4, 0}, {GL_UNSIGNED_INT_SAMPLER_2D, "usampler2D", 4, 0},
    {GL_SAMPLER_3D, "sampler3D", 4, 0},  {GL_INT_SAMPLER_3D, "isampler3D", 4, 0},
    {GL_UNSIGNED_INT_SAMPLER_3D, "usampler3D", 4, 0},
    {GL_SAMPLER_2D_ARRAY_SHADOW, "sampler2DArrayShadow", 4, 0},
};

const TypeFacts* facts(GLenum type) {
  for (const TypeFacts& t : kTypes) {
    if (t.type == type) return &t;
  }
  return nullptr;
}

// Integer-valued uniforms: samplers and bools are set with an int.
bool takesInt(GLenum type) {
  const TypeFacts* f = facts(type);
  return type == GL_INT || type == GL_BOOL || (f && f->vectors == 0);
}

std::string describeUniform(const UniformInfo& u) {
  return u.isArray ? fmt::format("{} is {}[{}]", u.name, glslTypeName(u.type), u.size)
                   : fmt::format("{} is {}", u.name, glslTypeName(u.type));
}

const char* stageName(GLenum stage) { return stage == GL_VERTEX_SHADER ? "vertex" : "fragment"; }

GLuint compile(GLenum stage, const AssembledSource& source, const std::string& fileName) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.text.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok) return shader;
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  glDeleteShader(shader);
  log.resize(std::strlen(log.c_str()));
  throw Error(fmt::format("{} shader {} (GLSL {}) failed to compile:\n{}", stageName(stage), fileName,
                          source.version, mapCompileLog(log, source.files)));
}

// Names declared `uniform T a, b[4];` anywhere in `text` (used to tell optimized-out uniforms,
// a warning, from misspelled ones, an error).
void collectDeclared(const std::string& text, std::vector<std::string>& names) {
  static const std::regex declaration(R"(\buniform\s+(?:(?:lowp|mediump|highp)\s+)?\w+\s+([^;{(]+);)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), declaration); it != std::sregex_iterator(); ++it) {
    std::string list = (*it)[1];
    std::size_t start = 0;
    while (start <= list.size()) {
      const std::size_t comma = std::min(list.find(',', start), list.size());
      std::string item = list.substr(start, comma - start);
      item = item.substr(0, item.find('['));
      item.erase(std::remove_if(item.begin(), item.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); }),
                 item.end());
      if (!item.empty()) names.push_back(item);
      start = comma + 1;
    }
  }
}

}  // namespace

const char* glslTypeName(GLenum type) {
  const TypeFacts* f = facts(type);
  return f ? f->name : "an unsupported type";
}

Program::Program(const ProgramSources& sources)
    : context_(detail::requireContext("a Program")), warnUnused_(sources.warnUnused) {
  const ShaderLibrary& library = sources.library ? *sources.library : ShaderLibrary::builtin();
  const AssembledSource vertex = assemble(library, sources.vertex, sources.defines);
  const AssembledSource fragment = assemble(library, sources.fragment, sources.defines);
  collectDeclared(vertex.text, declared_);
  collectDeclared(fragment.text, declared_);

  const GLuint vs = compile(GL_VERTEX_SHADER, vertex, sources.vertex);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, fragment, sources.fragment);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  id_ = glCreateProgram();
  detail::noteCreated();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDetachShader(id_, vs);
  glDetachShader(id_, fs);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetProgramiv(id_, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    glGetProgramInfoLog(id_, length, nullptr, log.data());
    log.resize(std::strlen(log.c_str()));
    release();
    throw Error(fmt::format("program {} + {} (GLSL {}) failed to link:\n{}", sources.vertex, sources.fragment,
                            fragment.version, mapCompileLog(log, fragment.files)));
  }
  reflect();
  static std::uint64_t lastSerial = 0;  // programs are made on the thread of their context
  serial_ = ++lastSerial;

  GLint budget = 0;
  glGetIntegerv(GL_MAX_FRAGMENT_UNIFORM_VECTORS, &budget);
  if (fragmentVectors_ > budget) {
    const int needed = fragmentVectors_;
    release();
    throw Error(fmt::format("program {} + {}: fragment uniforms need {} vec4 but this GL allows {} "
                            "(GL_MAX_FRAGMENT_UNIFORM_VECTORS); lower MAX_LIGHTS or keep the lights in "
                            "texel tables (gl::TexelTableLights or gl::ClusteredLights, or lightpack's "
                            "clustered renderer)",
                            sources.vertex, sources.fragment, needed, budget));
  }
}

Program::~Program() { release(); }

Program::Program(Program&& other) noexcept { *this = std::move(other); }

Program& Program::operator=(Program&& other) noexcept {
  if (this != &other) {
    release();
    id_ = std::exchange(other.id_, 0);
    serial_ = std::exchange(other.serial_, 0);
    context_ = other.context_;
    uniforms_ = std::move(other.uniforms_);
    cache_ = std::move(other.cache_);
    indexOf_ = std::move(other.indexOf_);
    blocks_ = std::move(other.blocks_);
    declared_ = std::move(other.declared_);
    warnedAbout_ = std::move(other.warnedAbout_);
    fragmentVectors_ = other.fragmentVectors_;
    warnUnused_ = other.warnUnused_;
    uploadCalls_ = other.uploadCalls_;
    lightFeeder_ = other.lightFeeder_;
  }
  return *this;
}

void Program::release() {
  if (id_) {
    if (detail::stillCurrent(context_, "a Program")) glDeleteProgram(id_);
    detail::noteDeleted();
    id_ = 0;
  }
}

long testing::uploadCalls(const Program& program) { return program.uploadCalls_; }

void Program::reflect() {
#if !defined(__EMSCRIPTEN__)  // WebGL 2 has no program interface query: every uniform counts as the fragment's
  const bool interfaceQuery = epoxy_gl_version() >= 43 || epoxy_has_gl_extension("GL_ARB_program_interface_query");
#endif
  GLint count = 0, maxLength = 0;
  glGetProgramiv(id_, GL_ACTIVE_UNIFORMS, &count);
  glGetProgramiv(id_, GL_ACTIVE_UNIFORM_MAX_LENGTH, &maxLength);
  std::string buffer(static_cast<std::size_t>(maxLength + 1), '\0');
  for (GLuint i = 0; i < static_cast<GLuint>(count); ++i) {
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(id_, i, maxLength + 1, &length, &size, &type, buffer.data());
    const std::string fullName(buffer.data(), static_cast<std::size_t>(length));
    GLint block = -1;
    glGetActiveUniformsiv(id_, 1, &i, GL_UNIFORM_BLOCK_INDEX, &block);
    if (block != -1) continue;  // listed with its block below

    UniformInfo info;
    info.type = type;
    info.size = size;
    info.location = glGetUniformLocation(id_, fullName.c_str());
    info.name = fullName;
    if (info.name.size() > 3 && info.name.ends_with("[0]")) {
      info.name.resize(info.name.size() - 3);
      info.isArray = true;
    }
#if !defined(__EMSCRIPTEN__)
    if (interfaceQuery) {
      const GLuint resource = glGetProgramResourceIndex(id_, GL_UNIFORM, fullName.c_str());
      const GLenum property = GL_REFERENCED_BY_FRAGMENT_SHADER;
      GLint referenced = 1;
      glGetProgramResourceiv(id_, GL_UNIFORM, resource, 1, &property, 1, nullptr, &referenced);
      info.referencedByFragment = referenced != 0;
    }
#endif
    const TypeFacts* f = facts(type);
    if (info.referencedByFragment) fragmentVectors_ += (f ? f->vectors : 1) * size;
    Cached cached{std::vector<std::byte>(static_cast<std::size_t>((f ? f->bytes : 16) * size)), std::nullopt, {}};
    // Element k's location is not promised to be location + k (GL 3.3 §2.11.4), so each is
    // looked up here, once, for ranged uploads.
    if (info.isArray) {
      cached.elementLocations.push_back(info.location);
      for (int k = 1; k < size; ++k) {
        cached.elementLocations.push_back(glGetUniformLocation(id_, fmt::format("{}[{}]", info.name, k).c_str()));
      }
    }
    indexOf_[info.name] = static_cast<int>(uniforms_.size());
    uniforms_.push_back(info);
    cache_.push_back(std::move(cached));
  }
  reflectBlocks(maxLength);
}

void Program::reflectBlocks(GLint maxLength) {
  std::string buffer(static_cast<std::size_t>(maxLength + 1), '\0');
  GLint blockCount = 0;
  glGetProgramiv(id_, GL_ACTIVE_UNIFORM_BLOCKS, &blockCount);
  for (GLuint b = 0; b < static_cast<GLuint>(blockCount); ++b) {
    UniformBlockInfo block;
    block.index = b;
    GLint nameLength = 0, members = 0;
    glGetActiveUniformBlockiv(id_, b, GL_UNIFORM_BLOCK_NAME_LENGTH, &nameLength);
    glGetActiveUniformBlockiv(id_, b, GL_UNIFORM_BLOCK_DATA_SIZE, &block.dataSize);
    glGetActiveUniformBlockiv(id_, b, GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS, &members);
    std::string name(static_cast<std::size_t>(nameLength + 1), '\0');
    glGetActiveUniformBlockName(id_, b, nameLength + 1, &nameLength, name.data());
    block.name = name.substr(0, static_cast<std::size_t>(nameLength));
    std::vector<GLint> indices(static_cast<std::size_t>(members));
    glGetActiveUniformBlockiv(id_, b, GL_UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES, indices.data());
    for (GLint index : indices) {
      const auto u = static_cast<GLuint>(index);
      UniformBlockMember member;
      GLsizei length = 0;
      glGetActiveUniform(id_, u, maxLength + 1, &length, &member.size, &member.type, buffer.data());
      member.name.assign(buffer.data(), static_cast<std::size_t>(length));
      glGetActiveUniformsiv(id_, 1, &u, GL_UNIFORM_OFFSET, &member.offset);
      glGetActiveUniformsiv(id_, 1, &u, GL_UNIFORM_ARRAY_STRIDE, &member.arrayStride);
      glGetActiveUniformsiv(id_, 1, &u, GL_UNIFORM_MATRIX_STRIDE, &member.matrixStride);
      block.members.push_back(member);
    }
    std::sort(block.members.begin(), block.members.end(),
              [](const auto& a, const auto& c) { return a.offset < c.offset; });
    blocks_.push_back(std::move(block));
  }
}

const UniformInfo* Program::uniform(std::string_view name) const {
  if (name.ends_with("[0]")) name.remove_suffix(3);
  const auto it = indexOf_.find(name);
  return it == indexOf_.end() ? nullptr : &uniforms_[static_cast<std::size_t>(it->second)];
}

UniformSlot Program::slot(std::string_view requested) {
  const std::string_view name = requested.ends_with("[0]") ? requested.substr(0, requested.size() - 3) : requested;
  if (const auto it = indexOf_.find(name); it != indexOf_.end()) return UniformSlot(it->second);
  const bool declared = std::find(declared_.begin(), declared_.end(), name) != declared_.end();
  if (!declared) throw Error(fmt::format("setUniform: the program has no uniform named {}", name));
  if (warnUnused_ && std::find(warnedAbout_.begin(), warnedAbout_.end(), name) == warnedAbout_.end()) {
    warnedAbout_.emplace_back(name);
    logWarning(fmt::format("uniform {} is declared but not used by the shader (optimized out); "
                           "setting it does nothing", name));
  }
  return UniformSlot();
}

void Program::setRaw(UniformSlot slot, GLenum type, const void* data, int count, int first) {
  if (!slot.active()) return;  // optimized out: warned when the slot was resolved
  const auto index = static_cast<std::size_t>(slot.index_);
  const UniformInfo& info = uniforms_.at(index);
  const bool typeMatches = info.type == type || (type == GL_INT && takesInt(info.type));
  if (!typeMatches) {
    throw Error(fmt::format("setUniform: {}; got {}", describeUniform(info), glslTypeName(type)));
  }
  if (first < 0 || first + count > info.size || count < 1) {
    throw Error(first == 0 ? fmt::format("setUniform: {}; got {} value{}", describeUniform(info), count,
                                         count == 1 ? "" : "s")
                           : fmt::format("setUniform: {}; got {} values starting at element {}",
                                         describeUniform(info), count, first));
  }
  Cached& cached = cache_[index];
  const std::size_t element = cached.bytes.size() / static_cast<std::size_t>(info.size);
  std::byte* target = cached.bytes.data() + element * static_cast<std::size_t>(first);
  const std::size_t bytes = element * static_cast<std::size_t>(count);
  if (std::memcmp(target, data, bytes) == 0) return;
  std::memcpy(target, data, bytes);
  markDirty(cached.dirty, first, count);
}

void Program::setUniform(UniformSlot s, float v) { setRaw(s, GL_FLOAT, &v, 1, 0); }
void Program::setUniform(UniformSlot s, int v) { setRaw(s, GL_INT, &v, 1, 0); }
void Program::setUniform(UniformSlot s, glm::ivec3 v) { setRaw(s, GL_INT_VEC3, glm::value_ptr(v), 1, 0); }
void Program::setUniform(UniformSlot s, glm::vec2 v) { setRaw(s, GL_FLOAT_VEC2, glm::value_ptr(v), 1, 0); }
void Program::setUniform(UniformSlot s, glm::vec3 v) { setRaw(s, GL_FLOAT_VEC3, glm::value_ptr(v), 1, 0); }
void Program::setUniform(UniformSlot s, glm::vec4 v) { setRaw(s, GL_FLOAT_VEC4, glm::value_ptr(v), 1, 0); }
void Program::setUniform(UniformSlot s, const glm::mat3& v) { setRaw(s, GL_FLOAT_MAT3, glm::value_ptr(v), 1, 0); }
void Program::setUniform(UniformSlot s, const glm::mat4& v) { setRaw(s, GL_FLOAT_MAT4, glm::value_ptr(v), 1, 0); }
void Program::setUniform(UniformSlot s, std::span<const glm::vec4> v, int first) {
  setRaw(s, GL_FLOAT_VEC4, v.data(), static_cast<int>(v.size()), first);
}
void Program::setUniform(UniformSlot s, std::span<const float> v, int first) {
  setRaw(s, GL_FLOAT, v.data(), static_cast<int>(v.size()), first);
}
void Program::setUniform(UniformSlot s, std::span<const glm::mat4> v, int first) {
  setRaw(s, GL_FLOAT_MAT4, v.data(), static_cast<int>(v.size()), first);
}

void Program::upload(const UniformInfo& u, Cached& cached) {
  const int first = cached.dirty->first;
  const auto count = static_cast<GLsizei>(cached.dirty->count);
  // Loading `count` elements from element `first`'s location fills the following elements
  // too (OpenGL 3.3 §2.11.6, "Loading Uniform Variables").
  const GLint location = u.isArray ? cached.elementLocations[static_cast<std::size_t>(first)] : u.location;
  const std::size_t element = cached.bytes.size() / static_cast<std::size_t>(u.size);
  const void* data = cached.bytes.data() + element * static_cast<std::size_t>(first);
  const auto* f = static_cast<const GLfloat*>(data);
  const auto* n = static_cast<const GLint*>(data);
  switch (u.type) {
    case GL_FLOAT: glUniform1fv(location, count, f); break;
    case GL_FLOAT_VEC2: glUniform2fv(location, count, f); break;
    case GL_FLOAT_VEC3: glUniform3fv(location, count, f); break;
    case GL_FLOAT_VEC4: glUniform4fv(location, count, f); break;
    case GL_FLOAT_MAT3: glUniformMatrix3fv(location, count, GL_FALSE, f); break;
    case GL_FLOAT_MAT4: glUniformMatrix4fv(location, count, GL_FALSE, f); break;
    case GL_INT_VEC2: glUniform2iv(location, count, n); break;
    case GL_INT_VEC3: glUniform3iv(location, count, n); break;
    case GL_INT_VEC4: glUniform4iv(location, count, n); break;
    default: glUniform1iv(location, count, n); break;  // int, bool, samplers
  }
  cached.dirty.reset();
}

int Program::updateUniforms() {
  use();
  int calls = 0;
  for (std::size_t i = 0; i < uniforms_.size(); ++i) {
    if (!cache_[i].dirty) continue;
    upload(uniforms_[i], cache_[i]);
    ++calls;
  }
  uploadCalls_ += calls;
  return calls;
}

}  // namespace lightpack::gl
