// Shadows (docs/shadows.md) against an independent CPU reference: rays cast from each pixel's
// surface point to the light through the scene's triangles. Per light type and renderer, on
// examples/shadows.json and two generated scenes, the rendered lit/shadowed classification must
// agree on ≥ 99 % of the pixels farther than 2 px from a shadow (or object) edge. Then no acne (a
// plane facing a light, down to 80° from its normal, is never shadowed), no peter-panning (a
// cube's shadow touches its base within one texel), and the unshadowed pixels keep the
// shadow-less image exactly (which the parity tests hold to the CPU shading reference).
#include "gl_test.hpp"

#include "lightpack/error.hpp"
#include "lightpack/gl/renderer.hpp"
#include "lightpack/log.hpp"
#include "lightpack/mesh.hpp"
#include "lightpack/packing.hpp"
#include "lightpack/scene_io.hpp"
#include "lightpack/shading.hpp"
#include "lightpack/texture.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <optional>
#include <random>

namespace lightpack::testing {
namespace {

constexpr glm::ivec2 kSize{320, 180};


SceneObject object(const std::string& mesh, glm::vec3 position, glm::vec3 scale, float yaw = 0) {
  SceneObject o;
  o.mesh = mesh;
  o.position = position;
  o.scale = scale;
  o.rotation = {0, yaw, 0};
  return o;
}

// --- The reference: a ray caster over the scene's world-space triangles ------------------------

struct Triangle {
  glm::vec3 a, b, c;
  int object;
  glm::vec3 na, nb, nc;  // the vertices' world normals
};

struct Caster {
  struct Object {
    glm::vec3 centre;
    float radius;
    std::vector<Triangle> triangles;
  };
  std::vector<Object> objects;

  Caster(const Scene& scene, const SceneAssets& assets) {
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
      const MeshData& mesh = assets.meshes.at(scene.objects[o].mesh);
      const glm::mat4 world = scene.objects[o].worldMatrix();
      Object object{glm::vec3(0), 0, {}};
      std::vector<glm::vec3> p, n;
      for (const glm::vec3& v : mesh.positions) p.push_back(glm::vec3(world * glm::vec4(v, 1)));
      const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(world));
      for (const glm::vec3& v : mesh.normals) n.push_back(normalMatrix * v);
      for (const glm::vec3& v : p) object.centre += v / static_cast<float>(p.size());
      for (const glm::vec3& v : p) object.radius = std::max(object.radius, glm::length(v - object.centre));
      for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const std::uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
        object.triangles.push_back({p[a], p[b], p[c], static_cast<int>(o), n[a], n[b], n[c]});
      }
      objects.push_back(std::move(object));
    }
  }

  struct Hit {
    float t;
    int object;
    glm::vec3 normal;        // geometric, unit
    glm::vec3 smoothNormal;  // the vertex normals interpolated, as the rasterizer does
  };

  // The nearest hit in (0, tMax) (Möller–Trumbore), both sides of every triangle.
  std::optional<Hit> cast(glm::vec3 origin, glm::vec3 dir, float tMax) const {
    std::optional<Hit> best;
    for (const Object& object : objects) {
      const glm::vec3 oc = object.centre - origin;
      const float along = glm::dot(oc, dir);
      if (glm::dot(oc, oc) - along * along > object.radius * object.radius * 1.0001f + 1e-6f) continue;
      for (const Triangle& tri : object.triangles) {
        const glm::vec3 e1 = tri.b - tri.a, e2 = tri.c - tri.a, p = glm::cross(dir, e2);
        const float det = glm::dot(e1, p);
        if (std::abs(det) < 1e-12f) continue;
        const glm::vec3 s = origin - tri.a;
        const float u = glm::dot(s, p) / det;
        if (u < 0 || u > 1) continue;
        const glm::vec3 q = glm::cross(s, e1);
        const float v = glm::dot(dir, q) / det;
        if (v < 0 || u + v > 1) continue;
        const float t = glm::dot(e2, q) / det;
        if (t > 1e-5f && t < tMax && (!best || t < best->t)) {
          best = Hit{t, tri.object, glm::normalize(glm::cross(e1, e2)), (1 - u - v) * tri.na + u * tri.nb + v * tri.nc};
        }
      }
    }
    return best;
  }
};

