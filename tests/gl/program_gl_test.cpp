// Program on llvmpipe: reflection, checked setters, deferred uploads, errors at file and line.
#include "test_support.hpp"
#include "gl_test.hpp"

#include "lightpack/gl/testing.hpp"

#include "lightpack/error.hpp"
#include "lightpack/gl/light_uniforms.hpp"
#include "lightpack/gl/uniform_array_lights.hpp"
#include "lightpack/light_table.hpp"
#include "lightpack/gl/program.hpp"
#include "lightpack/light_manager.hpp"
#include "lightpack/log.hpp"

#include <glm/gtc/type_ptr.hpp>

namespace lightpack::testing {
namespace {

using test_support::errorOf;

using gl::Program;
using gl::ProgramSources;

class ProgramGLTest : public GLTest {
 protected:
  Program reflectionProgram(int maxLights = 8) {
    return Program(ProgramSources{"fullscreen.vert", "reflection.frag",
                                  {{"MAX_LIGHTS", std::to_string(maxLights)}}, &testShaders()});
  }
};

TEST(ShaderLibrary, AMissingFileIsNamedWithItsResolvedPath) {
  gl::ShaderLibrary library;
  try {
    library.addFile("no-such-dir/quad.vert");
    FAIL() << "a missing file was added";
  } catch (const Error& e) {
    const std::string expected =
        (std::filesystem::current_path() / "no-such-dir/quad.vert").lexically_normal().string();
    EXPECT_NE(std::string(e.what()).find("no-such-dir/quad.vert: no such shader file (" + expected + ")"),
              std::string::npos) << e.what();
  }
}

// One source, two targets (docs/web.md#one-gl-two-targets): the library writes the first lines.
TEST(ShaderLibrary, WritesEachTargetsVersionLineAndKeepsAUsersOwn) {
  gl::ShaderLibrary library;
  library.add("plain.frag", "out vec4 c;\nvoid main() { c = vec4(1.0); }\n");
  library.add("own.frag", "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n");
  library.add("newer.frag", "#version 410 core\nvoid main() {}\n");
  using gl::GlslTarget;
  const auto desktop = gl::assemble(library, "plain.frag", {{"A", "1"}}, GlslTarget::Desktop);
  // Constants shared with C++ first (the texel tables' row length), then the program's defines.
  EXPECT_TRUE(desktop.text.starts_with("#version 330 core\n#define LP_TEXEL_ROW_BITS 10\n#define A 1\n")) << desktop.text;
  EXPECT_EQ(desktop.version, "330 core");
  const auto web = gl::assemble(library, "plain.frag", {}, GlslTarget::WebGL2);
  EXPECT_TRUE(web.text.starts_with("#version 300 es\nprecision highp float;\nprecision highp int;\n")) << web.text;
  for (const char* line : {"precision highp sampler2DArrayShadow;", "precision highp usampler2D;", "#define LP_TEXEL_TABLES_2D 1",
                           "#define LP_TEXEL_ROW_BITS 10"}) {
    EXPECT_NE(web.text.find(line), std::string::npos) << line;
  }
  EXPECT_EQ(web.version, "300 es");
  // Line 2 of the file is still line 2 for the compiler's messages (#line before the file's text).
  EXPECT_NE(web.text.find("#line 1 0\nout vec4 c;"), std::string::npos) << web.text;
  EXPECT_NE(gl::assemble(library, "own.frag", {}, GlslTarget::WebGL2).text.find("#line 2 0\nout vec4 c;"), std::string::npos);
  EXPECT_TRUE(gl::assemble(library, "own.frag", {}, GlslTarget::WebGL2).text.starts_with("#version 300 es\n"));
  EXPECT_TRUE(gl::assemble(library, "newer.frag", {}, GlslTarget::Desktop).text.starts_with("#version 410 core\n"));
  try {
    gl::assemble(library, "newer.frag", {}, GlslTarget::WebGL2);
    FAIL() << "#version 410 core was assembled for WebGL 2";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("newer.frag:1: #version 410 core cannot be compiled for WebGL 2"), std::string::npos) << e.what();
  }
}

TEST_F(ProgramGLTest, ArraysAnswerToBothNames) {
  Program program = reflectionProgram();
  for (const char* name : {"lightPositions", "lightColors", "spotlightDirections", "lightAttenuations"}) {
    const gl::UniformInfo* plain = program.uniform(name);
    ASSERT_NE(plain, nullptr) << name;
    EXPECT_EQ(program.uniform(std::string(name) + "[0]"), plain) << name;
    EXPECT_EQ(plain->type, static_cast<GLenum>(GL_FLOAT_VEC4));
    EXPECT_EQ(plain->size, 8);
    EXPECT_TRUE(plain->isArray);
  }
  const gl::UniformInfo* count = program.uniform("lightCount");
  ASSERT_NE(count, nullptr);
  EXPECT_EQ(count->type, static_cast<GLenum>(GL_INT));
  EXPECT_FALSE(count->isArray);
}

// The one table of a light's fields (packing.hpp) is what the linked shader declares: every row
// an active vec4 array of MAX_LIGHTS, and no other such array.
TEST_F(ProgramGLTest, TheShadersLightArraysAreTheRowsOfTheFieldTable) {
  Program program = reflectionProgram();
  for (const LightArrayField& f : kLightArrayFields) {
    const gl::UniformInfo* info = program.uniform(f.uniformName);
    ASSERT_NE(info, nullptr) << f.uniformName;
    EXPECT_EQ(info->size, 8) << f.uniformName;
  }
  int lightArrays = 0;
  for (const gl::UniformInfo& u : program.uniforms()) lightArrays += u.isArray && u.type == GL_FLOAT_VEC4 && u.size == 8;
  EXPECT_EQ(lightArrays, kLightArrayCount);
}

// One reader, one table, two programs: each program gets every element the first time, then only
// the changed array (one glUniform call), and nothing when nothing changed.
TEST_F(ProgramGLTest, OneUniformArrayReaderFeedsEveryProgramOnlyWhatChanged) {
  LightTable table;
  const LightHandle lamp = table.add(Light::point({0, 1, 0}));
  table.add(Light::directional({0, -1, 0}));
  gl::UniformArrayLights uniforms(8);
  Program a = reflectionProgram(), b = reflectionProgram();
  auto feed = [&](Program& p) {
    const long before = gl::testing::uploadCalls(p);
    uniforms.setUniforms(table, p);
    p.updateUniforms();
    return gl::testing::uploadCalls(p) - before;
  };
  EXPECT_EQ(feed(a), kLightArrayCount + 1);  // four arrays and lightCount
  EXPECT_EQ(feed(b), kLightArrayCount + 1);
  EXPECT_EQ(feed(a), 0);
  Light brighter = table.get(lamp);
  table.update(lamp, brighter.withIntensity(3));
  EXPECT_EQ(feed(a), 1);
  EXPECT_EQ(feed(b), 1);
  EXPECT_EQ(feed(b), 0);
  // What GL holds is the table's packed colour.
  glm::vec4 color;
  glGetUniformfv(b.id(), glGetUniformLocation(b.id(), "lightColors[0]"), glm::value_ptr(color));
  EXPECT_EQ(color, table.packed(0).color);
  // An excluded light reads as dark, and the count still covers it.
  const PackedLight sun = table.packed(1);
  long differing = 0;
  for (const LightArrayField& f : kLightArrayFields) differing += sun.*f.member != kDarkLight.*f.member;
  table.exclude(1, true);
  EXPECT_EQ(feed(a), differing);
  EXPECT_GE(differing, 2);  // the colour and the direction at least
  EXPECT_EQ(errorOf([&] {
              gl::UniformArrayLights small(1);
              small.setUniforms(table, a);
            }).find("2 lights, but these uniform arrays hold at most 1"),
            0u);
}

// A slot the count grows over was not sent while it was past the count; a field of it that equals
// the dark light's (a point light's spot axis) never gets a newer version, and must still go up.
TEST_F(ProgramGLTest, SlotsTheCountGrowsOverGoUpWhole) {
  auto glValue = [](const Program& p, const std::string& name) {
    glm::vec4 v;
    glGetUniformfv(p.id(), glGetUniformLocation(p.id(), name.c_str()), glm::value_ptr(v));
    return v;
  };
  LightTable table;
  const Light spot = Light::spot({0, 2, 0}, {0, -1, 0}).withOuterAngle(30);
  std::vector<Light> lights{Light::point({0, 1, 0}), spot};
  table.assign(lights);
  gl::UniformArrayLights uniforms(8);
  Program program = reflectionProgram();
  auto feed = [&] {
    uniforms.setUniforms(table, program);
    program.updateUniforms();
  };
  feed();
  lights.pop_back();  // the spot goes; its slot is past the count, so nothing of it is sent
  table.assign(lights);
  feed();
  lights.push_back(Light::point({3, 1, 0}));  // a point light where the spot was
  table.assign(lights);
  feed();
  for (const LightArrayField& f : kLightArrayFields) {
    EXPECT_EQ(glValue(program, std::string(f.uniformName) + "[1]"), table.packed(1).*f.member) << f.uniformName;
  }
  lights.push_back(Light::point({4, 1, 0}));  // and a slot never sent at all
  table.assign(lights);
  feed();
  EXPECT_EQ(glValue(program, "spotlightDirections[2]"), table.packed(2).spotDirection);
  EXPECT_EQ(glValue(program, "lightPositions[2]"), table.packed(2).position);
}

// A copy of a table is another table to a reader: restoring an older copy is uploaded.
TEST_F(ProgramGLTest, ARestoredCopyOfATableIsUploaded) {
  LightTable table;
  const LightHandle lamp = table.add(Light::point({0, 1, 0}));
  const LightTable saved = table;
  gl::UniformArrayLights uniforms(8);
  Program program = reflectionProgram();
  Light red = table.get(lamp);
  red.color = {1, 0, 0};
  table.update(lamp, red);
  uniforms.setUniforms(table, program);
  program.updateUniforms();
  table = saved;
  uniforms.setUniforms(table, program);
  program.updateUniforms();
  glm::vec4 color;
  glGetUniformfv(program.id(), glGetUniformLocation(program.id(), "lightColors[0]"), glm::value_ptr(color));
  EXPECT_EQ(color, saved.packed(0).color);
}

TEST_F(ProgramGLTest, MaxLightsComesFromTheDefine) {
  Program program = reflectionProgram(3);
  EXPECT_EQ(program.uniform("lightColors")->size, 3);
}

TEST_F(ProgramGLTest, UniformBlockOffsetsFollowStd140) {
  Program program = reflectionProgram();
  ASSERT_EQ(program.uniformBlocks().size(), 1u);
  const gl::UniformBlockInfo& block = program.uniformBlocks()[0];
  EXPECT_EQ(block.name, "Material");
  // std140: vec4 at 0; float at 16; mat4 aligned to 16 -> 32, column stride 16; size 32 + 64.
  ASSERT_EQ(block.members.size(), 3u);
  EXPECT_EQ(block.members[0].name, "tint");
  EXPECT_EQ(block.members[0].offset, 0);
  EXPECT_EQ(block.members[1].name, "gloss");
  EXPECT_EQ(block.members[1].offset, 16);
  EXPECT_EQ(block.members[2].name, "extra");
  EXPECT_EQ(block.members[2].offset, 32);
  EXPECT_EQ(block.members[2].matrixStride, 16);
  EXPECT_EQ(block.dataSize, 96);
}

TEST_F(ProgramGLTest, TypeAndLengthMismatchesAreReported) {
  Program program = reflectionProgram();
  const std::vector<glm::vec4> nine(9);
  EXPECT_EQ(errorOf([&] { program.setUniform("lightColors", nine); }),
            "setUniform: lightColors is vec4[8]; got 9 values");
  const std::vector<glm::vec4> two(2);
  EXPECT_EQ(errorOf([&] { program.setUniform("lightColors", two, 7); }),
            "setUniform: lightColors is vec4[8]; got 2 values starting at element 7");
  EXPECT_EQ(errorOf([&] { program.setUniform("lightCount", 1.5f); }), "setUniform: lightCount is int; got float");
  EXPECT_EQ(errorOf([&] { program.setUniform("eyePos", glm::vec4(1)); }), "setUniform: eyePos is vec3; got vec4");
  EXPECT_EQ(errorOf([&] { program.setUniform("eyePos", glm::vec3(1)); }), "(no error)");
}

TEST_F(ProgramGLTest, UnknownNameIsAnErrorOptimizedOutIsAWarning) {
  Program program = reflectionProgram();
  EXPECT_EQ(errorOf([&] { program.setUniform("lightColours", glm::vec4(1)); }),
            "setUniform: the program has no uniform named lightColours");
  std::vector<std::string> warnings;
  const LogSink previous = setLogSink([&](LogLevel, const std::string& m) { warnings.push_back(m); });
  program.setUniform("unusedButDeclared", 1.0f);
  program.setUniform("unusedButDeclared", 2.0f);  // warned once only
  setLogSink(previous);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("unusedButDeclared is declared but not used"), std::string::npos) << warnings[0];
}

