#!/usr/bin/env python3
"""Generates the flight lab's two textures procedurally (no outside images, no third-party modules):

  fuselage.png  256x256  light metal panels with seams and rivets, a black anti-glare nose cap
                         (texture v < 0.1, the superellipsoid's nose pole) and a dark stripe along
                         the top (u ~ 0.75), mapped onto the fuselage by its (u, v) parameters.
  ground.png    256x256  stone paving: 4x4 slabs with mortar joints, per-slab tone and grain.

Deterministic (fixed seeds): rerunning reproduces the committed files byte for byte.
Usage: python3 assets/textures/make_textures.py [OUTPUT_DIR]
"""
import os
import random
import struct
import sys
import zlib


def write_png(path, width, height, rgb_rows):
    raw = b"".join(b"\x00" + bytes(row) for row in rgb_rows)

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def clamp8(x):
    return max(0, min(255, int(round(x))))


def fuselage(size=256):
    rng = random.Random(415)
    rows = []
    panel = 32
    for y in range(size):
        v = 1.0 - (y + 0.5) / size  # PNG row 0 is the top; texture v = 0 is the bottom row
        row = []
        for x in range(size):
            u = (x + 0.5) / size
            shade = 0.88 + 0.05 * rng.random()
            px, py = x % panel, y % (panel * 2)
            if px == 0 or py == 0:
                shade = 0.55  # panel seam
            elif (px in (3, panel - 3)) and (py % 6 == 3):
                shade = 0.70  # rivet
            color = [shade, shade, shade]
            if abs(u - 0.75) < 0.035:  # stripe along the top of the fuselage
                color = [0.30 * c for c in color]
            if v < 0.10:  # nose cap
                color = [0.08, 0.08, 0.09]
            elif v > 0.96:  # tail cone
                color = [0.45, 0.45, 0.45]
            row += [clamp8(255 * c) for c in color]
        rows.append(row)
    return rows


def ground(size=256):
    rng = random.Random(2006)
    slabs = 4
    slab = size // slabs
    tones = [[0.78 + 0.16 * rng.random() for _ in range(slabs)] for _ in range(slabs)]
    rows = []
    for y in range(size):
        row = []
        for x in range(size):
            sx, sy = x // slab, y // slab
            jx, jy = x % slab, y % slab
            if jx < 2 or jy < 2:
                base = [0.42, 0.40, 0.36]  # mortar
            else:
                t = tones[sy][sx] * (0.93 + 0.07 * rng.random())
                base = [0.82 * t, 0.80 * t, 0.72 * t]
            row += [clamp8(255 * c) for c in base]
        rows.append(row)
    return rows


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    write_png(os.path.join(out, "fuselage.png"), 256, 256, fuselage())
    write_png(os.path.join(out, "ground.png"), 256, 256, ground())


if __name__ == "__main__":
    main()
