// The built-in renderers' materials (docs/scene-format.md#materials): the uniforms SceneGeometry
// sets per object, the scene's two texture arrays, each slot's UV map, coverage (alpha, sides),
// and (LP_SHADING_PBR) normal mapping and the PBR factors. Needs lighting.glsl and pbr.glsl.
uniform vec3 baseColor;
uniform vec4 coverage;              // alpha factor, alphaCutoff, alphaMode (0 opaque, 1 mask, 2 blend), two-sided
uniform sampler2DArray tex;         // colour textures: sRGB layers, sampled as linear; layer 0 white
uniform float texLayer;             // base colour, in tex
// Each slot's UV map: uv' = (dot(X.xyz, (uv, 1)), dot(Y.xyz, (uv, 1))) of UV set X.w (0 or 1):
// KHR_texture_transform's matrix, in lightpack's UV convention (v from the image's bottom).
uniform vec4 baseUvX, baseUvY;

in vec3 v_worldPos;
in vec3 v_normal;
in vec2 v_texCoord;
in vec2 v_texCoord1;
in vec4 v_color;

vec2 lp_slotUv(vec4 X, vec4 Y) {
  vec3 uv = vec3(X.w < 0.5 ? v_texCoord : v_texCoord1, 1.0);
  return vec2(dot(X.xyz, uv), dot(Y.xyz, uv));
}

// The base colour and its alpha: factor × texel × vertex colour (glTF §3.9.2).
vec4 lp_sceneBase() { return vec4(baseColor, coverage.x) * texture(tex, vec3(lp_slotUv(baseUvX, baseUvY), texLayer)) * v_color; }
vec3 lp_sceneBaseColor() { return lp_sceneBase().rgb; }

// The fragment's output alpha (glTF §3.9.5): 1 when opaque; masked fragments below the cutoff are
// not drawn; blended ones keep their alpha.
float lp_sceneAlpha() {
  float alpha = lp_sceneBase().a;
  if (coverage.z > 0.5 && coverage.z < 1.5 && alpha < coverage.y) discard;
  return coverage.z > 1.5 ? alpha : 1.0;
}

// A double-sided material's back faces are lit with the normal flipped (glTF §3.9.6).
vec3 lp_sideNormal(vec3 n) { return coverage.w > 0.5 && !gl_FrontFacing ? -n : n; }

#ifndef LP_SHADING_PBR
uniform vec3 specularColor;         // Blinn-Phong
uniform float shininess;
#else
uniform float metallic;             // PBR factors
uniform float roughness;
uniform vec3 emissive;
uniform float normalScale;
uniform float occlusionStrength;
uniform vec3 dielectricF0;          // ((ior - 1) / (ior + 1))² × specular colour (KHR_materials_ior, _specular)
uniform float specularWeight;       // KHR_materials_specular's factor
uniform vec3 clearcoat;             // KHR_materials_clearcoat's factor, roughness and normal scale
uniform sampler2DArray dataTex;     // data textures (normals, metallic-roughness, occlusion, …): linear; layer 0 white
uniform float emissiveLayer;        // in tex
uniform float metallicRoughnessLayer;  // in dataTex
uniform float occlusionLayer;       // in dataTex
uniform float normalLayer;          // in dataTex; < 0: no normal map
uniform float specularLayer;        // in dataTex: A scales specularWeight (KHR_materials_specular)
uniform float specularColorLayer;   // in tex: RGB tints the dielectric's F0
uniform float clearcoatLayer;       // in dataTex: R scales the coat (KHR_materials_clearcoat)
uniform float clearcoatRoughnessLayer;  // in dataTex: G scales the coat's roughness
uniform float clearcoatNormalLayer; // in dataTex; < 0: the coat takes the interpolated normal
uniform vec4 metallicRoughnessUvX, metallicRoughnessUvY, normalUvX, normalUvY, emissiveUvX, emissiveUvY,
    occlusionUvX, occlusionUvY, specularUvX, specularUvY, specularColorUvX, specularColorUvY, clearcoatUvX,
    clearcoatUvY, clearcoatRoughnessUvX, clearcoatRoughnessUvY, clearcoatNormalUvX, clearcoatNormalUvY;

in vec4 v_tangent;                  // xyz world tangent, w handedness; 0: derive from derivatives

