#!/usr/bin/env python3
"""The horizontal extent of the pixels of a PNG within TOL of the colour
#RRGGBB (read with png_colour_count.read_png). Prints "WIDTH HEIGHT X0 X1 COUNT"
(X0 = X1 = -1 when no pixel matches).
Usage: png_extent.py FILE.png RRGGBB [TOL]
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_colour_count import read_png  # noqa: E402


def main():
    path, hexcolour = sys.argv[1], sys.argv[2]
    tol = int(sys.argv[3]) if len(sys.argv) > 3 else 2
    target = [int(hexcolour[i:i + 2], 16) for i in (0, 2, 4)]
    width, height, channels, rows = read_png(path)
    x0, x1, count = -1, -1, 0
    for line in rows:
        for x in range(width):
            px = line[x * channels:x * channels + 3]
            if all(abs(px[k] - target[k]) <= tol for k in range(3)):
                count += 1
                x0 = x if x0 < 0 else min(x0, x)
                x1 = max(x1, x)
    print(width, height, x0, x1, count)


if __name__ == "__main__":
    main()
