#!/usr/bin/env bash
# Runs the Khronos glTF validator (npm gltf-validator, pinned by tests/gltf/validator's lock
# file) on the glTF fixtures, the material corpus and on `lightpack convert` exports of every
# example and corpus file: 0 errors.
set -euo pipefail
lightpack=$1 source=$2 work=$3
mkdir -p "$work"
cp "$source/tests/gltf/validator/package.json" "$source/tests/gltf/validator/package-lock.json" \
   "$source/tests/gltf/validator/validate.mjs" "$work/"
(cd "$work" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
files=("$source"/tests/gltf/good/*.gltf "$source"/tests/gltf/good/*.glb "$source"/tests/gltf/corpus/*.gltf "$source"/tests/gltf/blender/*.gltf)
for scene in four-lights sun spotlights stage; do
  "$lightpack" convert "$source/examples/$scene.json" "$work/$scene.gltf" 2>/dev/null
  "$lightpack" convert "$source/examples/$scene.json" "$work/$scene.glb" 2>/dev/null
  "$lightpack" convert "$source/examples/$scene.json" "$work/$scene-embedded.gltf" --embed 2>/dev/null
  files+=("$work/$scene.gltf" "$work/$scene.glb" "$work/$scene-embedded.gltf")
done
for corpus in "$source"/tests/gltf/corpus/*.gltf; do
  name=$(basename "$corpus" .gltf)
  "$lightpack" convert "$corpus" "$work/corpus-$name.glb" 2>/dev/null
  files+=("$work/corpus-$name.glb")
done
(cd "$work" && node validate.mjs "${files[@]}")
