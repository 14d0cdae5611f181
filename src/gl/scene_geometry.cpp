#include "scene_geometry.hpp"
#include "texture_units.hpp"

#include "lightpack/gl/context.hpp"
#include "lightpack/texture.hpp"

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <limits>
#include <optional>

namespace lightpack::gl {

namespace {
// Whether `sources` compile the slot's code in: the extensions' slots exist only in PBR programs
// with their feature's define (RendererBase::passDefines), every other slot always.
bool compiledIn(const ProgramSources& sources, TextureSlot slot) {
  const auto defined = [&](std::string_view name) {
    return std::any_of(sources.defines.begin(), sources.defines.end(), [&](const auto& d) { return d.first == name; });
  };
  switch (slot) {
    case TextureSlot::Specular:
    case TextureSlot::SpecularColor: return defined("LP_SPECULAR_TEXTURES");
    case TextureSlot::Clearcoat:
    case TextureSlot::ClearcoatRoughness:
    case TextureSlot::ClearcoatNormal: return defined("LP_CLEARCOAT");
    default: return true;
  }
}
}  // namespace

GeometryProgram::GeometryProgram(const ProgramSources& sources, ShadingModel shading, bool countsOnly)
    : program(sources), model(shading), counts(countsOnly) {
  viewProj = program.slot("viewProjMatrix");
  eye = program.slot("eyePos");
  ambient = program.slot("ambient");
  world = program.slot("worldMatrix");
  normal = program.slot("normalMatrix");
  if (counts) return;  // the light-count view shades nothing
  baseColor = program.slot("baseColor");
  colorTextures = program.slot("tex");
  coverage = program.slot("coverage");
  // Each slot's uniforms (scene_surface.glsl): its layer "<prefix>Layer" (the base colour's is the
  // lecture's "texLayer") and its UV map "<prefix>UvX", "<prefix>UvY".
  constexpr const char* kPrefixes[kTextureSlots] = {"base",     "metallicRoughness", "normal",    "emissive",
                                                    "occlusion", "specular",         "specularColor", "clearcoat",
                                                    "clearcoatRoughness", "clearcoatNormal"};
  for (int slot = 0; slot < (model == ShadingModel::Pbr ? kTextureSlots : 1); ++slot) {
    if (!compiledIn(sources, static_cast<TextureSlot>(slot))) continue;  // its slots stay empty: set, they do nothing
    const std::string prefix = kPrefixes[slot];
    layer[static_cast<std::size_t>(slot)] = program.slot(slot == 0 ? "texLayer" : prefix + "Layer");
    uvX[static_cast<std::size_t>(slot)] = program.slot(prefix + "UvX");
    uvY[static_cast<std::size_t>(slot)] = program.slot(prefix + "UvY");
  }
  if (model == ShadingModel::Unlit) return;  // the base colour and coverage alone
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
  dielectricF0 = program.slot("dielectricF0");
  specularWeight = program.slot("specularWeight");
  if (compiledIn(sources, TextureSlot::Clearcoat)) clearcoat = program.slot("clearcoat");
  dataTextures = program.slot("dataTex");
}

void GeometryProgram::setFrame(const FrameView& frame, glm::vec3 ambientLight) {
  program.setUniform(viewProj, frame.projection * frame.view);
  program.setUniform(eye, frame.eye);
  program.setUniform(ambient, ambientLight);
}

namespace {

// On a GL that draws on the CPU the mip levels come from lightpack's threads: llvmpipe's
// glGenerateMipmap ran 4-5× slower on one core (docs/loading.md). A GPU makes its own.
Texture2DArray upload(const TextureArrayData& data, bool srgb) {
  const std::vector<std::vector<std::uint8_t>> mips = currentContextIsSoftware() ? mipLevels(data, srgb)
                                                                                 : std::vector<std::vector<std::uint8_t>>{};
  return Texture2DArray({data.width, data.height}, data.layers, data.rgba, srgb, mips);
}

// The vertex stream, kAttributeSizes floats of each attribute a vertex: position, normal, uv,
// tangent, colour, second uv (forward.vert's locations 0 to 5).
constexpr std::array<GLint, 6> kAttributeSizes = {3, 3, 2, 4, 4, 2};
constexpr GLsizei kVertexFloats = 18;

std::vector<float> interleave(const MeshData& mesh) {
  std::vector<float> out;
  out.reserve(mesh.positions.size() * kVertexFloats);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3 p = mesh.positions[i], n = mesh.normals[i];
    const glm::vec2 t = mesh.uvs[i], t1 = i < mesh.uvs1.size() ? mesh.uvs1[i] : glm::vec2(0);
    const glm::vec4 tangent = i < mesh.tangents.size() ? mesh.tangents[i] : glm::vec4(0);
    const glm::vec4 c = i < mesh.colors.size() ? mesh.colors[i] : glm::vec4(1);
    out.insert(out.end(), {p.x, p.y, p.z, n.x, n.y, n.z, t.x, t.y, tangent.x, tangent.y, tangent.z, tangent.w, c.r, c.g,
                           c.b, c.a, t1.x, t1.y});
  }
  return out;
}

// glTF's mapping in lightpack's UV convention: flip v (v' = 1 − v) around KHR_texture_transform's
// matrix, whose offsets and rotation are in glTF's (v from the image's top).
glm::mat3 uvMatrix(const TextureMapping& mapping) {
  const glm::mat3 flip(1, 0, 0, 0, -1, 0, 0, 1, 1);
  return flip * mapping.matrix() * flip;
}

// Alpha, sides and each slot's UV map.
void setCoverage(GeometryProgram& target, const SceneMaterial& sm) {
  const Material& m = sm.material;
  Program& program = target.program;
  program.setUniform(target.coverage, glm::vec4(m.alpha, m.alphaCutoff, static_cast<float>(m.alphaMode),
                                                m.doubleSided.value_or(false) ? 1.0f : 0.0f));
  for (int slot = 0; slot < (target.model == ShadingModel::Pbr ? kTextureSlots : 1); ++slot) {
    const TextureMapping& mapping = sm.mappings[static_cast<std::size_t>(slot)];
    const glm::mat3 uv = uvMatrix(mapping);  // rows (x, y) of the affine part: uv' = M (u, v, 1)
    program.setUniform(target.uvX[static_cast<std::size_t>(slot)], glm::vec4(uv[0][0], uv[1][0], uv[2][0], static_cast<float>(mapping.texCoord)));
    program.setUniform(target.uvY[static_cast<std::size_t>(slot)], glm::vec4(uv[0][1], uv[1][1], uv[2][1], 0.0f));
  }
}

Bounds boundsOf(const MeshData& mesh) {
  Bounds bounds;
  for (const glm::vec3& p : mesh.positions) bounds.add(p);
  return bounds;
}

glm::vec3 centreOf(const Bounds& bounds) { return bounds.empty() ? glm::vec3(0) : (bounds.min + bounds.max) * 0.5f; }

// The material's uniforms for its model's program (none for the counts program).
void setMaterial(GeometryProgram& target, const SceneMaterial& sm, const MaterialLayers& layers) {
  if (target.counts) return;
  setCoverage(target, sm);
  const Material& m = sm.material;
  Program& program = target.program;
  program.setUniform(target.baseColor, m.baseColor);
  for (int slot = 0; slot < (target.model == ShadingModel::Pbr ? kTextureSlots : 1); ++slot) {
    program.setUniform(target.layer[static_cast<std::size_t>(slot)], static_cast<float>(layers.of(static_cast<TextureSlot>(slot))));
  }
  if (target.model == ShadingModel::Unlit) return;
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
  program.setUniform(target.dielectricF0, dielectricF0(m));
  program.setUniform(target.specularWeight, m.specularWeight);
  program.setUniform(target.clearcoat, glm::vec3(m.clearcoat, m.clearcoatRoughness, m.clearcoatNormalScale));
}

}  // namespace