// Per pixel (row 0 at the top): 1 lit, 0 shadowed, -1 where the surface faces the light at 87°
// or more (or nothing is seen), -2 where the light does not reach (its k is below 1e-3); and
// the object seen (-1: none).
struct Classes {
  std::vector<int> lit, object;
};

// Calls visit(pixel, origin, dir, hit) for every pixel whose ray through its centre (row 0 at
// the top, as images are) hits the scene.
template <class Visit>
void forEachPrimaryHit(const Scene& scene, const Caster& caster, Visit visit) {
  const FrameView view = FrameView::of(scene.camera, kSize);
  const glm::mat4 toWorld = glm::inverse(view.projection * view.view);
  for (int y = 0; y < kSize.y; ++y) {
    for (int x = 0; x < kSize.x; ++x) {
      const glm::vec2 ndc{(static_cast<float>(x) + 0.5f) / kSize.x * 2 - 1, 1 - (static_cast<float>(y) + 0.5f) / kSize.y * 2};
      const glm::vec4 a = toWorld * glm::vec4(ndc, -1, 1), b = toWorld * glm::vec4(ndc, 1, 1);
      const glm::vec3 origin = glm::vec3(a) / a.w, dir = glm::normalize(glm::vec3(b) / b.w - origin);
      if (const auto hit = caster.cast(origin, dir, 1e30f)) visit(static_cast<std::size_t>(y) * kSize.x + x, origin, dir, *hit);
    }
  }
}

Classes castClasses(const Scene& scene, const SceneAssets& assets, const Light& light) {
  const Caster caster(scene, assets);
  const PackedLight packed = pack(light, 0, scene.lightFalloff);
  Classes out{std::vector<int>(kSize.x * kSize.y, -1), std::vector<int>(kSize.x * kSize.y, -1)};
  forEachPrimaryHit(scene, caster, [&](std::size_t pixel, glm::vec3 origin, glm::vec3 dir, const Caster::Hit& hit) {
    out.object[pixel] = hit.object;
    const glm::vec3 P = origin + dir * hit.t;
    const glm::vec3 N = glm::dot(hit.normal, dir) > 0 ? -hit.normal : hit.normal;
    glm::vec3 L;
    const float k = lightFactor(packed, P, scene.lightFalloff, L);
    if (k < 1e-3f) out.lit[pixel] = -2;
    if (k < 1e-3f || glm::dot(N, L) < 0.05f) return;
    const float distance = light.isPositional() ? glm::length(light.position - P) : 1e30f;
    out.lit[pixel] = caster.cast(P + N * 1e-4f, L, distance) ? 0 : 1;
  });
  return out;
}

// The CPU reference's picture of `scene` with every light unshadowed (src/lights/shading.cpp, the
// function the parity tests hold the GLSL to), at each pixel's primary hit.
std::vector<glm::vec3> referenceImage(const Scene& scene, const SceneAssets& assets) {
  const Caster caster(scene, assets);
  const glm::vec3 eye = FrameView::of(scene.camera, kSize).eye;
  std::vector<PackedLight> lights;
  for (std::size_t i = 0; i < scene.lights.size(); ++i) lights.push_back(pack(scene.lights[i], static_cast<int>(i), scene.lightFalloff));
  std::vector<glm::vec3> out(static_cast<std::size_t>(kSize.x * kSize.y), glm::vec3(0));
  forEachPrimaryHit(scene, caster, [&](std::size_t pixel, glm::vec3 origin, glm::vec3 dir, const Caster::Hit& hit) {
    const Material& material = scene.materials.at(scene.objects[static_cast<std::size_t>(hit.object)].material).material;
    out[pixel] = shade({origin + dir * hit.t, hit.smoothNormal, {1, 1, 1}}, eye, material, scene.ambient, lights, scene.lightFalloff);
  });
  return out;
}

// True when every pixel within `radius` px has the same class and object as (x, y).
bool awayFromEdges(const Classes& c, int x, int y, int radius = 2) {
  const std::size_t centre = static_cast<std::size_t>(y) * kSize.x + x;
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const int nx = x + dx, ny = y + dy;
      if (nx < 0 || ny < 0 || nx >= kSize.x || ny >= kSize.y) return false;
      const std::size_t n = static_cast<std::size_t>(ny) * kSize.x + nx;
      if (c.lit[n] != c.lit[centre] || c.object[n] != c.object[centre]) return false;
    }
  }
  return true;
}

