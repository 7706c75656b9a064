#!/usr/bin/env python3
"""Scenario files for timing `sitesim validate` on large inputs (docs/performance.md,
"Validation of large files"). Usage: bench/gen_validate_inputs.py DIR"""
import math
import os
import sys

HEADER = "sitesim: 1\nsite:\n  boundary: [[0, 0], [1000, 0], [1000, 1000], [0, 1000]]\n"
CAP = 16 * 1024 * 1024  # the loader's file size limit


def unknown_keys(n):
    return HEADER + "".join(f"k{i}: 1\n" for i in range(n))


def keys_up_to_cap():
    """As many unknown keys in one map as fit in the 16 MiB cap (about 1.27 million)."""
    out, size, i = [HEADER, "planning:\n"], len(HEADER) + 10, 0
    while True:
        line = f"  x{i}: 1\n"
        if size + len(line) > CAP - 4096:
            return "".join(out)
        out.append(line)
        size += len(line)
        i += 1


def points(n):
    return HEADER + "  points:\n" + "".join(
        f"    p{i}: [{i % 1000 + 0.5}, {(i // 1000) % 1000 + 0.25}]\n" for i in range(n))


def star_obstacle(n):
    pts = []
    for i in range(n):
        a, r = 2 * math.pi * i / n, 300 if i % 2 == 0 else 250
        pts.append(f"[{500 + r * math.cos(a):.6f}, {500 + r * math.sin(a):.6f}]")
    return (HEADER + "  obstacles:\n    - id: star\n      polygon: [" + ", ".join(pts) + "]\n"
            "workers:\n  - id: w\n    radius: 0.5\n    speed: 1\n    trips: [{from: [10, 10], to: [990, 990]}]\n"
            "run: {horizon: 1h}\n")


def slanted_comb(teeth):
    """Long slanted teeth: every edge's bounding box overlaps thousands of others."""
    s, d, pts = 600.0, 200.0 / teeth, []
    for k in range(teeth):
        x = 100 + k * d
        pts += [(x, 120), (x + s, 900), (x + s + d / 2, 900), (x + d / 2, 120)]
    pts += [(100 + (teeth - 1) * d + d / 2, 100), (100, 100)]
    return (HEADER + "  obstacles:\n    - id: comb\n      polygon: [" +
            ", ".join(f"[{x:.6f}, {y:g}]" for x, y in pts) + "]\n")


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    files = {
        "unknown-keys-40k.yaml": unknown_keys(40000),
        "keys-1m.yaml": keys_up_to_cap(),
        "points-100k.yaml": points(100000),
        "obstacle-100k.yaml": star_obstacle(100000),
        "comb-100k.yaml": slanted_comb(25000),
    }
    for name, text in files.items():
        with open(os.path.join(out, name), "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
