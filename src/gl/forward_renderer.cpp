#include "lightpack/gl/forward_renderer.hpp"

#include "lightpack/error.hpp"
#include "lightpack/gl/light_uniforms.hpp"

#include <fmt/format.h>
#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cstring>

namespace lightpack {

Image readImage(const gl::Framebuffer& framebuffer) {
  const glm::ivec2 size = framebuffer.size();
  const std::vector<float> pixels = framebuffer.readRgba();
  Image image{size.x, size.y, std::vector<float>(pixels.size())};
  const std::size_t row = static_cast<std::size_t>(size.x) * 4;
  for (int y = 0; y < size.y; ++y) {
    std::memcpy(image.pixel(0, y), &pixels[static_cast<std::size_t>(size.y - 1 - y) * row], row * sizeof(float));
  }
  return image;
}

namespace {

gl::ProgramSources forwardSources(const LightManager& lights) {
  gl::checkUniformBudget(lights.capacity());
  return {"forward.vert", "forward.frag", gl::lightDefines(lights), nullptr};
}

}  // namespace

ForwardRenderer::ForwardRenderer(const Scene& scene, const SceneAssets& assets, int maxLights)
    : scene_(scene),
      materialLayers_(assets.materialLayers),
      textures_({assets.textures.width, assets.textures.height}, assets.textures.layers, assets.textures.rgba,
                /*srgb=*/true),
      lights_(maxLights),
      program_(forwardSources(lights_)) {
  for (const auto& [name, mesh] : assets.meshes) {
    GpuMesh& gpu = meshes_[name];
    std::vector<float> interleaved;  // position, normal, uv: 8 floats a vertex
    interleaved.reserve(mesh.positions.size() * 8);
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      const glm::vec3 p = mesh.positions[i], n = mesh.normals[i];
      const glm::vec2 t = mesh.uvs[i];
      interleaved.insert(interleaved.end(), {p.x, p.y, p.z, n.x, n.y, n.z, t.x, t.y});
    }
    gpu.vao.bind();
    gpu.vertices.upload<float>(GL_ARRAY_BUFFER, interleaved);
    gpu.indices.upload<std::uint32_t>(GL_ELEMENT_ARRAY_BUFFER, mesh.indices);
    const GLsizei stride = 8 * sizeof(float);
    for (GLuint attribute = 0; attribute < 3; ++attribute) glEnableVertexAttribArray(attribute);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(3 * sizeof(float)));
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(6 * sizeof(float)));
    glBindVertexArray(0);
    gpu.indexCount = static_cast<GLsizei>(mesh.indices.size());
    gpu.closed = mesh.closed;
  }
  setLights(scene.lights);
}

void ForwardRenderer::setLights(std::span<const Light> lights) {
  if (static_cast<int>(lights.size()) > lights_.capacity()) {
    throw Error(fmt::format("the scene has {} lights; the forward renderer holds at most {} (MAX_LIGHTS, the "
                            "lecture's uniform arrays); the clustered renderer takes thousands",
                            lights.size(), lights_.capacity()));
  }
  LightManager next(lights_.capacity());
  for (const Light& light : lights) next.add(light);  // validates, naming the light's index
  // A fresh manager marks every slot changed; Program's cache still uploads only the values
  // that differ from what GL holds.
  lights_ = std::move(next);
}

void ForwardRenderer::draw(const Camera& camera, glm::ivec2 viewport) {
  glViewport(0, 0, viewport.x, viewport.y);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);

  const glm::mat4 viewProj = camera.projection(static_cast<float>(viewport.x) / static_cast<float>(viewport.y)) *
                             camera.view();
  program_.setUniform("viewProjMatrix", viewProj);
  program_.setUniform("eyePos", camera.position);
  program_.setUniform("ambient", scene_.ambient);
  program_.setUniform("tex", 0);
  gl::setLightUniforms(lights_, program_);
  textures_.bind(0);

  const SceneMaterial defaultMaterial{};
  for (const SceneObject& object : scene_.objects) {
    const auto mesh = meshes_.find(object.mesh);
    if (mesh == meshes_.end()) continue;  // loadAssets reported it; never reached for a loaded scene
    const auto material = scene_.materials.find(object.material);
    const SceneMaterial& m = material == scene_.materials.end() ? defaultMaterial : material->second;
    const auto layer = materialLayers_.find(object.material);
    const glm::mat4 world = object.worldMatrix();
    program_.setUniform("worldMatrix", world);
    program_.setUniform("normalMatrix", glm::inverseTranspose(glm::mat3(world)));
    program_.setUniform("baseColor", m.material.baseColor);
    program_.setUniform("specularColor", m.material.specularColor);
    program_.setUniform("shininess", m.material.shininess);
    program_.setUniform("texLayer", static_cast<float>(layer == materialLayers_.end() ? 0 : layer->second));
    program_.updateUniforms();
    if (mesh->second.closed) glEnable(GL_CULL_FACE); else glDisable(GL_CULL_FACE);
    mesh->second.vao.bind();
    glDrawElements(GL_TRIANGLES, mesh->second.indexCount, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
}

Image ForwardRenderer::render(const Camera& camera, glm::ivec2 size) {
  gl::Framebuffer target(size);
  target.bind();
  draw(camera, size);
  glFinish();
  Image image = readImage(target);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return image;
}

}  // namespace lightpack
