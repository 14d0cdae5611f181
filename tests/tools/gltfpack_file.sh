#!/usr/bin/env bash
# gltfpack (meshoptimizer) turns examples/models/torus.obj into .glb files, quantized
# (KHR_mesh_quantization, its default) and not, and compressed (EXT_meshopt_compression: -c, and
# -cc with the extension's filters, each with a fallback buffer that holds no data). lightpack must
# load each as a scene mesh and render them alike: the quantized positions move by at most ~1e-4
# of the mesh's size. (Against
# the OBJ itself the picture differs a little: gltfpack and tinyobjloader split the quads along
# different diagonals; tests/unit/gltf_test.cpp compares the geometry.)
set -euo pipefail
lightpack=$1 gltfpack=$2 source=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
cp "$source/examples/models/torus.obj" "$work/"
"$gltfpack" -i "$work/torus.obj" -o "$work/torus-quantized.glb" >/dev/null
"$gltfpack" -i "$work/torus.obj" -o "$work/torus-float.glb" -noq >/dev/null
"$gltfpack" -i "$work/torus.obj" -o "$work/torus-meshopt.glb" -c >/dev/null
"$gltfpack" -i "$work/torus.obj" -o "$work/torus-meshopt-filters.glb" -cc >/dev/null
for mesh in torus.obj torus-quantized.glb torus-float.glb torus-meshopt.glb torus-meshopt-filters.glb; do
  cat > "$work/${mesh%.*}.json" <<JSON
{ "camera": { "position": [0, 1.2, 1.2], "target": [0, 0, 0], "fovY": 45, "near": 0.1, "far": 10 },
  "lights": [ { "type": "directional", "direction": [-0.3, -1, -0.4] } ],
  "materials": { "m": { "baseColor": [0.8, 0.7, 0.6] } },
  "objects": [ { "mesh": "$mesh", "material": "m" } ] }
JSON
  "$lightpack" render "$work/${mesh%.*}.json" -o "$work/${mesh%.*}.pfm" --size 160x160 >/dev/null
done
"$lightpack" validate "$work/torus-quantized.glb"
"$lightpack" validate "$work/torus-meshopt-filters.glb"
python3 - "$work" <<'PY'
import struct, sys
def read(p):
    d = open(p, 'rb').read(); parts = d.split(b'\n', 3); w, h = map(int, parts[1].split())
    return struct.unpack('<%df' % (w * h * 3), parts[3][:w * h * 12])
reference = read(sys.argv[1] + '/torus-float.pfm')
lit = sum(1 for a in reference if a > 0.05)
assert lit > 1000, 'the torus render is dark'
tolerance = 4 / 255
for name in ('torus-quantized', 'torus-meshopt', 'torus-meshopt-filters'):
    other = read(sys.argv[1] + '/' + name + '.pfm')
    differ = sum(1 for a, b in zip(reference, other) if abs(a - b) > tolerance)
    assert differ <= len(reference) // 100, f'{name}: {differ} of {len(reference)} values differ'
    print(f'{name}.glb renders like torus-float.glb ({differ} of {len(reference)} values beyond {tolerance:.4f})')
PY
