#!/usr/bin/env python3
"""The example programs' pictures, checked without trusting the code that made them.
  png_tools.py lit PNG            256 x 256 and lit by both lights of the quad examples: a
                                  red-dominant pixel, a blue-dominant one and a dark one
  png_tools.py spots PNG           256 x 256, a quarter or more of it lit, dark gaps between the
                                  lights, and lights of several colours (the README's grid)
  png_tools.py compare A B [N]    same size, at most N (default 1) 8-bit steps apart in every
                                  channel, and A is not mostly black"""
import struct
import sys
import zlib

def read_png(path):
    """The 8-bit RGBA rows of a PNG lightpack wrote (no interlacing): a list of bytearrays."""
    data = open(path, 'rb').read()
    assert data[:8] == b'\x89PNG\r\n\x1a\n', path + ': not a PNG'
    w, h = struct.unpack('>II', data[16:24])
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
    return w, h, rows



def lit(path):
    w, h, rows = read_png(path)
    assert (w, h) == (256, 256), (w, h)
    px = [(r[i], r[i + 1], r[i + 2]) for r in rows for i in range(0, w * 4, 4)]
    assert any(p[0] > 100 and p[0] > 2 * p[2] for p in px), 'no pixel lit by the red point light'
    assert any(p[2] > 100 and p[2] > 2 * p[0] for p in px), 'no pixel lit by the blue spotlight'
    assert any(max(p) < 10 for p in px), 'no dark pixel outside the lights'
    print(path + ': lit by both lights')


def spots(path):
    w, h, rows = read_png(path)
    assert (w, h) == (256, 256), (w, h)
    px = [(r[i], r[i + 1], r[i + 2]) for r in rows for i in range(0, w * 4, 4)]
    lit_pixels = sum(1 for p in px if max(p) > 24)
    assert lit_pixels > len(px) // 4, f'only {lit_pixels} of {len(px)} pixels lit'
    assert any(max(p) < 8 for p in px), 'no dark gap between the lights'
    dominant = {max(range(3), key=lambda c: p[c]) for p in px if max(p) > 100 and max(p) > 1.5 * min(p) + 10}
    assert len(dominant) >= 2, 'the lights are not of several colours'
    print(f'{path}: {lit_pixels} of {len(px)} pixels lit, lights of {len(dominant)} dominant colours')


def compare(path_a, path_b, limit=1):
    wa, ha, a = read_png(path_a)
    wb, hb, b = read_png(path_b)
    assert (wa, ha) == (wb, hb), ((wa, ha), (wb, hb))
    worst, where, lit_pixels = 0, None, 0
    for y in range(ha):
        for x in range(wa * 4):
            d = abs(a[y][x] - b[y][x])
            if d > worst:
                worst, where = d, (x // 4, y, 'RGBA'[x % 4])
        lit_pixels += sum(1 for x in range(0, wa * 4, 4) if max(a[y][x:x + 3]) > 24)
    print(f'{path_a} vs {path_b}: largest difference {worst}/255 (at {where}); {lit_pixels} of {wa * ha} pixels lit')
    assert worst <= limit, f'more than {limit}/255 apart'
    assert lit_pixels > wa * ha // 20, 'the picture is mostly black: the comparison proves little'


if __name__ == '__main__':
    if sys.argv[1] == 'lit':
        lit(sys.argv[2])
    elif sys.argv[1] == 'spots':
        spots(sys.argv[2])
    else:
        compare(sys.argv[2], sys.argv[3], int(sys.argv[4]) if len(sys.argv) > 4 else 1)