float luminance(const Image& image, std::size_t pixel) {
  const float* p = &image.rgba[pixel * 4];
  return p[0] + p[1] + p[2];
}

// `scene` lit by `light` alone, with and without its shadow.
std::pair<Image, Image> renderWithAndWithout(const Scene& base, const SceneAssets& assets, Light light,
                                             gl::RendererKind kind) {
  Scene scene = base;
  scene.ambient = glm::vec3(0);
  light.shadow = ShadowSettings{};
  scene.lights = {light};
  const Image shadowed = gl::makeRenderer(kind, scene, assets)->render(scene.camera, kSize);
  scene.lights[0].shadow.reset();
  const Image unshadowed = gl::makeRenderer(kind, scene, assets)->render(scene.camera, kSize);
  return {shadowed, unshadowed};
}

struct Agreement {
  int counted = 0, agreed = 0;
  int shadowed = 0, shadowedAgreed = 0;  // of the pixels the reference finds shadowed
  static float ratio(int part, int whole) { return whole ? static_cast<float>(part) / static_cast<float>(whole) : 0.0f; }
};

Agreement agreement(const Scene& scene, const SceneAssets& assets, const Light& light, gl::RendererKind kind) {
  const Classes reference = castClasses(scene, assets, light);
  const auto [shadowed, unshadowed] = renderWithAndWithout(scene, assets, light, kind);
  Agreement a;
  for (int y = 0; y < kSize.y; ++y) {
    for (int x = 0; x < kSize.x; ++x) {
      const std::size_t pixel = static_cast<std::size_t>(y) * kSize.x + x;
      const int expected = reference.lit[pixel];
      if (expected < 0 || !awayFromEdges(reference, x, y) || luminance(unshadowed, pixel) < 1e-4f) continue;
      const int rendered = luminance(shadowed, pixel) > 0.5f * luminance(unshadowed, pixel) ? 1 : 0;
      ++a.counted;
      a.agreed += rendered == expected;
      a.shadowed += expected == 0;
      a.shadowedAgreed += expected == 0 && rendered == 0;
    }
  }
  return a;
}

// A plane with `count` boxes and spheres of random sizes on and above it.
Scene generatedScene(unsigned seed, int count) {
  std::mt19937 rng(seed);
  auto uniform = [&](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); };
  Scene scene;
  scene.camera.position = {uniform(-3, 3), uniform(4, 7), 9};
  scene.camera.target = {0, 0.5f, 0};
  scene.objects.push_back(object("plane", {0, 0, 0}, {16, 1, 12}));
  for (int i = 0; i < count; ++i) {
    const float size = uniform(0.4f, 1.4f);
    const glm::vec3 at{uniform(-4, 4), uniform(0.5f, 2) * size, uniform(-3, 3)};
    scene.objects.push_back(object(i % 2 ? "sphere" : "cube", at, glm::vec3(size), uniform(0, 90)));
  }
  return scene;
}

// One light of each type over the scene's middle.
std::vector<Light> lightsOfEachType(unsigned seed) {
  std::mt19937 rng(seed);
  auto uniform = [&](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); };
  const glm::vec3 spotAt{uniform(-3, 3), uniform(4, 6), uniform(-2, 3)};
  return {Light::directional({uniform(0.6f, 1.2f), -1, uniform(-0.8f, 0.8f)}),
          Light::spot(spotAt, glm::vec3(0, 0, 0) - spotAt).withOuterAngle(45).withInnerAngle(35),
          Light::point({uniform(-2, 2), uniform(2, 3), uniform(-1, 2)}).withAttenuation(1, 0.1f, 0.05f)};
}

struct Case {
  std::string name;
  Scene scene;
  std::vector<Light> lights;
};

std::vector<Case> agreementCases() {
  Scene example = loadScene(std::string(LIGHTPACK_SOURCE_DIR) + "/examples/shadows.json");
  std::vector<Light> exampleLights = example.lights;
  return {{"examples/shadows.json", example, exampleLights},
          {"generated scene 1", generatedScene(11, 8), lightsOfEachType(5)},
          {"generated scene 2", generatedScene(23, 14), lightsOfEachType(9)}};
}

