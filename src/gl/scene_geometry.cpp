#include "scene_geometry.hpp"

#include <glm/gtc/matrix_inverse.hpp>

namespace lightpack::gl {

GeometryProgram::GeometryProgram(const ProgramSources& sources, ShadingModel shading, bool countsOnly)
    : program(sources), model(shading), counts(countsOnly) {
  viewProj = program.slot("viewProjMatrix");
  eye = program.slot("eyePos");
  ambient = program.slot("ambient");
  world = program.slot("worldMatrix");
  normal = program.slot("normalMatrix");
  if (counts) return;  // the light-count view shades nothing
  baseColor = program.slot("baseColor");
  baseLayer = program.slot("texLayer");
  colorTextures = program.slot("tex");
  if (model == ShadingModel::BlinnPhong) {
    specularColor = program.slot("specularColor");
    shininess = program.slot("shininess");
    return;
  }
  metallic = program.slot("metallic");
  roughness = program.slot("roughness");
  emissive = program.slot("emissive");
  normalScale = program.slot("normalScale");
  occlusionStrength = program.slot("occlusionStrength");
  emissiveLayer = program.slot("emissiveLayer");
  metallicRoughnessLayer = program.slot("metallicRoughnessLayer");
  occlusionLayer = program.slot("occlusionLayer");
  normalLayer = program.slot("normalLayer");
  dataTextures = program.slot("dataTex");
}

void GeometryProgram::setFrame(const FrameView& frame, glm::vec3 ambientLight) {
  program.setUniform(viewProj, frame.projection * frame.view);
  program.setUniform(eye, frame.eye);
  program.setUniform(ambient, ambientLight);
}

namespace {

Texture2DArray upload(const TextureArrayData& data, bool srgb) {
  return Texture2DArray({data.width, data.height}, data.layers, data.rgba, srgb);
}

// The vertex stream: position, normal, uv and tangent, 12 floats a vertex.
std::vector<float> interleave(const MeshData& mesh) {
  std::vector<float> out;
  out.reserve(mesh.positions.size() * 12);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3 p = mesh.positions[i], n = mesh.normals[i];
    const glm::vec2 t = mesh.uvs[i];
    const glm::vec4 tangent = i < mesh.tangents.size() ? mesh.tangents[i] : glm::vec4(0);
    out.insert(out.end(), {p.x, p.y, p.z, n.x, n.y, n.z, t.x, t.y, tangent.x, tangent.y, tangent.z, tangent.w});
  }
  return out;
}

// The material's uniforms for its model's program (none for the counts program).
void setMaterial(GeometryProgram& target, const Material& m, const MaterialLayers& layers) {
  if (target.counts) return;
  Program& program = target.program;
  program.setUniform(target.baseColor, m.baseColor);
  program.setUniform(target.baseLayer, static_cast<float>(layers.baseColor));
  if (target.model == ShadingModel::BlinnPhong) {
    program.setUniform(target.specularColor, m.specularColor);
    program.setUniform(target.shininess, m.shininess);
    return;
  }
  program.setUniform(target.metallic, m.metallic);
  program.setUniform(target.roughness, m.roughness);
  program.setUniform(target.emissive, m.emissive);
  program.setUniform(target.normalScale, m.normalScale);
  program.setUniform(target.occlusionStrength, m.occlusionStrength);
  program.setUniform(target.emissiveLayer, static_cast<float>(layers.emissive));
  program.setUniform(target.metallicRoughnessLayer, static_cast<float>(layers.metallicRoughness));
  program.setUniform(target.occlusionLayer, static_cast<float>(layers.occlusion));
  program.setUniform(target.normalLayer, static_cast<float>(layers.normal));
}

}  // namespace

SceneGeometry::SceneGeometry(const Scene& scene, const SceneAssets& assets)
    : objects_(scene.objects),
      materials_(scene.materials),
      materialLayers_(assets.materialLayers),
      colorTextures_(upload(assets.colorTextures, /*srgb=*/true)),
      dataTextures_(upload(assets.dataTextures, /*srgb=*/false)) {
  for (const auto& [name, mesh] : assets.meshes) {
    GpuMesh& gpu = meshes_[name];
    gpu.vao.bind();
    gpu.vertices.upload<float>(GL_ARRAY_BUFFER, interleave(mesh));
    gpu.indices.upload<std::uint32_t>(GL_ELEMENT_ARRAY_BUFFER, mesh.indices);
    const GLsizei stride = 12 * sizeof(float);
    const GLint sizes[4] = {3, 3, 2, 4};
    std::size_t offset = 0;
    for (GLuint attribute = 0; attribute < 4; ++attribute) {
      glEnableVertexAttribArray(attribute);
      glVertexAttribPointer(attribute, sizes[attribute], GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<const void*>(offset * sizeof(float)));
      offset += static_cast<std::size_t>(sizes[attribute]);
    }
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    gpu.indexCount = static_cast<GLsizei>(mesh.indices.size());
    gpu.closed = mesh.closed;
  }
}

void SceneGeometry::draw(const std::function<GeometryProgram&(ShadingModel)>& programFor) const {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  colorTextures_.bind(0);
  dataTextures_.bind(1);
  const SceneMaterial defaultMaterial{};
  const MaterialLayers defaultLayers{};
  for (const ShadingModel model : {ShadingModel::BlinnPhong, ShadingModel::Pbr}) {  // one program after the other
    for (const SceneObject& object : objects_) {
      const auto mesh = meshes_.find(object.mesh);
      if (mesh == meshes_.end()) continue;  // loadAssets reported it; never reached for a loaded scene
      const auto material = materials_.find(object.material);
      const Material& m = material == materials_.end() ? defaultMaterial.material : material->second.material;
      if (m.model != model) continue;
      GeometryProgram& target = programFor(model);
      Program& program = target.program;
      program.setUniform(target.colorTextures, 0);
      program.setUniform(target.dataTextures, 1);
      const auto layers = materialLayers_.find(object.material);
      setMaterial(target, m, layers == materialLayers_.end() ? defaultLayers : layers->second);
      const glm::mat4 world = object.worldMatrix();
      program.setUniform(target.world, world);
      program.setUniform(target.normal, glm::inverseTranspose(glm::mat3(world)));
      program.updateUniforms();
      if (mesh->second.closed) glEnable(GL_CULL_FACE); else glDisable(GL_CULL_FACE);
      mesh->second.vao.bind();
      glDrawElements(GL_TRIANGLES, mesh->second.indexCount, GL_UNSIGNED_INT, nullptr);
    }
  }
  glBindVertexArray(0);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace lightpack::gl