TEST_F(ProgramGLTest, CompileErrorInAnIncludedFileNamesThatFileAndLine) {
  const std::string message =
      errorOf([&] { Program(ProgramSources{"fullscreen.vert", "broken.frag", {}, &testShaders()}); });
  EXPECT_NE(message.find("fragment shader broken.frag (GLSL 330 core) failed to compile"), std::string::npos)
      << message;
  EXPECT_NE(message.find("broken_include.glsl:4:"), std::string::npos) << message;
  EXPECT_NE(message.find("undeclaredThing"), std::string::npos) << message;
  EXPECT_EQ(message.find("broken.frag:4"), std::string::npos) << "blamed the wrong file:\n" << message;
}

TEST_F(ProgramGLTest, MissingIncludeAndMissingMaxLightsAreNamed) {
  gl::ShaderLibrary library = gl::ShaderLibrary::withBuiltins();
  library.add("a.frag", "#version 330 core\n\n#include \"nope.glsl\"\nvoid main() {}\n");
  EXPECT_EQ(errorOf([&] { Program(ProgramSources{"a.frag", "a.frag", {}, &library}); }),
            "a.frag:3: #include \"nope.glsl\": no such shader file");
  const std::string message = errorOf([&] { Program(ProgramSources{"fullscreen.vert", "reflection.frag", {}, &testShaders()}); });
  EXPECT_NE(message.find("lightpack/uniform_array_lights.glsl:4:"), std::string::npos) << message;
  EXPECT_NE(message.find("MAX_LIGHTS must be defined"), std::string::npos) << message;
}

