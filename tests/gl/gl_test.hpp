// A headless EGL context shared by the GL tests, and a check that no test leaves a GL error.
#pragma once

#include "lightpack/gl/context.hpp"
#include "lightpack/gl/shader_library.hpp"
#include "lightpack/scene_assets.hpp"

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

namespace lightpack::testing {

/// The built-in plane, cube and a sphere of `segments` × `segments / 2` quads, with empty
/// texture arrays: what scenes of built-in meshes need, without files.
SceneAssets builtinMeshAssets(int sphereSegments = 24);

class GLTest : public ::testing::Test {
 public:
  static void SetUpTestSuite();

 protected:
  void SetUp() override;
  void TearDown() override;  // fails the test on a GL error or a KHR_debug error message

  static gl::Context& context() { return *context_; }
  /// The built-in shaders plus tests/gl/shaders/.
  static const gl::ShaderLibrary& testShaders();

 private:
  static std::unique_ptr<gl::Context> context_;
};

}  // namespace lightpack::testing
