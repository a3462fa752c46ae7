#!/usr/bin/env python3
"""Draws the ninja rope's terrain level, assets/levels/cavern.png.

A cavern 400 x 225 pixels (32 x 18 m at 8 cm a pixel, as ninja_rope_terrain.json
places it): rolling ground, a wall at each end, a cliff with a ledge on the right, a
rock ceiling with stalactites, a square rock floating under it (sharp corners for the
rope to wrap round), a floating island and a pillar. Opaque pixels are ground, clear
pixels air. Deterministic (no randomness), and only the Python standard library: the
PNG is written with zlib.

    python3 assets/levels/draw_cavern.py            # writes assets/levels/cavern.png
    python3 assets/levels/draw_cavern.py out.png
"""

import math
import os
import struct
import sys
import zlib

WIDTH, HEIGHT = 400, 225  # pixels; y counts up from the bottom row in the shapes below


def ground_height(x):
    rolling = 30 + 9 * math.sin(x / 37.0) + 5 * math.sin(x / 13.0 + 1.0) + 2 * math.sin(x / 5.3)
    # Flat where the worm starts (x 40 .. 80), blending into the hills over 12 pixels.
    flat = min(1.0, max(0.0, min(x - 28, 92 - x) / 12.0))
    return flat * 34 + (1 - flat) * rolling


def ceiling_height(x):
    return 176 - 10 * math.sin(x / 23.0 + 0.5) - 5 * math.sin(x / 7.1)


def stalactite_depth(x):
    """How far a stalactite hangs below the ceiling at column x (0 between them)."""
    depth = 0.0
    for tip, half_width, length in ((62, 9, 26), (118, 7, 18), (268, 10, 30), (300, 6, 14)):
        d = abs(x - tip)
        if d < half_width:
            depth = max(depth, length * (1 - d / half_width))
    return depth


def solid(x, y):
    """Whether pixel (x, y) is ground, y counted from the bottom."""
    if y < ground_height(x):
        return True
    if x < 16 + 3 * math.sin(y / 6.0) and y < 135:  # the left wall
        return True
    if x > 338 + 5 * math.sin(y / 9.0) and y < 118:  # the right cliff
        return True
    if x > 318 and 104 <= y < 118:  # its ledge
        return True
    if x > 386 + 2 * math.sin(y / 5.0) and y < 168:  # the wall at the right end
        return True
    if x < 336 and y > ceiling_height(x) - stalactite_depth(x):  # the ceiling
        return True
    if 176 <= x < 212 and 116 <= y < 136:  # the square rock under the ceiling
        return True
    if ((x - 262) / 24.0) ** 2 + ((y - 64) / 8.0) ** 2 < 1.0:  # the floating island
        return True
    if 96 <= x < 108 and y < 58 - 0.25 * abs(x - 102):  # the pillar
        return True
    return False


def png(width, height, rows):
    """A PNG file's bytes: 8-bit RGBA, rows from the top."""
    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    raw = b"".join(b"\x00" + row for row in rows)  # filter 0 on every row
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "cavern.png")
    earth, air = bytes((139, 94, 60, 255)), bytes((0, 0, 0, 0))
    rows = []
    for row in range(HEIGHT):
        y = HEIGHT - 1 - row  # image rows run from the top
        rows.append(b"".join(earth if solid(x + 0.5, y + 0.5) else air for x in range(WIDTH)))
    with open(out, "wb") as f:
        f.write(png(WIDTH, HEIGHT, rows))
    print(f"{out}: {WIDTH} x {HEIGHT} pixels")


if __name__ == "__main__":
    main()