class ShadowsGL : public GLTest {};

TEST_F(ShadowsGL, AgreeWithRayCastVisibilityForEveryLightTypeAndRenderer) {
  const SceneAssets assets = builtinMeshAssets(32);
  for (const Case& c : agreementCases()) {
    for (const Light& light : c.lights) {
      for (const gl::RendererKind kind : {gl::RendererKind::Forward, gl::RendererKind::Clustered}) {
        const Agreement a = agreement(c.scene, assets, light, kind);
        const std::string what = c.name + ", " + toString(light.type) + " light, " + gl::toString(kind);
        EXPECT_GE(Agreement::ratio(a.agreed, a.counted), 0.99f) << what << ": " << a.agreed << " of " << a.counted
                                                                 << " pixels agree";
        // Most pixels are lit: a renderer without shadows would agree on those. So the shadowed
        // ones must agree too, and there must be enough of them.
        EXPECT_GE(Agreement::ratio(a.shadowedAgreed, a.shadowed), 0.99f)
            << what << ": " << a.shadowedAgreed << " of " << a.shadowed << " shadowed pixels agree";
        EXPECT_GE(a.shadowed, 200) << what << ": too few shadowed pixels to test";
        EXPECT_GT(a.counted, kSize.x * kSize.y / 10) << what;
      }
    }
  }
}

// --- No acne, no peter-panning -------------------------------------------------------------------

// A camera looking straight down at the plane's middle.
Camera topDown(glm::vec3 target, float height) {
  Camera camera;
  camera.type = Camera::Type::Orthographic;
  camera.position = target + glm::vec3(0, 6, 0);
  camera.target = target;
  camera.up = {0, 0, -1};
  camera.height = height;
  camera.near = 0.5f;
  camera.far = 20;
  return camera;
}

TEST_F(ShadowsGL, APlaneFacingTheLightIsNeverShadowedDownToEightyDegrees) {
  const SceneAssets assets = builtinMeshAssets(32);
  Scene scene;
  scene.objects.push_back(object("plane", {0, 0, 0}, {40, 1, 40}));
  scene.camera = topDown({0, 0, 0}, 6);
  for (const float degrees : {0.0f, 30.0f, 60.0f, 75.0f, 80.0f}) {
    const float a = glm::radians(degrees);
    const glm::vec3 toLight{std::sin(a), std::cos(a), 0};
    const std::vector<Light> lights = {Light::directional(-toLight),
                                       Light::spot(toLight * 8.0f, -toLight).withOuterAngle(30),
                                       Light::point(toLight * 5.0f)};
    for (const Light& light : lights) {
      for (const gl::RendererKind kind : {gl::RendererKind::Forward, gl::RendererKind::Clustered}) {
        const auto [shadowed, unshadowed] = renderWithAndWithout(scene, assets, light, kind);
        int lit = 0, acne = 0;
        for (std::size_t p = 0; p < static_cast<std::size_t>(kSize.x * kSize.y); ++p) {
          if (luminance(unshadowed, p) < 1e-6f) continue;
          ++lit;
          acne += luminance(shadowed, p) < 0.999f * luminance(unshadowed, p);
        }
        EXPECT_GT(lit, kSize.x * kSize.y / 4) << degrees << "°, " << toString(light.type);
        EXPECT_EQ(acne, 0) << degrees << "° from the normal, " << toString(light.type) << " light, "
                           << gl::toString(kind) << ": " << acne << " of " << lit << " lit pixels shadowed";
      }
    }
  }
}

// The world size of one texel of `map` at P (the size the plan gives each kind).
float texelAt(const ShadowMap& map, const FrameView& view, glm::vec3 P, const Light& light) {
  if (map.kind == ShadowKind::Cascades) {
    const float depth = -(view.view * glm::vec4(P, 1)).z;
    int c = 0;
    while (c < kShadowCascades - 1 && depth > map.cascadeEnds[c]) ++c;
    return map.cascadeTexels[c];
  }
  return map.texelPerDepth * glm::dot(P - light.position, glm::normalize(light.direction));
}

