// Lifetime mistakes with GL objects report, never abort: making one with no current context
// throws lightpack::Error with a message that says what to do; destroying one after its context
// logs once per kind and leaves the process running. Each test runs in its own process (ctest
// runs gtest cases one by one), so creating and destroying contexts here touches no other test.
#include "test_support.hpp"
#include "lightpack/error.hpp"
#include "lightpack/gl/context.hpp"
#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/program.hpp"
#include "lightpack/gl/testing.hpp"
#include "lightpack/log.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

namespace lightpack {
namespace {

using test_support::errorOf;

gl::ProgramSources presentSources() {
  gl::ProgramSources sources;
  sources.vertex = "present.vert";
  sources.fragment = "present.frag";
  return sources;
}

// "No OpenGL" is a lightpack::Error too (an embedder catching those sees it), of its own kind.
TEST(GlLifetime, NoUsableContextIsALightpackErrorOfItsOwnKind) {
  ::setenv("MESA_GL_VERSION_OVERRIDE", "3.1", 1);  // this process only (ctest runs each case alone)
  bool ofItsKind = false;
  const std::string message = errorOf([&] {
    try {
      auto context = gl::createHeadlessContext();
    } catch (const gl::ContextError&) {
      ofItsKind = true;
      throw;
    }
  });
  EXPECT_TRUE(ofItsKind);
  EXPECT_NE(message.find("OpenGL 3.3 core"), std::string::npos) << message;
}

TEST(GlLifetime, ObjectsAndProgramsMadeBeforeAnyContextThrowSayingWhatToDo) {
  const std::string buffer = errorOf([] { gl::Buffer b; });
  EXPECT_NE(buffer.find("making a buffer needs a current OpenGL context"), std::string::npos) << buffer;
  EXPECT_NE(buffer.find("createHeadlessContext()"), std::string::npos) << buffer;
  const std::string framebuffer = errorOf([] { gl::Framebuffer f({8, 8}); });
  EXPECT_NE(framebuffer.find("making a framebuffer needs a current OpenGL context"), std::string::npos) << framebuffer;
  const std::string program = errorOf([] { gl::Program p(presentSources()); });
  EXPECT_NE(program.find("making a Program needs a current OpenGL context"), std::string::npos) << program;
  EXPECT_EQ(gl::testing::liveObjectCount(), 0);
}

TEST(GlLifetime, ObjectsDestroyedAfterTheirContextLogOncePerKindAndDoNotAbort) {
  std::vector<std::string> warnings;
  const LogSink previous = setLogSink([&](LogLevel, const std::string& m) { warnings.push_back(m); });
  {
    std::vector<gl::Buffer> buffers;
    std::optional<gl::Program> program;
    {
      const auto context = gl::createHeadlessContext();
      buffers.resize(3);
      program.emplace(presentSources());
      EXPECT_EQ(gl::testing::liveObjectCount(), 4);
    }  // the context goes first
    buffers.clear();
    program.reset();
  }
  setLogSink(previous);
  ASSERT_EQ(warnings.size(), 2u) << "one line for the buffers, one for the program";
  EXPECT_NE(warnings[0].find("a buffer outlived its OpenGL context"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("a Program outlived its OpenGL context"), std::string::npos) << warnings[1];
  EXPECT_EQ(gl::testing::liveObjectCount(), 0);
}

TEST(GlLifetime, ObjectsDestroyedWhileTheirContextIsCurrentAreDeletedSilently) {
  std::vector<std::string> warnings;
  const LogSink previous = setLogSink([&](LogLevel, const std::string& m) { warnings.push_back(m); });
  {
    const auto context = gl::createHeadlessContext();
    gl::Buffer buffer;
    gl::Program program(presentSources());
  }
  setLogSink(previous);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  EXPECT_EQ(gl::testing::liveObjectCount(), 0);
}

// Two contexts of one process share EGL's one display: the second going must not end the first
// (before, its eglTerminate did, and the first's next makeCurrent failed with EGL_BAD_DISPLAY;
// the Python module's renderers hit it).
TEST(GlLifetime, AContextOutlivesAnotherOneDestroyedBeforeIt) {
  const auto first = gl::createHeadlessContext();
  gl::createHeadlessContext().reset();
  ASSERT_NO_THROW(first->makeCurrent());
  gl::Program program(presentSources());  // compiles and links: the first context still works
  EXPECT_NE(program.id(), 0u);
  gl::createHeadlessContext();  // and a third after that
  ASSERT_NO_THROW(first->makeCurrent());
}

}  // namespace
}  // namespace lightpack