SceneGeometry::SceneGeometry(const Scene& scene, const SceneAssets& assets)
    : objects_(scene.objects),
      materials_(scene.materials),
      materialLayers_(assets.materialLayers),
      meshParts_(assets.meshParts),
      meshMaterials_(assets.meshMaterials),
      colorTextures_(upload(assets.colorTextures, /*srgb=*/true)),
      dataTextures_(upload(assets.dataTextures, /*srgb=*/false)) {
  for (const auto& [name, mesh] : assets.meshes) {
    GpuMesh& gpu = meshes_[name];
    gpu.vao.bind();
    gpu.vertices.upload<float>(GL_ARRAY_BUFFER, interleave(mesh));
    gpu.indices.upload<std::uint32_t>(GL_ELEMENT_ARRAY_BUFFER, mesh.indices);
    std::size_t offset = 0;
    for (GLuint attribute = 0; attribute < kAttributeSizes.size(); ++attribute) {
      glEnableVertexAttribArray(attribute);
      glVertexAttribPointer(attribute, kAttributeSizes[attribute], GL_FLOAT, GL_FALSE, kVertexFloats * sizeof(float),
                            reinterpret_cast<const void*>(offset * sizeof(float)));
      offset += static_cast<std::size_t>(kAttributeSizes[attribute]);
    }
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    gpu.indexCount = static_cast<GLsizei>(mesh.indices.size());
    gpu.closed = mesh.closed;
    gpu.bounds = boundsOf(mesh);
  }
  for (const Draw& d : draws()) {
    if (d.mesh->bounds.empty()) continue;
    for (const glm::vec3& corner : d.mesh->bounds.corners()) bounds_.add(glm::vec3(d.world * glm::vec4(corner, 1)));
  }
}

