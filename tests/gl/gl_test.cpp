#include "gl_test.hpp"

#include "lightpack/mesh.hpp"
#include "lightpack/texture.hpp"

#include <filesystem>

namespace lightpack::testing {

std::unique_ptr<gl::Context> GLTest::context_;

namespace {
std::vector<std::string> debugErrors;

void GLAPIENTRY onDebugMessage(GLenum source, GLenum type, GLuint, GLenum severity, GLsizei, const GLchar* message,
                               const void*) {
  // Compile errors arrive here too; the tests that plant them check the thrown message instead.
  if (source == GL_DEBUG_SOURCE_SHADER_COMPILER) return;
  if (type == GL_DEBUG_TYPE_ERROR || severity == GL_DEBUG_SEVERITY_HIGH) debugErrors.emplace_back(message);
}
}  // namespace

SceneAssets builtinMeshAssets(int sphereSegments) {
  SceneAssets assets;
  assets.meshes["plane"] = makePlane();
  assets.meshes["sphere"] = makeSphere(sphereSegments, sphereSegments / 2);
  assets.meshes["cube"] = makeCube();
  assets.colorTextures = buildTextureArray({});
  assets.dataTextures = buildTextureArray({}, false);
  return assets;
}

void GLTest::SetUpTestSuite() {
  if (context_) return;
  context_ = gl::createHeadlessContext({.debug = true});
  if (epoxy_gl_version() >= 43 || epoxy_has_gl_extension("GL_KHR_debug")) {
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(onDebugMessage, nullptr);
  }
}

void GLTest::SetUp() {
  context_->makeCurrent();
  debugErrors.clear();
  while (glGetError() != GL_NO_ERROR) {
  }
}

void GLTest::TearDown() {
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "the test left a GL error";
  for (const std::string& message : debugErrors) ADD_FAILURE() << "KHR_debug: " << message;
}

const gl::ShaderLibrary& GLTest::testShaders() {
  static const gl::ShaderLibrary library = [] {
    gl::ShaderLibrary l = gl::ShaderLibrary::withBuiltins();
    for (const auto& entry : std::filesystem::directory_iterator(LIGHTPACK_TEST_SHADER_DIR)) {
      l.addFile(entry.path());
    }
    return l;
  }();
  return library;
}

}  // namespace lightpack::testing