// The files and function names before the layouts were named keep compiling for one release.
TEST_F(ProgramGLTest, TheLayoutsOldIncludeNamesStillCompile) {
  gl::ShaderLibrary library = gl::ShaderLibrary::withBuiltins();
  library.add("old.vert", "void main() { gl_Position = vec4(0.0); }\n");
  library.add("old.frag",
              "#include \"lightpack/lights.glsl\"\n#include \"lightpack/light_buffer.glsl\"\nout vec4 c;\n"
              "void main() {\n  vec3 d = vec3(0.0), s = vec3(0.0);\n"
              "  lp_addBufferLight(d, s, vec3(0.0), vec3(0.0, 1.0, 0.0), vec3(0.0, 0.0, 1.0), 8.0, 0);\n"
              "  c = vec4(d + s + vec3(float(lightCount)), 1.0);\n}\n");
  EXPECT_EQ(errorOf([&] { Program(ProgramSources{"old.vert", "old.frag", {{"MAX_LIGHTS", "4"}}, &library}); }),
            "(no error)");
}

TEST_F(ProgramGLTest, UniformBudgetErrorNamesTheBudgetAndTheClusteredPath) {
  GLint budget = 0;
  glGetIntegerv(GL_MAX_FRAGMENT_UNIFORM_VECTORS, &budget);
  const int tooMany = budget / 4 + 1;
  const std::string message = errorOf([&] { gl::checkUniformBudget(tooMany); });
  EXPECT_NE(message.find("GL_MAX_FRAGMENT_UNIFORM_VECTORS"), std::string::npos) << message;
  EXPECT_NE(message.find("clustered renderer"), std::string::npos) << message;
  EXPECT_EQ(errorOf([] { gl::checkUniformBudget(8); }), "(no error)");
  // The link-time check counts what the fragment stage really uses.
  Program program = reflectionProgram();
  EXPECT_GE(program.fragmentUniformVectors(), gl::uniformArrayVectors(8));
  EXPECT_LE(program.fragmentUniformVectors(), budget);
}

