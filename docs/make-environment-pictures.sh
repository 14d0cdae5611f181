#!/usr/bin/env bash
# Makes docs/images/environment-orientation.png: the panorama orientation of docs/environment.md,
# shown. A test panorama (written here: +X red, +Z blue, −X green, −Z yellow, each a quarter of the
# columns, brighter towards the top) lights a mirror ball seen from +Z, in front of the same
# panorama drawn sharp; the camera looks down −Z, so the background shows −Z (yellow) and the
# ball's centre reflects +Z (blue), its left edge −X (green), its right edge +X (red).
set -euo pipefail
cd "$(dirname "$0")/.."
lightpack=${1:-build/release/apps/lightpack/lightpack}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 - "$work/quadrants.hdr" <<'PY'
import math, sys
w, h = 64, 32
def rgbe(r, g, b):
    m = max(r, g, b)
    if m < 1e-32: return bytes(4)
    e = math.frexp(m)[1]
    s = 256.0 / 2 ** e
    return bytes([int(r * s), int(g * s), int(b * s), e + 128])
rows = []
for y in range(h):
    light = 1.5 - y / h  # brighter towards the top (up, +Y)
    row = b''
    for x in range(w):
        u = (x + 0.5) / w  # u = 0.5 + atan2(z, x) / 2pi: +X at 0.5, +Z at 0.75, -Z at 0.25, -X at 0 and 1
        quarter = int(((u - 0.125) % 1.0) * 4)  # 0: -Z, 1: +X, 2: +Z, 3: -X
        colour = [(1, 0.8, 0), (1, 0, 0), (0, 0.2, 1), (0, 0.8, 0)][quarter]
        row += rgbe(*(c * light for c in colour))
    rows.append(row)
with open(sys.argv[1], 'wb') as f:
    f.write(b'#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n' % (h, w) + b''.join(rows))
PY
cat > "$work/ball.json" <<'JSON'
{"camera": {"type": "perspective", "position": [0, 0, 4], "target": [0, 0, 0], "up": [0, 1, 0], "fovY": 50, "near": 0.1, "far": 50},
 "environment": {"file": "quadrants.hdr", "background": "sharp"},
 "lights": [],
 "materials": {"mirror": {"model": "pbr", "baseColor": [1, 1, 1], "metallic": 1, "roughness": 0}},
 "objects": [{"mesh": "sphere", "material": "mirror", "scale": [2, 2, 2]}]}
JSON
LIGHTPACK_CACHE_DIR="$work/cache" "$lightpack" render "$work/ball.json" -o docs/images/environment-orientation.png --size 480x270