// The tangent frame from screen-space derivatives where the mesh has no tangents (Christian
// Schüler, "Normal Mapping Without Precomputed Tangents", 2013): T and B follow increasing u and v.
mat3 lp_cotangentFrame(vec3 N, vec3 p, vec2 uv) {
  vec3 dp1 = dFdx(p), dp2 = dFdy(p);
  vec2 duv1 = dFdx(uv), duv2 = dFdy(uv);
  vec3 dp2perp = cross(dp2, N), dp1perp = cross(N, dp1);
  vec3 T = dp2perp * duv1.x + dp1perp * duv2.x;
  vec3 B = dp2perp * duv1.y + dp1perp * duv2.y;
  float scale = inversesqrt(max(max(dot(T, T), dot(B, B)), 1e-30));
  return mat3(T * scale, B * scale, N);
}

// The normal of a normal map in `layer` of dataTex (its UV map uvX, uvY), in the interpolated normal's tangent
// frame (glTF: n = normalize((texel * 2 - 1) * (scale, scale, 1))); the interpolated one where
// there is no map (layer < 0).
vec3 lp_mappedNormal(float layer, vec4 uvX, vec4 uvY, float scale) {
  if (layer < 0.0) return v_normal;
  vec2 uv = lp_slotUv(uvX, uvY);
  vec3 N = lp_safeNormalize(v_normal);
  mat3 frame;
  if (dot(v_tangent.xyz, v_tangent.xyz) > 0.0) {
    vec3 T = lp_safeNormalize(v_tangent.xyz - N * dot(N, v_tangent.xyz));
    frame = mat3(T, cross(N, T) * v_tangent.w, N);
  } else {
    frame = lp_cotangentFrame(N, v_worldPos, uv);
  }
  vec3 n = texture(dataTex, vec3(uv, layer)).xyz * 2.0 - 1.0;
  return lp_safeNormalize(frame * (n * vec3(scale, scale, 1.0)));
}

// The shading normal of this side of the surface.
vec3 lp_sceneNormal() { return lp_sideNormal(lp_mappedNormal(normalLayer, normalUvX, normalUvY, normalScale)); }

float lp_dataTexel(float layer, vec4 uvX, vec4 uvY, int channel) { return texture(dataTex, vec3(lp_slotUv(uvX, uvY), layer))[channel]; }

// The PBR material at this fragment: each factor times its texel (glTF: metallic in B,
// roughness in G; occlusion in R, mixed in by its strength; the specular weight in A, its colour
// in RGB; the coat in R, its roughness in G: the extensions' channels).
LpPbrSurface lp_sceneSurface() {
  vec4 mr = texture(dataTex, vec3(lp_slotUv(metallicRoughnessUvX, metallicRoughnessUvY), metallicRoughnessLayer));
  float ao = lp_dataTexel(occlusionLayer, occlusionUvX, occlusionUvY, 0);
  vec3 e = emissive * texture(tex, vec3(lp_slotUv(emissiveUvX, emissiveUvY), emissiveLayer)).rgb;
  LpPbrSurface s = LpPbrSurface(lp_sceneBaseColor(), metallic * mr.b, roughness * mr.g, 1.0 + occlusionStrength * (ao - 1.0),
                                e, min(dielectricF0, vec3(1.0)), specularWeight, 0.0, 0.0, vec3(0.0));
  // The extensions' textures and the coat are compiled in only for the programs whose materials
  // have them (the renderers define LP_SPECULAR_TEXTURES, LP_CLEARCOAT then): llvmpipe samples a
  // texture behind a branch on a uniform all the same, and two such samples took a PBR frame 9 %
  // longer (bench --shading pbr).
#ifdef LP_SPECULAR_TEXTURES
  s.specularWeight *= lp_dataTexel(specularLayer, specularUvX, specularUvY, 3);
  vec3 tint = texture(tex, vec3(lp_slotUv(specularColorUvX, specularColorUvY), specularColorLayer)).rgb;
  s.f0Dielectric = min(dielectricF0 * tint, vec3(1.0));
#endif
#ifdef LP_CLEARCOAT
  // The clear coat lies over the geometry: its normal is the interpolated one, or its own normal
  // map's; never the base's (KHR_materials_clearcoat).
  s.clearcoat = clearcoat.x * lp_dataTexel(clearcoatLayer, clearcoatUvX, clearcoatUvY, 0);
  s.clearcoatRoughness = clearcoat.y * lp_dataTexel(clearcoatRoughnessLayer, clearcoatRoughnessUvX, clearcoatRoughnessUvY, 1);
  s.clearcoatNormal = lp_sideNormal(lp_safeNormalize(
      lp_mappedNormal(clearcoatNormalLayer, clearcoatNormalUvX, clearcoatNormalUvY, clearcoat.z)));
#endif
  return s;
}
#endif