TEST_F(ShadowsGL, ACubesShadowTouchesItsBaseWithinOneTexel) {
  const SceneAssets assets = builtinMeshAssets(32);
  Scene scene;
  scene.objects.push_back(object("plane", {0, 0, 0}, {20, 1, 20}));
  scene.objects.push_back(object("cube", {0, 0.5f, 0}, {1, 1, 1}));
  scene.camera = topDown({1, 0, 0}, 2);
  const glm::ivec2 size{800, 800};  // 0.0025 world units a pixel
  // 45° from the normal: the shadow lies on x in [0.5, 1.5] for |z| < 0.5.
  const std::vector<Light> lights = {Light::directional({1, -1, 0}),
                                     Light::spot({-4, 4.5f, 0}, {1, -1, 0}).withOuterAngle(25)};
  for (Light light : lights) {
    light.shadow = ShadowSettings{};
    scene.lights = {light};
    const auto renderer = gl::makeRenderer(gl::RendererKind::Forward, scene, assets);
    const Image shadowed = renderer->render(scene.camera, size);
    const ShadowMap& map = renderer->shadowPlan()->maps.at(0);
    scene.lights[0].shadow.reset();
    const Image unshadowed = gl::makeRenderer(gl::RendererKind::Forward, scene, assets)->render(scene.camera, size);
    const FrameView view = FrameView::of(scene.camera, size);
    // A texel across the light's rays covers 1 / cos 45° of it on the plane; plus a pixel.
    const float allowed = texelAt(map, view, {0.5f, 0, 0}, light) * std::sqrt(2.0f) + 0.0025f;
    // The shadow's edge: where the filtered visibility falls below one half, along z = 0.
    float edge = 1e30f;
    const std::size_t row = static_cast<std::size_t>(size.y / 2) * static_cast<std::size_t>(size.x);
    for (int x = 0; x < size.x; ++x) {
      const float worldX = (static_cast<float>(x) + 0.5f) / static_cast<float>(size.x) * 2;  // the image spans x in [0, 2]
      const std::size_t p = row + static_cast<std::size_t>(x);
      if (worldX > 0.5f && luminance(shadowed, p) < 0.5f * luminance(unshadowed, p)) {
        edge = worldX;
        break;
      }
    }
    EXPECT_LE(edge - 0.5f, allowed) << toString(light.type) << ": the shadow starts " << edge - 0.5f
                                     << " from the cube's base";
    std::printf("%s light: the shadow starts %.4f from the base; one texel on the plane is %.4f\n",
                toString(light.type), edge - 0.5f, allowed - 0.0025f);
    const std::size_t middle = row + static_cast<std::size_t>(size.x / 2);  // x = 1: inside the shadow
    EXPECT_LT(luminance(shadowed, middle), 1e-3f * luminance(unshadowed, middle)) << toString(light.type);
    EXPECT_GT(luminance(unshadowed, middle), 1e-2f) << toString(light.type);
  }
}

// An alpha-masked caster casts the shadow of what it shows: a quad at height 1 over a floor whose
// texture's alpha is 0 on its left half (x < 0) and 1 on its right, cut off at 0.5, under a sun at
// 45° from +x; its opaque half's shadow falls on the floor at x in [-1, 0] (seen from above
// through the transparent half), its transparent half's would fall at x in [-2, -1]: lit.
// A blended quad casts none (docs/shadows.md).
TEST_F(ShadowsGL, AMaskedCasterCastsTheShadowOfWhatItShows) {
  SceneAssets assets = builtinMeshAssets(16);
  assets.colorTextures = buildTextureArray({TextureData{2, 1, {0, 0, 0, 0, 255, 255, 255, 255}}});
  assets.materialLayers["leaf"].baseColor = 1;
  Scene scene;
  scene.objects.push_back(object("plane", {0, 0, 0}, {20, 1, 20}));
  SceneObject leaf = object("plane", {0, 1, 0}, {2, 1, 2});
  leaf.material = "leaf";
  scene.objects.push_back(leaf);
  Material mask;
  mask.alphaMode = AlphaMode::Mask;
  mask.alphaCutoff = 0.5f;
  scene.materials["leaf"] = SceneMaterial{.material = mask};
  scene.camera = topDown({-1, 0, 0}, 4);  // x in [-3, 1]
  scene.lights = {Light::directional({-1, -1, 0}).withShadow()};
  const glm::ivec2 size{400, 400};
  const auto at = [&](const Image& image, float x) {  // the floor's (or the quad's) luminance at (x, 0)
    const int px = static_cast<int>((x + 3) / 4 * static_cast<float>(size.x));
    return luminance(image, static_cast<std::size_t>(size.y / 2) * static_cast<std::size_t>(size.x) + static_cast<std::size_t>(px));
  };
  for (const gl::RendererKind kind : {gl::RendererKind::Forward, gl::RendererKind::Clustered}) {
    const Image masked = gl::makeRenderer(kind, scene, assets)->render(scene.camera, size);
    EXPECT_LT(at(masked, -0.5f), 0.05f * at(masked, -1.5f)) << gl::toString(kind) << ": under the opaque half's shadow";
    EXPECT_GT(at(masked, -1.5f), 0.3f) << gl::toString(kind) << ": where the transparent half's shadow would fall: lit";
    Scene blended = scene;
    blended.materials["leaf"].material.alphaMode = AlphaMode::Blend;
    const Image through = gl::makeRenderer(kind, blended, assets)->render(blended.camera, size);
    EXPECT_NEAR(at(through, -2.5f), at(masked, -2.5f), 1e-4f) << "far from both: the same floor";
    EXPECT_GT(at(through, -1.5f), 0.3f) << gl::toString(kind) << ": a blended quad casts no shadow";
  }
}

