// MikkTSpace vertex tangents (Morten S. Mikkelsen, "Simulation of Wrinkled Surfaces Revisited",
// 2008): "when tangents are not specified, client implementations SHOULD calculate tangents using
// default MikkTSpace algorithms" (glTF 2.0, Meshes),
// and what normal-map bakers encode with. docs/scene-format.md#tangents says how it is built.
#pragma once

#include "lightpack/mesh.hpp"

namespace lightpack {

/// Replaces `mesh.tangents` with MikkTSpace tangents computed from its positions, normals and
/// UV set `uvSet` (0: `uvs`, 1: `uvs1`; lightpack's UVs, v up, which gives glTF's handedness:
/// w = +1 where the UVs are not mirrored). Corners of one vertex that get different tangents
/// (a vertex where UV charts of opposite handedness meet) split it: positions, indices and every
/// attribute may grow, nothing else changes. Does nothing to a mesh without that UV set.
void generateTangents(MeshData& mesh, int uvSet = 0);

}  // namespace lightpack
