#!/usr/bin/env bash
# Re-renders the golden images from the examples and the glTF material corpus. Run it only after checking by eye that a
# change to the pictures is intended; the goldens are what the README shows.
# examples/showcase.glb is written from examples/showcase.json first (lightpack convert): the
# test suite holds its render to the same golden as the JSON scene's.
set -euo pipefail
cd "$(dirname "$0")/../.."
lightpack=${1:-build/release/apps/lightpack/lightpack}
"$lightpack" convert examples/showcase.json examples/showcase.glb
for name in four-lights sun spotlights stage materials showcase shadows environment; do
  "$lightpack" render "examples/$name.json" -o "tests/golden/$name.png" --size 640x360
done
# The glTF material corpus: its goldens back the sampled checks of tests/gl/gltf_corpus_gl_test.cpp.
mkdir -p tests/golden/corpus
for file in tests/gltf/corpus/*.gltf; do
  "$lightpack" render "$file" -o "tests/golden/corpus/$(basename "$file" .gltf).png" --size 200x100
done
# The tutorial's pictures (and its quotes of the source): the golden test holds them too.
scripts/tutorial update "$lightpack"