TEST_F(ShadowsGL, UnshadowedPixelsMatchTheCpuReference) {
  const SceneAssets assets = builtinMeshAssets(32);
  const Scene scene = loadScene(std::string(LIGHTPACK_SOURCE_DIR) + "/examples/shadows.json");
  const std::vector<glm::vec3> reference = referenceImage(scene, assets);
  // Pixels that every light lights unblocked or does not reach, by the ray caster, 4 px from a
  // shadow or object edge (the soft edge of a far cascade is that wide here); a surface turned
  // from a light is left out (its smooth normal may still face it).
  std::vector<Classes> classes;
  for (const Light& light : scene.lights) classes.push_back(castClasses(scene, assets, light));
  for (const gl::RendererKind kind : {gl::RendererKind::Forward, gl::RendererKind::Clustered}) {
    const Image rendered = gl::makeRenderer(kind, scene, assets)->render(scene.camera, kSize);
    int compared = 0, differing = 0;
    float worst = 0;
    for (int y = 0; y < kSize.y; ++y) {
      for (int x = 0; x < kSize.x; ++x) {
        const std::size_t pixel = static_cast<std::size_t>(y) * kSize.x + x;
        bool open = true;
        for (const Classes& c : classes) open = open && (c.lit[pixel] == 1 || c.lit[pixel] == -2) && awayFromEdges(c, x, y, 4);
        if (!open) continue;
        ++compared;
        for (int ch = 0; ch < 3; ++ch) {
          const float gpu = rendered.rgba[pixel * 4 + ch], cpu = reference[pixel][ch];
          const float relative = std::abs(gpu - cpu) / std::max(std::abs(cpu), 1e-3f);
          differing += relative > 1e-4f;  // the parity tests' bound
          worst = std::max(worst, relative);
        }
      }
    }
    std::printf("%s: %d unshadowed pixels, %d values off by more than 1e-4, the worst by %.3g\n", gl::toString(kind),
                compared, differing, static_cast<double>(worst));
    EXPECT_GT(compared, kSize.x * kSize.y / 8) << gl::toString(kind);
    // Within the parity bound but for a trace of acne where a cube face's texels are stretched
    // the most (one pixel here, 0.4 % darker): at most 3 in 1000 values, by at most 1 %.
    EXPECT_LE(differing, compared * 3 / 1000) << gl::toString(kind) << ": of " << compared << " unshadowed pixels";
    EXPECT_LE(worst, 0.01f) << gl::toString(kind);
  }
}

