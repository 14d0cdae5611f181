#!/usr/bin/env bash
# Re-renders the golden images from the examples. Run it only after checking by eye that a
# change to the pictures is intended; the goldens are what the README shows.
set -euo pipefail
cd "$(dirname "$0")/../.."
lightpack=${1:-build/release/apps/lightpack/lightpack}
for name in four-lights sun spotlights stage; do
  "$lightpack" render "examples/$name.json" -o "tests/golden/$name.png" --size 640x360
done
