#include "scene_geometry.hpp"

#include <glm/gtc/matrix_inverse.hpp>

namespace lightpack::gl {

GeometryProgram::GeometryProgram(const ProgramSources& sources) : program(sources) {
  viewProj = program.slot("viewProjMatrix");
  eye = program.slot("eyePos");
  ambient = program.slot("ambient");
  world = program.slot("worldMatrix");
  normal = program.slot("normalMatrix");
  baseColor = program.slot("baseColor");
  specularColor = program.slot("specularColor");
  shininess = program.slot("shininess");
  layer = program.slot("texLayer");
  texture = program.slot("tex");
}

void GeometryProgram::setFrame(const Camera& camera, glm::ivec2 viewport, glm::vec3 ambientLight) {
  const float aspect = static_cast<float>(viewport.x) / static_cast<float>(viewport.y);
  program.setUniform(viewProj, camera.projection(aspect) * camera.view());
  program.setUniform(eye, camera.position);
  program.setUniform(ambient, ambientLight);
}

SceneGeometry::SceneGeometry(const Scene& scene, const SceneAssets& assets)
    : objects_(scene.objects),
      materials_(scene.materials),
      materialLayers_(assets.materialLayers),
      textures_({assets.textures.width, assets.textures.height}, assets.textures.layers, assets.textures.rgba,
                /*srgb=*/true) {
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
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    gpu.indexCount = static_cast<GLsizei>(mesh.indices.size());
    gpu.closed = mesh.closed;
  }
}

void SceneGeometry::draw(GeometryProgram& target, int textureUnit) const {
  Program& program = target.program;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  textures_.bind(textureUnit);
  program.setUniform(target.texture, textureUnit);
  const SceneMaterial defaultMaterial{};
  for (const SceneObject& object : objects_) {
    const auto mesh = meshes_.find(object.mesh);
    if (mesh == meshes_.end()) continue;  // loadAssets reported it; never reached for a loaded scene
    const auto material = materials_.find(object.material);
    const SceneMaterial& m = material == materials_.end() ? defaultMaterial : material->second;
    const auto layer = materialLayers_.find(object.material);
    const glm::mat4 world = object.worldMatrix();
    program.setUniform(target.world, world);
    program.setUniform(target.normal, glm::inverseTranspose(glm::mat3(world)));
    program.setUniform(target.baseColor, m.material.baseColor);
    program.setUniform(target.specularColor, m.material.specularColor);
    program.setUniform(target.shininess, m.material.shininess);
    program.setUniform(target.layer, static_cast<float>(layer == materialLayers_.end() ? 0 : layer->second));
    program.updateUniforms();
    if (mesh->second.closed) glEnable(GL_CULL_FACE); else glDisable(GL_CULL_FACE);
    mesh->second.vao.bind();
    glDrawElements(GL_TRIANGLES, mesh->second.indexCount, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace lightpack::gl
