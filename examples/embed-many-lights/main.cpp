// A thousand moving lights over your own mesh, in your own shader, through gl::ClusteredLights:
// no lightpack Scene or Renderer. Headless; writes a PNG.
// Usage: embed-many-lights OUT.png [SCENE_DIR]
//   SCENE_DIR: also write the last frame as a lightpack scene (terrain.obj + scene.json), so that
//   `lightpack render SCENE_DIR/scene.json --renderer clustered` can be compared with OUT.png.
#include <lightpack/frame_view.hpp>
#include <lightpack/gl/clustered_lights.hpp>
#include <lightpack/gl/context.hpp>
#include <lightpack/gl/objects.hpp>
#include <lightpack/gl/program.hpp>
#include <lightpack/image_io.hpp>
#include <lightpack/scene_io.hpp>

#include <glm/trigonometric.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <random>
#include <vector>

namespace {

using namespace lightpack;

constexpr int kLights = 1000;
constexpr int kFrames = 8;
constexpr int kGrid = 160;      // quads on a side
constexpr float kHalf = 20.0f;  // the terrain spans [-20, 20]² in x and z
const glm::ivec2 kSize{640, 360};

float height(float x, float z) { return 0.9f * std::sin(0.31f * x) * std::cos(0.27f * z) + 0.35f * std::sin(0.8f * x + 0.5f * z); }

struct Terrain {
  std::vector<glm::vec3> positions, normals;
  std::vector<std::uint32_t> indices;
};

// A height field: positions on a grid, normals from the height's central differences.
Terrain makeTerrain() {
  Terrain t;
  const float step = 2 * kHalf / kGrid, e = 1e-3f;
  for (int j = 0; j <= kGrid; ++j) {
    for (int i = 0; i <= kGrid; ++i) {
      const float x = -kHalf + i * step, z = -kHalf + j * step;
      t.positions.emplace_back(x, height(x, z), z);
      const float dx = (height(x + e, z) - height(x - e, z)) / (2 * e), dz = (height(x, z + e) - height(x, z - e)) / (2 * e);
      t.normals.push_back(glm::normalize(glm::vec3(-dx, 1, -dz)));
    }
  }
  for (int j = 0; j < kGrid; ++j) {
    for (int i = 0; i < kGrid; ++i) {
      const std::uint32_t a = j * (kGrid + 1) + i, b = a + 1, c = a + kGrid + 1, d = c + 1;
      t.indices.insert(t.indices.end(), {a, c, b, b, c, d});  // counter-clockwise seen from above
    }
  }
  return t;
}

// Light i circles its own centre; `frame` says how far round.
Light lightAt(int i, int frame, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0, 1);
  const glm::vec3 centre{(u(rng) * 2 - 1) * kHalf, 0, (u(rng) * 2 - 1) * kHalf};
  const float phase = u(rng) * 6.283f, radius = 0.5f + u(rng);
  const glm::vec3 hue{u(rng), u(rng), u(rng)};
  const float angle = phase + 0.4f * static_cast<float>(frame);
  glm::vec3 p = centre + radius * glm::vec3(std::cos(angle), 0, std::sin(angle));
  p.y = height(p.x, p.z) + 0.6f;
  return Light::point(p).withColor(glm::normalize(hue + 0.2f)).withIntensity(1.5f).withAttenuation(1, 0, 3)
      .withRange(2.5f + static_cast<float>(i % 3));
}

std::vector<Light> lightsAt(int frame) {
  std::mt19937 rng(7);  // the same centres every frame: only the angle moves
  std::vector<Light> lights;
  for (int i = 0; i < kLights; ++i) lights.push_back(lightAt(i, frame, rng));
  return lights;
}

Camera camera() {
  Camera c;
  c.position = {0, 16, 24};
  c.target = {0, 0, 2};
  c.fovY = 50;
  c.near = 0.5f;
  c.far = 80;
  return c;
}