// Over the budget: the most important lights get maps, the log names each of the others once,
// and they are still lit (unshadowed).
TEST_F(ShadowsGL, LightsOverTheBudgetAreNamedOnceAndStillLit) {
  const SceneAssets assets = builtinMeshAssets(32);
  Scene scene;
  scene.objects.push_back(object("plane", {0, 0, 0}, {30, 1, 30}));
  scene.camera = topDown({0, 0, 0}, 24);
  for (int i = 0; i < kMaxShadowedLights + 2; ++i) {  // the last two are the dimmest
    const float x = -9 + static_cast<float>(i);
    scene.lights.push_back(Light::spot({x, 3, 0}, {0, -1, 0}).withOuterAngle(20).withIntensity(2 - 0.05f * static_cast<float>(i)).withShadow());
  }
  std::vector<std::string> warnings;
  const LogSink previous = setLogSink([&](LogLevel, const std::string& m) { warnings.push_back(m); });
  const auto renderer = gl::makeRenderer(gl::RendererKind::Clustered, scene, assets);
  const Image first = renderer->render(scene.camera, kSize);
  renderer->render(scene.camera, kSize);
  setLogSink(previous);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("light 16 (spot) gets no shadow map"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("light 17 (spot) gets no shadow map"), std::string::npos) << warnings[1];
  EXPECT_EQ(renderer->shadowPlan()->refused, (std::vector<int>{16, 17}));
  // The refused lights' spots (at x = 7 and 8) are lit.
  const FrameView view = FrameView::of(scene.camera, kSize);
  for (const float x : {7.0f, 8.0f}) {
    const glm::vec4 clip = view.projection * view.view * glm::vec4(x, 0, 0, 1);
    const int px = static_cast<int>((clip.x / clip.w * 0.5f + 0.5f) * kSize.x);
    const int py = static_cast<int>((0.5f - clip.y / clip.w * 0.5f) * kSize.y);
    EXPECT_GT(first.pixel(px, py)[0], 0.1f) << "x = " << x;
  }
}

// A point light's six faces at 8192² (1.5 GiB) are refused before anything is allocated, naming
// the light and the resolution that fits (the GL would fail with an incomplete framebuffer).
TEST_F(ShadowsGL, ShadowMapsOverTheMemoryBudgetAreNamedBeforeTheyAreMade) {
  const SceneAssets assets = builtinMeshAssets(32);
  Scene scene;
  scene.objects.push_back(object("plane", {0, 0, 0}, {30, 1, 30}));
  scene.camera = topDown({0, 0, 0}, 8);
  ShadowSettings huge;
  huge.resolution = 8192;
  scene.lights = {Light::point({0, 3, 0}).withShadow(huge)};
  const auto renderer = gl::makeRenderer(gl::RendererKind::Forward, scene, assets);
  try {
    renderer->render(scene.camera, kSize);
    ADD_FAILURE() << "1.5 GiB of shadow maps were made";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("6 layers of 8192² depth texels need 1.50 GiB"), std::string::npos) << message;
    EXPECT_NE(message.find("Light 0 (point, shadow.resolution 8192)"), std::string::npos) << message;
    EXPECT_NE(message.find("lower it to 4096 or less"), std::string::npos) << message;
  }
}

// A light with a map is black in the layout's copy; replacing the lights still validates it as
// given, and a light that stops asking for a shadow is lit by the layout again.
TEST_F(ShadowsGL, ReplacingMappedLightsValidatesThemAndLightsThemAgain) {
  const SceneAssets assets = builtinMeshAssets(32);
  Scene scene;
  scene.objects.push_back(object("plane", {0, 0, 0}, {30, 1, 30}));
  scene.camera = topDown({0, 0, 0}, 8);
  scene.lights = {Light::spot({0, 3, 0}, {0, -1, 0}).withOuterAngle(30).withShadow()};
  const auto renderer = gl::makeRenderer(gl::RendererKind::Forward, scene, assets);
  const Image shadowed = renderer->render(scene.camera, kSize);
  std::vector<Light> broken = scene.lights;
  broken[0].color = {-1, 0, 0};
  try {
    renderer->setLights(broken);
    ADD_FAILURE() << "a negative colour was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("light 0: color"), std::string::npos) << e.what();
  }
  std::vector<Light> plain = scene.lights;
  plain[0].shadow.reset();
  renderer->setLights(plain);
  const Image lit = renderer->render(scene.camera, kSize);
  const std::size_t middle = static_cast<std::size_t>(kSize.y / 2) * kSize.x + kSize.x / 2;
  EXPECT_GT(luminance(lit, middle), 0.1f);
  EXPECT_NEAR(luminance(lit, middle), luminance(shadowed, middle), 1e-4f);  // nothing casts here
}

}  // namespace
}  // namespace lightpack::testing