// Every object that has its mesh, with its material (or the default one) and layers; an object
// with a glTF mesh and no material is drawn piece by piece, each with the file's own material.
std::vector<SceneGeometry::Draw> SceneGeometry::draws() const {
  static const SceneMaterial defaultMaterial{};
  static const MaterialLayers defaultLayers{};
  auto materialOf = [&](const std::map<std::string, SceneMaterial>& materials, const std::string& name) {
    const auto it = materials.find(name);
    return it == materials.end() ? &defaultMaterial : &it->second;
  };
  auto layersOf = [&](const std::string& name) {
    const auto it = materialLayers_.find(name);
    return it == materialLayers_.end() ? &defaultLayers : &it->second;
  };
  std::vector<Draw> out;
  for (const SceneObject& object : objects_) {
    const glm::mat4 world = object.worldMatrix();
    if (const auto parts = meshParts_.find(object.mesh); parts != meshParts_.end() && object.material.empty()) {
      for (const MeshPart& part : parts->second) {
        const auto mesh = meshes_.find(part.mesh);
        if (mesh != meshes_.end()) out.push_back({world * part.matrix, &mesh->second, materialOf(meshMaterials_, part.material), layersOf(part.material)});
      }
      continue;
    }
    const auto mesh = meshes_.find(object.mesh);
    if (mesh == meshes_.end()) continue;  // loadAssets reported it; never reached for a loaded scene
    out.push_back({world, &mesh->second, materialOf(materials_, object.material), layersOf(object.material)});
  }
  return out;
}

