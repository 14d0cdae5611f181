// make_ggx_lut OUT.cpp: writes src/lights/ggx_lut_table.cpp, the split-sum table the renderers
// use (lightpack::ggxLut(kGgxLutSize, kGgxLutSamples)), so that no render pays the second it takes.
// Ibl.TheShippedTableIsTheComputedOne recomputes it and fails when the two differ.
#include "lightpack/ibl.hpp"

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_ggx_lut OUT.cpp\n");
    return 2;
  }
  const auto table = lightpack::ggxLut(lightpack::kGgxLutSize, lightpack::kGgxLutSamples);
  std::FILE* out = std::fopen(argv[1], "w");
  if (!out) return 1;
  std::fprintf(out, "// Written by tests/tools/make_ggx_lut (lightpack::ggxLut(%d, %d)); do not edit.\n",
               lightpack::kGgxLutSize, lightpack::kGgxLutSamples);
  std::fprintf(out, "#include \"lightpack/ibl.hpp\"\n\nnamespace lightpack {\n\nnamespace {\nconst glm::vec2 kTable[] = {\n");
  for (const glm::vec2& ab : table) std::fprintf(out, "    {%.9ef, %.9ef},\n", static_cast<double>(ab.x), static_cast<double>(ab.y));
  std::fprintf(out, "};\n}  // namespace\n\nstd::span<const glm::vec2> shippedGgxLut() { return kTable; }\n\n}  // namespace lightpack\n");
  return std::fclose(out) == 0 ? 0 : 1;
}