TEST_F(ProgramGLTest, DeferredUpdatesUploadOnlyWhatChanged) {
  LightManager lights;
  Program program = reflectionProgram(lights.capacity());
  program.setUniform("eyePos", glm::vec3(0, 1, 0));
  lights.add(Light::point({0, 2, 0}));
  const LightHandle second = lights.add(Light::point({1, 2, 0}));
  gl::setLightUniforms(lights, program);
  const int firstUpload = program.updateUniforms();
  EXPECT_EQ(firstUpload, 6);  // eyePos, lightCount and the four arrays

  EXPECT_EQ(program.updateUniforms(), 0) << "nothing changed, nothing uploaded";
  gl::setLightUniforms(lights, program);
  EXPECT_EQ(program.updateUniforms(), 0) << "the manager had nothing new either";

  lights.update(second, Light::point({1, 2, 0}).withColor({1, 0, 0}));
  gl::setLightUniforms(lights, program);
  EXPECT_EQ(program.updateUniforms(), 1) << "only lightColors";

  // The upload reached GL: read element 1 of lightColors back.
  glm::vec4 stored{};
  glGetUniformfv(program.id(), glGetUniformLocation(program.id(), "lightColors[1]"), glm::value_ptr(stored));
  EXPECT_EQ(stored, glm::vec4(1, 0, 0, -1));
  glGetUniformfv(program.id(), glGetUniformLocation(program.id(), "lightPositions[0]"), glm::value_ptr(stored));
  EXPECT_EQ(stored, glm::vec4(0, 2, 0, 1));
  GLint count = 0;
  glGetUniformiv(program.id(), program.uniform("lightCount")->location, &count);
  EXPECT_EQ(count, 2);
  EXPECT_EQ(gl::testing::uploadCalls(program), 7) << "the test hook: 6 calls, then 0, 0, then 1";
}

TEST_F(ProgramGLTest, ProgramsAreMoveOnlyAndFreedOnce) {
  const int before = gl::testing::liveObjectCount();
  {
    Program a = reflectionProgram();
    EXPECT_EQ(gl::testing::liveObjectCount(), before + 1);
    Program b = std::move(a);
    EXPECT_EQ(a.id(), 0u);
    EXPECT_NE(b.id(), 0u);
    EXPECT_TRUE(glIsProgram(b.id()));
    EXPECT_EQ(gl::testing::liveObjectCount(), before + 1);
  }
  EXPECT_EQ(gl::testing::liveObjectCount(), before);
  static_assert(!std::is_copy_constructible_v<Program>);
}

}  // namespace
}  // namespace lightpack::testing
