#!/usr/bin/env python3
"""Counts the pixels of a PNG (8-bit RGB or RGBA, not interlaced, as headless
Chromium writes its screenshots) that are within TOL of the colour #RRGGBB,
in the rows above MAX_Y. Prints "WIDTH HEIGHT COUNT".
Usage: png_colour_count.py FILE.png RRGGBB MAX_Y [TOL]
"""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit("not a PNG: " + path)
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour not in (2, 6) or interlace:
        raise SystemExit("unsupported PNG layout")
    channels = 3 if colour == 2 else 4
    raw, stride = zlib.decompress(idat), width * channels
    rows, prev, at = [], bytearray(stride), 0
    for _ in range(height):
        kind, line = raw[at], bytearray(raw[at + 1:at + 1 + stride])
        at += 1 + stride
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b, c = prev[i], prev[i - channels] if i >= channels else 0
            if kind == 1: line[i] = (line[i] + a) & 255
            elif kind == 2: line[i] = (line[i] + b) & 255
            elif kind == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return width, height, channels, rows


def main():
    path, hexcolour, max_y = sys.argv[1], sys.argv[2], int(sys.argv[3])
    tol = int(sys.argv[4]) if len(sys.argv) > 4 else 40
    target = [int(hexcolour[i:i + 2], 16) for i in (0, 2, 4)]
    width, height, channels, rows = read_png(path)
    count = 0
    for line in rows[:max_y]:
        for x in range(width):
            px = line[x * channels:x * channels + 3]
            if all(abs(px[k] - target[k]) <= tol for k in range(3)):
                count += 1
    print(width, height, count)


if __name__ == "__main__":
    main()
