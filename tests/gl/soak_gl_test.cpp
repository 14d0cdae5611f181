// Soak: 2,000 frames through the renderer the viewer uses (auto: forward, clustered above 8
// lights) while a light is added, edited or removed every frame and the scene is reloaded every
// 100 frames. Live GL objects return to their starting count after each reload, and resident
// memory grows by less than 5 MiB from frame 200 to frame 2,000.
#include "gl_test.hpp"

#include "lightpack/gl/testing.hpp"

#include "lightpack/gl/objects.hpp"
#include "lightpack/gl/renderer.hpp"
#include "lightpack/scene_assets.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

// AddressSanitizer's quarantine holds freed memory, so resident size says nothing under it.
#if defined(__SANITIZE_ADDRESS__)  // GCC
#define LIGHTPACK_UNDER_ASAN 1
#elif defined(__has_feature)       // clang
#if __has_feature(address_sanitizer)
#define LIGHTPACK_UNDER_ASAN 1
#endif
#endif

namespace lightpack::testing {
namespace {

double residentMiB() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

TEST_F(GLTest, SoakTwoThousandFramesWithEditsAndReloads) {
  const std::string path = std::string(LIGHTPACK_SOURCE_DIR) + "/examples/four-lights.json";
  const int baseline = gl::testing::liveObjectCount();
  std::unique_ptr<gl::Renderer> renderer;
  std::unique_ptr<gl::Framebuffer> target;
  LoadedScene scene;
  gl::RendererKind kind{};
  double rssAt200 = 0, rssAt2000 = 0;
  int reloads = 0, switches = 0;

  for (int frame = 0; frame < 2000; ++frame) {
    if (frame % 100 == 0) {  // reload: everything GL goes, then comes back from the file
      renderer.reset();
      target.reset();
      ASSERT_EQ(gl::testing::liveObjectCount(), baseline) << "GL objects leaked by the renderer before frame " << frame;
      scene = loadSceneFile(path);
      target = std::make_unique<gl::Framebuffer>(glm::ivec2(64, 36));
      ++reloads;
    }
    // One edit a frame, in turn: add, edit, remove (the light count wanders between 1 and 12).
    std::vector<Light>& lights = scene.scene.lights;
    const float t = static_cast<float>(frame);
    switch (frame % 3) {
      case 0:
        if (lights.size() < 12) {
          lights.push_back(Light::spot({std::sin(t), 2, std::cos(t)}, {0, -1, 0.1f}).withOuterAngle(40).withInnerAngle(20)
                               .withAttenuation(1, 0.1f, 0.2f).withColor({0.5f, 0.4f, 1}));
        }
        break;
      case 1: lights[static_cast<std::size_t>(frame) % lights.size()].position.x += 0.01f; break;
      default:
        if (lights.size() > 1 && frame % 2 == 0) lights.erase(lights.begin());
    }
    const gl::RendererKind wanted = gl::rendererKindFor("auto", lights.size());
    if (!renderer || wanted != kind) {
      if (renderer) ++switches;
      renderer = gl::makeRenderer(wanted, scene.scene, scene.assets);
      kind = wanted;
    }
    renderer->setLights(lights);
    target->bind();
    renderer->draw(scene.scene.camera, target->size());
    glFinish();
    if (frame == 199) rssAt200 = residentMiB();
    if (frame == 1999) rssAt2000 = residentMiB();
  }
  renderer.reset();
  target.reset();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  EXPECT_EQ(gl::testing::liveObjectCount(), baseline);
  EXPECT_EQ(reloads, 20);
  EXPECT_GT(switches, 0) << "the soak never crossed the forward / clustered boundary";
  std::printf("soak: 2000 frames, %d reloads, %d renderer switches, resident %.1f MiB at frame 200, %.1f MiB at frame "
              "2000 (+%.2f MiB)\n", reloads, switches, rssAt200, rssAt2000, rssAt2000 - rssAt200);
#ifdef LIGHTPACK_UNDER_ASAN
  std::printf("soak: built with AddressSanitizer, whose quarantine holds freed memory: memory growth not checked\n");
#else
  EXPECT_LT(rssAt2000 - rssAt200, 5.0) << "resident memory grew";
#endif
}

}  // namespace
}  // namespace lightpack::testing