const Sampler& SceneGeometry::samplerFor(const TextureMapping& m) {
  constexpr GLenum kWraps[] = {GL_REPEAT, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT};
  constexpr GLenum kFilters[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                                 GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
  const std::array<int, 4> key = {static_cast<int>(m.wrapS), static_cast<int>(m.wrapT), static_cast<int>(m.magFilter),
                                  static_cast<int>(m.minFilter)};
  auto it = samplers_.find(key);
  if (it == samplers_.end()) {
    it = samplers_.emplace(key, Sampler(kWraps[key[0]], kWraps[key[1]], kFilters[key[2]], kFilters[key[3]])).first;
  }
  return it->second;
}

SceneGeometry::PbrFeatures SceneGeometry::pbrFeatures() const {
  PbrFeatures features;
  for (const auto* materials : {&materials_, &meshMaterials_}) {
    for (const auto& [name, sm] : *materials) {
      if (sm.material.model != ShadingModel::Pbr) continue;
      features.clearcoat |= sm.material.clearcoat > 0;
      // The layers decide (what is sampled); setMaterials keeps them whatever the paths say.
      if (const auto layers = materialLayers_.find(name); layers != materialLayers_.end()) {
        features.specularTextures |= layers->second.specular > 0 || layers->second.specularColor > 0;
      }
    }
  }
  return features;
}

namespace {
// The slot whose sampler reads one texture array (one sampler a unit): the first of the array's
// slots, in TextureSlot order, with a texture; the base colour's or occlusion's (glTF's defaults
// where none has one) otherwise.
TextureSlot samplerSlot(const SceneMaterial& sm, bool color) {
  const auto paths = texturePaths(sm);
  for (int slot = 0; slot < kTextureSlots; ++slot) {
    const auto which = static_cast<TextureSlot>(slot);
    if (isColorSlot(which) == color && !paths[static_cast<std::size_t>(slot)].second->empty()) return which;
  }
  return color ? TextureSlot::BaseColor : TextureSlot::Occlusion;
}
}  // namespace

// One object: its uniforms, its samplers (one per texture array: samplerSlot's), its sides.
void SceneGeometry::drawOne(const Draw& d, GeometryProgram& target) {
  Program& program = target.program;
  program.setUniform(target.colorTextures, texture_units::kColorTextures);
  program.setUniform(target.dataTextures, texture_units::kDataTextures);
  setMaterial(target, *d.material, *d.layers);
  program.setUniform(target.world, d.world);
  program.setUniform(target.normal, glm::inverseTranspose(glm::mat3(d.world)));
  program.updateUniforms();
  const SceneMaterial& sm = *d.material;
  samplerFor(sm.mapping(samplerSlot(sm, true))).bind(texture_units::kColorTextures);
  samplerFor(sm.mapping(samplerSlot(sm, false))).bind(texture_units::kDataTextures);
  drawMesh(d);
}

void SceneGeometry::drawMesh(const Draw& d) {
  // A mirroring world matrix turns counter-clockwise triangles clockwise on screen.
  glFrontFace(glm::determinant(glm::mat3(d.world)) < 0 ? GL_CW : GL_CCW);
  const std::optional<bool> twoSided = d.material->material.doubleSided;
  if (twoSided ? !*twoSided : d.mesh->closed) glEnable(GL_CULL_FACE); else glDisable(GL_CULL_FACE);
  d.mesh->vao.bind();
  glDrawElements(GL_TRIANGLES, d.mesh->indexCount, GL_UNSIGNED_INT, nullptr);
}

bool SceneGeometry::drawOpaqueDepth(Program& program, UniformSlot world) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glCullFace(GL_BACK);
  bool leftOut = false;
  for (const Draw& d : draws()) {
    if (d.material->material.alphaMode != AlphaMode::Opaque) {
      leftOut = true;
      continue;
    }
    program.setUniform(world, d.world);
    program.updateUniforms();
    drawMesh(d);
  }
  glBindVertexArray(0);
  glFrontFace(GL_CCW);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  return leftOut;
}

void SceneGeometry::drawMaskedDepth(GeometryProgram& program) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glCullFace(GL_BACK);
  colorTextures_.bind(texture_units::kColorTextures);
  dataTextures_.bind(texture_units::kDataTextures);
  for (const Draw& d : draws()) {
    if (d.material->material.alphaMode == AlphaMode::Mask) drawOne(d, program);
  }
  for (int unit : {texture_units::kColorTextures, texture_units::kDataTextures}) glBindSampler(static_cast<GLuint>(unit), 0);
  glBindVertexArray(0);
  glFrontFace(GL_CCW);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
}

void SceneGeometry::draw(const std::function<GeometryProgram&(ShadingModel)>& programFor, glm::vec3 eye) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  colorTextures_.bind(texture_units::kColorTextures);
  dataTextures_.bind(texture_units::kDataTextures);
  std::vector<Draw> blended;
  for (const ShadingModel model : {ShadingModel::BlinnPhong, ShadingModel::Pbr, ShadingModel::Unlit}) {  // one program after the other
    for (const Draw& d : draws()) {
      if (d.material->material.model != model) continue;
      GeometryProgram& target = programFor(model);
      if (d.material->material.alphaMode == AlphaMode::Blend && !target.counts) blended.push_back(d);
      else drawOne(d, target);
    }
  }
  // Back to front by the distance of each object's centre from the eye (glTF §3.9.5's "over").
  auto distance = [&](const Draw& d) { return glm::length(glm::vec3(d.world * glm::vec4(centreOf(d.mesh->bounds), 1)) - eye); };
  std::stable_sort(blended.begin(), blended.end(), [&](const Draw& a, const Draw& b) { return distance(a) > distance(b); });
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  for (const Draw& d : blended) drawOne(d, programFor(d.material->material.model));
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  for (int unit : {texture_units::kColorTextures, texture_units::kDataTextures}) glBindSampler(static_cast<GLuint>(unit), 0);
  glBindVertexArray(0);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace lightpack::gl
