#!/usr/bin/env bash
# Installs lightpack from BUILD_DIR into a scratch prefix, builds examples/embed against the
# installed package (find_package), runs it and checks the PNG it wrote is lit.
set -euo pipefail
build_dir=$1 source_dir=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cmake -S "$source_dir/examples/embed" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build"
"$work/build/embed" "$work/quad.png"
test -f "$work/prefix/share/lightpack/shaders/lightpack/lighting.glsl"
python3 "$(dirname "$0")/png_tools.py" lit "$work/quad.png"