// The last frame as a lightpack scene: the same camera, lights, material and mesh.
void writeScene(const std::filesystem::path& dir, const Terrain& t, const std::vector<Light>& lights, glm::vec3 ambient,
                const Material& material) {
  std::filesystem::create_directories(dir);
  std::ofstream obj(dir / "terrain.obj");
  obj.precision(9);
  for (const glm::vec3& p : t.positions) obj << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
  for (const glm::vec3& n : t.normals) obj << "vn " << n.x << ' ' << n.y << ' ' << n.z << '\n';
  for (std::size_t k = 0; k < t.indices.size(); k += 3) {
    obj << 'f';
    for (int v = 0; v < 3; ++v) obj << ' ' << t.indices[k + v] + 1 << "//" << t.indices[k + v] + 1;
    obj << '\n';
  }
  Scene scene;
  scene.camera = camera();
  scene.ambient = ambient;
  scene.lights = lights;
  scene.materials["ground"].material = material;
  scene.objects.push_back(SceneObject{.mesh = "terrain.obj", .material = "ground"});
  lightpack::writeScene(dir / "scene.json", scene);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: embed-many-lights OUT.png [SCENE_DIR]\n");
    return 2;
  }
  try {
    auto context = gl::createHeadlessContext();
    const Terrain terrain = makeTerrain();
    gl::VertexArray vao;
    gl::Buffer positions, normals, indices;
    vao.bind();
    positions.upload(GL_ARRAY_BUFFER, std::span<const glm::vec3>(terrain.positions));
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(0);
    normals.upload(GL_ARRAY_BUFFER, std::span<const glm::vec3>(terrain.normals));
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(1);
    indices.upload(GL_ELEMENT_ARRAY_BUFFER, std::span<const std::uint32_t>(terrain.indices));

    gl::ClusteredLights lights;  // grows to what this GL's buffer textures hold
    std::vector<LightHandle> handles;
    for (const Light& light : lightsAt(0)) handles.push_back(lights.add(light));

    gl::ShaderLibrary shaders = gl::ShaderLibrary::withBuiltins();
    shaders.addFile(EMBED_SHADER_DIR "/terrain.vert");
    shaders.addFile(EMBED_SHADER_DIR "/terrain.frag");
    gl::Program program({"terrain.vert", "terrain.frag", lights.defines(), &shaders});

    const Material ground = blinnPhong({0.7f, 0.68f, 0.62f}, {0.3f, 0.3f, 0.3f}, 32);
    const glm::vec3 ambient{0.02f, 0.02f, 0.025f};
    const FrameView view = FrameView::of(camera(), kSize);
    gl::Framebuffer target(kSize);
    glEnable(GL_DEPTH_TEST);
    for (int frame = 0; frame < kFrames; ++frame) {
      const std::vector<Light> moved = lightsAt(frame);
      for (int i = 0; i < kLights; ++i) lights.update(handles[i], moved[i]);
      lights.prepareFrame(view, kSize);  // assign to clusters; upload the lights that moved
      program.setUniform("viewProj", view.projection * view.view);
      program.setUniform("eye", view.eye);
      program.setUniform("ambient", ambient);
      program.setUniform("baseColor", ground.baseColor);
      program.setUniform("specularColor", ground.specularColor);
      program.setUniform("shininess", ground.shininess);
      lights.bind(program, 0);
      program.updateUniforms();
      program.use();
      target.bind();
      glViewport(0, 0, kSize.x, kSize.y);
      glClearColor(0, 0, 0, 1);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      vao.bind();
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(terrain.indices.size()), GL_UNSIGNED_INT, nullptr);
      std::printf("frame %d: %zu light bytes uploaded, %zu cluster list entries\n", frame, lights.lightBytesUploaded(),
                  lights.frame().indices.size());
    }
    writeImage(argv[1], target.readImage());
    if (argc == 3) writeScene(argv[2], terrain, lightsAt(kFrames - 1), ambient, ground);
    std::printf("wrote %s: %d lights\n", argv[1], lights.size());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "embed-many-lights: %s\n", e.what());
    return 1;
  }
}
