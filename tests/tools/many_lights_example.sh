#!/usr/bin/env bash
# many_lights_example.sh BUILD_DIR SOURCE_DIR WORK LIGHTPACK: examples/embed-many-lights (its own
# terrain, its own shader, 1,000 moving lights through gl::ClusteredLights) built against the
# installed package and run; its last frame, written out as a lightpack scene, rendered by
# `lightpack render --renderer clustered --samples 1` (the example draws one sample a pixel) gives
# the same picture within 1/255.
set -euo pipefail
build_dir=$1 source_dir=$2 work=$3 lightpack=$4
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
cmake -S "$source_dir/examples/embed-many-lights" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build"
"$work/build/embed-many-lights" "$work/example.png" "$work/scene"
"$lightpack" render "$work/scene/scene.json" -o "$work/render.png" --size 640x360 --renderer clustered --samples 1
python3 "$(dirname "$0")/png_tools.py" compare "$work/example.png" "$work/render.png" 1
