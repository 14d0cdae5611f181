// A scene's meshes and textures on the GPU, and the per-object draw loop every renderer shares.
// Private to lightpack::gl: users draw through gl::Renderer.
#pragma once

#include "lightpack/gl/objects.hpp"
#include "lightpack/frame_view.hpp"
#include "lightpack/gl/program.hpp"
#include "lightpack/scene.hpp"
#include "lightpack/scene_assets.hpp"
#include "lightpack/shadows.hpp"

#include <array>
#include <functional>
#include <map>
#include <string>

namespace lightpack::gl {

/// A program that draws scene geometry (forward.vert with a lighting fragment stage) for one
/// shading model, with the uniforms set per frame and per object resolved once (a counts
/// program sets no material).
struct GeometryProgram {
  GeometryProgram(const ProgramSources& sources, ShadingModel model, bool counts);

  /// viewProjMatrix, eyePos and ambient for one frame.
  void setFrame(const FrameView& view, glm::vec3 ambient);

  Program program;
  ShadingModel model;
  bool counts;
  UniformSlot viewProj, eye, ambient;  // per frame
  UniformSlot world, normal;           // per object
  UniformSlot baseColor, specularColor, shininess, metallic, roughness, emissive, normalScale,
      occlusionStrength, dielectricF0, specularWeight, clearcoat;  // per material
  UniformSlot colorTextures, dataTextures;
  UniformSlot coverage;                                // alpha, cutoff, mode, two-sided
  std::array<UniformSlot, kTextureSlots> layer;        // each slot's layer in its array, by TextureSlot
  std::array<UniformSlot, kTextureSlots> uvX, uvY;     // each slot's UV map, by TextureSlot
};

class SceneGeometry {
 public:
  SceneGeometry(const Scene& scene, const SceneAssets& assets);

  /// Draws every object with the program `programFor(its material's model)` returns: the opaque
  /// and masked objects first, those of one model together; then the blended ones, back to
  /// front from `eye` by their bounds' centres, depth test on and depth writes off (the counts
  /// view draws them as opaque). Binds the two texture arrays to units 0 and 1 with each
  /// material's samplers. Back faces: per Material::doubleSided. Restores GL state.
  void draw(const std::function<GeometryProgram&(ShadingModel)>& programFor, glm::vec3 eye);
  /// The depth of every opaque object (alphaMode OPAQUE) with `program`, whose `world` uniform
  /// takes each object's matrix, culled as draw() culls them: a depth-only pre-pass. Returns true
  /// when objects were left out (masked or blended: what they show depends on their alpha).
  bool drawOpaqueDepth(Program& program, UniformSlot world);
  /// The depth of every alpha-masked object (alphaMode MASK) with `program` (shadow_mask.frag:
  /// a GeometryProgram of the unlit model, whose viewProj the caller set): its material's base
  /// alpha, texture and cutoff decide which fragments write depth. Restores GL state.
  void drawMaskedDepth(GeometryProgram& program);
  /// The world-space box around every object (what casts and receives shadows).
  const Bounds& bounds() const { return bounds_; }
  /// Replaces the materials' factors (textures are kept: they are uploaded once).
  void setMaterials(const std::map<std::string, SceneMaterial>& materials) { materials_ = materials; }
  /// What the PBR materials drawn use beyond glTF's core, each compiled into the PBR program
  /// only when one does: a clear coat (clearcoat > 0), specular textures.
  struct PbrFeatures {
    bool clearcoat = false;         ///< LP_CLEARCOAT
    bool specularTextures = false;  ///< LP_SPECULAR_TEXTURES
    friend bool operator==(const PbrFeatures&, const PbrFeatures&) = default;
  };
  PbrFeatures pbrFeatures() const;

 private:
  struct GpuMesh {
    VertexArray vao;
    Buffer vertices;
    Buffer indices;
    GLsizei indexCount = 0;
    bool closed = false;
    Bounds bounds;        // the mesh's own, for the scene's and for sorting blended objects by centre
  };
  struct Draw {
    glm::mat4 world;
    const GpuMesh* mesh;
    const SceneMaterial* material;
    const MaterialLayers* layers;
  };
  std::vector<Draw> draws() const;
  void drawOne(const Draw& d, GeometryProgram& target);
  static void drawMesh(const Draw& d);  // culling and winding for `d`, then its triangles
  const Sampler& samplerFor(const TextureMapping& mapping);

  std::vector<SceneObject> objects_;
  std::map<std::string, SceneMaterial> materials_;
  std::map<std::string, MaterialLayers> materialLayers_;
  std::map<std::string, std::vector<MeshPart>> meshParts_;
  std::map<std::string, SceneMaterial> meshMaterials_;
  std::map<std::string, GpuMesh> meshes_;
  Texture2DArray colorTextures_, dataTextures_;
  std::map<std::array<int, 4>, Sampler> samplers_;  // by (wrapS, wrapT, mag, min)
  Bounds bounds_;
};

}  // namespace lightpack::gl
