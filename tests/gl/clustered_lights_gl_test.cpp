// gl::ClusteredLights, the public type: LightManager's handles and messages at scale, and
// uploads by ranges, so that changing 10 of 4,096 lights sends those 10 lights' texels.
#include "gl_test.hpp"

#include "lightpack/error.hpp"
#include "lightpack/gl/clustered_lights.hpp"

#include <string>

namespace lightpack::testing {
namespace {

constexpr std::size_t kLightBytes = 64;  // four RGBA32F texels

Light pointAt(float x, float z) { return Light::point({x, 0.5f, z}).withAttenuation(1, 0, 1).withRange(2); }

const FrameView kView = FrameView::of(Camera{}, {320, 180});

TEST_F(GLTest, ChangingTenOfFourThousandLightsUploadsTenLights) {
  gl::ClusteredLights lights;
  std::vector<LightHandle> handles;
  for (int i = 0; i < 4096; ++i) handles.push_back(lights.add(pointAt(static_cast<float>(i % 64) - 32, static_cast<float>(i / 64) - 32)));
  lights.prepareFrame(kView, {320, 180});
  EXPECT_GE(lights.lightBytesUploaded(), 4096 * kLightBytes) << "the first frame uploads every light";

  lights.prepareFrame(kView, {320, 180});
  EXPECT_EQ(lights.lightBytesUploaded(), 0u) << "nothing changed";

  for (const int i : {1, 2, 500, 1024, 2047, 2048, 3000, 3001, 3002, 4095}) {  // runs and singles
    Light brighter = lights.get(handles[i]);
    lights.update(handles[i], brighter.withIntensity(2));
  }
  lights.prepareFrame(kView, {320, 180});
  EXPECT_EQ(lights.lightBytesUploaded(), 10 * kLightBytes);

  lights.update(handles[5], lights.get(handles[5]));  // the same light again: nothing to send
  lights.prepareFrame(kView, {320, 180});
  EXPECT_EQ(lights.lightBytesUploaded(), 0u);

  lights.remove(handles[7]);
  const LightHandle again = lights.add(pointAt(100, 100));  // takes the freed slot
  EXPECT_EQ(again.slot, handles[7].slot);
  lights.prepareFrame(kView, {320, 180});
  EXPECT_EQ(lights.lightBytesUploaded(), kLightBytes);
  EXPECT_EQ(lights.size(), 4096);
}

TEST_F(GLTest, ClusteredLightsNameTheLightAndCatchStaleHandles) {
  gl::ClusteredLights lights;
  for (int i = 0; i < 3; ++i) lights.add(pointAt(0, static_cast<float>(i)));
  try {
    lights.add(Light::spot({0, 1, 0}, {0, -1, 0}).withOuterAngle(20).withInnerAngle(30));
    FAIL() << "an invalid light was added";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("light 3: innerAngle 30° is larger than outerAngle 20°"), std::string::npos)
        << e.what();
  }
  const LightHandle h = lights.add(pointAt(1, 1));
  lights.remove(h);
  EXPECT_FALSE(lights.contains(h));
  try {
    lights.update(h, pointAt(2, 2));
    FAIL() << "a stale handle edited a light";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("ClusteredLights::update: stale handle (slot 3, generation 1)"),
              std::string::npos) << e.what();
  }
  // setLights replaces everything: earlier handles go stale.
  const LightHandle kept = lights.add(pointAt(3, 3));
  const std::vector<Light> two = {pointAt(0, 0), pointAt(1, 0)};
  lights.setLights(two);
  EXPECT_FALSE(lights.contains(kept));
  EXPECT_EQ(lights.size(), 2);
}

}  // namespace
}  // namespace lightpack::testing
