#!/usr/bin/env python3
"""Regenerates the example assets (textures/*.png, models/torus.obj) from code, so that every
byte in examples/ can be reproduced. Needs only Python's standard library."""
import math, struct, zlib, pathlib

here = pathlib.Path(__file__).resolve().parent

def write_png(path, width, height, pixel):
    rows = b''.join(b'\x00' + b''.join(bytes(pixel(x, y)) for x in range(width)) for y in range(height))
    def chunk(tag, data):
        return struct.pack('>I', len(data)) + tag + data + struct.pack('>I', zlib.crc32(tag + data) & 0xffffffff)
    png = (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', width, height, 8, 2, 0, 0, 0))
           + chunk(b'IDAT', zlib.compress(rows, 9)) + chunk(b'IEND', b''))
    path.write_bytes(png)

def checker(x, y):  # 8 x 8 squares over 256 px, two greys
    light = ((x // 32) + (y // 32)) % 2 == 0
    return (220, 220, 215) if light else (90, 90, 95)

def bricks(x, y):  # 128 x 64 px: running-bond bricks with mortar
    row = y // 16
    offset = 16 if row % 2 else 0
    mortar = y % 16 < 2 or (x + offset) % 32 < 2
    shade = 150 + ((x + offset) // 32 * 37 + row * 53) % 40
    return (200, 195, 185) if mortar else (shade, 70 + shade // 6, 55)

write_png(here / 'textures' / 'checker.png', 256, 256, checker)
write_png(here / 'textures' / 'bricks.png', 128, 64, bricks)
# The tutorial's scenes (examples/tutorial/) keep their files in their own folder: a scene's
# paths may not leave it.
(here / 'tutorial' / 'textures').mkdir(parents=True, exist_ok=True)
write_png(here / 'tutorial' / 'textures' / 'checker.png', 256, 256, checker)
write_png(here / 'tutorial' / 'textures' / 'bricks.png', 128, 64, bricks)

# Tangent-space normal maps (glTF's convention: +X right, +Y up the image, +Z out) from height
# fields, by central differences; rows run down the image, so "up" is -y.
def normal_map(height, width, rows, strength):
    def pixel(x, y):
        dx = (height((x + 1) % width, y) - height((x - 1) % width, y)) * 0.5 * strength
        dy = (height(x, (y + 1) % rows) - height(x, (y - 1) % rows)) * 0.5 * strength
        n = (-dx, dy, 1.0)  # dh/d(up) = -dh/dy
        length = math.sqrt(sum(c * c for c in n))
        return tuple(int(round((c / length * 0.5 + 0.5) * 255)) for c in n)
    return pixel

def brick_height(x, y):  # bricks raised above the mortar, with a 2 px bevel
    row = y // 16
    offset = 16 if row % 2 else 0
    u, v = (x + offset) % 32, y % 16
    edge = min(u - 2, 31 - u, v - 2, 15 - v) if u >= 2 and v >= 2 else -1
    return 0.0 if edge < 0 else min(1.0, (edge + 1) / 2.0)

def stud_height(x, y):  # a metal plate with 4 x 4 round studs of radius 10 px
    cx, cy = x % 32 - 15.5, y % 32 - 15.5
    d2 = cx * cx + cy * cy
    return math.sqrt(max(0.0, 100.0 - d2)) / 10.0

write_png(here / 'textures' / 'bricks_normal.png', 128, 64, normal_map(brick_height, 128, 64, 3.0))
write_png(here / 'textures' / 'plate_normal.png', 128, 128, normal_map(stud_height, 128, 128, 4.0))
# glTF's metallic-roughness channels: G = roughness, B = metallic. Bricks: rough mortar, less
# rough bricks, no metal. The plate: polished studs, brushed plate, all metal.
write_png(here / 'textures' / 'bricks_mr.png', 128, 64,
          lambda x, y: (0, 245 if brick_height(x, y) == 0 else 170, 0))
write_png(here / 'textures' / 'plate_mr.png', 128, 128,
          lambda x, y: (0, 70 if stud_height(x, y) > 0 else 150, 255))

# A torus (major radius 0.4, minor 0.15) with positions and UVs but no normals: lightpack
# generates smooth normals for it, as it does for any OBJ without them.
R, r, U, V = 0.4, 0.15, 32, 16
lines = ['# torus for lightpack examples (made by make_assets.py)']
for i in range(U):
    for j in range(V):
        a, b = 2 * math.pi * i / U, 2 * math.pi * j / V
        lines.append('v %.6f %.6f %.6f' % ((R + r * math.cos(b)) * math.cos(a), r * math.sin(b),
                                           -(R + r * math.cos(b)) * math.sin(a)))
for i in range(U + 1):
    for j in range(V + 1):
        lines.append('vt %.6f %.6f' % (i / U, j / V))
for i in range(U):
    for j in range(V):
        def v(ii, jj): return (ii % U) * V + (jj % V) + 1
        def t(ii, jj): return ii * (V + 1) + jj + 1
        a, b, c, d = (i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)
        lines.append('f ' + ' '.join('%d/%d' % (v(*p), t(*p)) for p in (a, b, c, d)))
(here / 'models' / 'torus.obj').write_text('\n'.join(lines) + '\n')
