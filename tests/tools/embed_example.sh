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
python3 - "$work/quad.png" <<'PY'
import struct, sys, zlib
data = open(sys.argv[1], 'rb').read()
assert data[:8] == b'\x89PNG\r\n\x1a\n', 'not a PNG'
w, h = struct.unpack('>II', data[16:24])
assert (w, h) == (256, 256), (w, h)
# Decode the IDAT stream (filter bytes per row) and look for a red-dominant and a blue-dominant pixel.
idat = b''.join(data[i+8:i+8+struct.unpack('>I', data[i:i+4])[0]]
                for i in range(8, len(data)) if data[i+4:i+8] == b'IDAT')
raw = zlib.decompress(idat)
stride = w * 4
rows, prev = [], bytearray(stride)
for y in range(h):
    f, line = raw[y*(stride+1)], bytearray(raw[y*(stride+1)+1:(y+1)*(stride+1)])
    for x in range(stride):
        a = line[x-4] if x >= 4 else 0; b = prev[x]; c = prev[x-4] if x >= 4 else 0
        if f == 1: line[x] = (line[x] + a) & 255
        elif f == 2: line[x] = (line[x] + b) & 255
        elif f == 3: line[x] = (line[x] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c; pa, pb, pc = abs(p-a), abs(p-b), abs(p-c)
            line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    rows.append(line); prev = line
px = [(r[i], r[i+1], r[i+2]) for r in rows for i in range(0, stride, 4)]
assert any(p[0] > 100 and p[0] > 2 * p[2] for p in px), 'no pixel lit by the red point light'
assert any(p[2] > 100 and p[2] > 2 * p[0] for p in px), 'no pixel lit by the blue spotlight'
assert any(max(p) < 10 for p in px), 'no dark pixel outside the lights'
print('embed example: PNG lit by both lights')
PY
