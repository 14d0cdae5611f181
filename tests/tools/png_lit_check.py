#!/usr/bin/env python3
"""png_lit_check.py PNG: the example programs' picture (256 x 256) is lit by both of their lights:
a red-dominant pixel (the red point light), a blue-dominant one (the blue spot) and a dark one."""
import struct
import sys
import zlib

data = open(sys.argv[1], 'rb').read()
assert data[:8] == b'\x89PNG\r\n\x1a\n', 'not a PNG'
w, h = struct.unpack('>II', data[16:24])
assert (w, h) == (256, 256), (w, h)
idat = b''.join(data[i + 8:i + 8 + struct.unpack('>I', data[i:i + 4])[0]]
                for i in range(8, len(data)) if data[i + 4:i + 8] == b'IDAT')
raw = zlib.decompress(idat)
stride = w * 4
rows, prev = [], bytearray(stride)
for y in range(h):  # undo the per-row filters (PNG spec, section 9)
    f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for x in range(stride):
        a = line[x - 4] if x >= 4 else 0
        b = prev[x]
        c = prev[x - 4] if x >= 4 else 0
        if f == 1: line[x] = (line[x] + a) & 255
        elif f == 2: line[x] = (line[x] + b) & 255
        elif f == 3: line[x] = (line[x] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    rows.append(line)
    prev = line
px = [(r[i], r[i + 1], r[i + 2]) for r in rows for i in range(0, stride, 4)]
assert any(p[0] > 100 and p[0] > 2 * p[2] for p in px), 'no pixel lit by the red point light'
assert any(p[2] > 100 and p[2] > 2 * p[0] for p in px), 'no pixel lit by the blue spotlight'
assert any(max(p) < 10 for p in px), 'no dark pixel outside the lights'
print(sys.argv[1] + ': lit by both lights')
