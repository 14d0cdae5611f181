// Times MikkTSpace tangents (lightpack/tangents.hpp) on the built-in sphere, as glTF loading makes
// them for a normal-mapped mesh with no TANGENT: build/release/bench/lightpack_bench_tangents
// [SEGMENTS RINGS] (default 1024 512: 1 046 528 triangles). Prints the best of three runs.
#include "lightpack/tangents.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  const int segments = argc > 2 ? std::atoi(argv[1]) : 1024, rings = argc > 2 ? std::atoi(argv[2]) : 512;
  double best = 1e30;
  std::size_t triangles = 0, vertices = 0;
  for (int run = 0; run < 3; ++run) {
    lightpack::MeshData mesh = lightpack::makeSphere(segments, rings);
    const auto start = std::chrono::steady_clock::now();
    lightpack::generateTangents(mesh);
    best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    triangles = mesh.indices.size() / 3, vertices = mesh.positions.size();
  }
  std::printf("MikkTSpace tangents: %zu triangles, %zu vertices: %.0f ms (best of 3)\n", triangles, vertices, best);
}
