"""DXF fixtures for the site.dxf tests, written with ezdxf (an independent DXF
writer): a real-looking site plan with arcs, blocks and unrelated layers, and a
plain drawing with its YAML twin for the roadmap comparison."""
import math
import sys
from pathlib import Path

import ezdxf


def bulge(angle_deg):
    """The bulge of an arc of this included angle (DXF: tan(angle / 4))."""
    return math.tan(math.radians(angle_deg) / 4)


def site_plan(path):
    doc = ezdxf.new("R2010", setup=True)
    doc.header["$INSUNITS"] = 6  # metres
    for name in ("C-PROP", "A-BLDG", "C-TEMP", "C-SPOIL", "C-PTS", "A-ANNO", "A-ANNO-DIMS", "L-TREES", "A-HATCH"):
        doc.layers.add(name)
    msp = doc.modelspace()
    # The property line: a quarter-circle corner of radius 20 at the north-east.
    msp.add_lwpolyline([(0, 0, 0), (180, 0, 0), (180, 100, bulge(90)), (160, 120, 0), (0, 120, 0)],
                       format="xyb", close=True, dxfattribs={"layer": "C-PROP"})
    # Buildings with MTEXT and TEXT names; block B has a bay with a half-circle end.
    msp.add_lwpolyline([(20, 20), (60, 20), (60, 50), (20, 50)], close=True, dxfattribs={"layer": "A-BLDG"})
    msp.add_mtext(r"{\fArial|b1|i0;Block\~A}", dxfattribs={"layer": "A-BLDG", "insert": (30, 40), "char_height": 2})
    msp.add_lwpolyline([(90, 20, 0), (130, 20, 0), (130, 40, 0), (110, 40, bulge(180)), (100, 40, 0), (90, 40, 0)],
                       format="xyb", close=True, dxfattribs={"layer": "A-BLDG"})
    msp.add_text("Block B", dxfattribs={"layer": "A-BLDG", "height": 2}).set_placement((95, 25))
    # Site cabins: one block inserted twice (the second turned 90 degrees), named by texts beside the block.
    cabin = doc.blocks.new("SITE-CABIN", base_point=(0, 0))
    cabin.add_lwpolyline([(0, 0), (8, 0), (8, 3), (0, 3)], close=True, dxfattribs={"layer": "0"})
    cabin.add_line((0, 0), (8, 3), dxfattribs={"layer": "0"})  # a cross line: not an outline, ignored
    msp.add_blockref("SITE-CABIN", (20, 80), dxfattribs={"layer": "C-TEMP"})
    msp.add_blockref("SITE-CABIN", (45, 75), dxfattribs={"layer": "C-TEMP", "rotation": 90})
    msp.add_text("cabin-1", dxfattribs={"layer": "C-TEMP", "height": 1}).set_placement((22, 81))
    msp.add_text("cabin-2", dxfattribs={"layer": "C-TEMP", "height": 1}).set_placement((43, 77))
    # A spoil heap as an old-style POLYLINE with a bulged side; the scenario makes it absent at first.
    msp.add_polyline2d([(140, 60, 0, 0, 0), (165, 60, 0, 0, bulge(60)), (165, 80, 0, 0, 0), (140, 80, 0, 0, 0)],
                       format="xyseb", close=True, dxfattribs={"layer": "C-SPOIL"})
    msp.add_text("spoil", dxfattribs={"layer": "C-SPOIL", "height": 2}).set_placement((150, 70))
    # Named points.
    msp.add_text("gate", dxfattribs={"layer": "C-PTS", "height": 1}).set_placement((5, 60))
    msp.add_mtext(r"\A1;{\H1.5x;store}", dxfattribs={"layer": "C-PTS", "insert": (150, 20)})
    msp.add_text("yard", dxfattribs={"layer": "C-PTS", "height": 1}).set_placement((80, 100))
    # Unrelated layers and entities that must be ignored.
    msp.add_circle((120, 90), 3, dxfattribs={"layer": "L-TREES"})
    msp.add_circle((140, 100), 4, dxfattribs={"layer": "L-TREES"})
    msp.add_lwpolyline([(70, 60), (80, 60), (80, 70), (70, 70)], close=True, dxfattribs={"layer": "A-HATCH"})
    hatch = msp.add_hatch(color=3, dxfattribs={"layer": "A-HATCH"})
    hatch.paths.add_polyline_path([(70, 60), (80, 60), (80, 70), (70, 70)], is_closed=True)
    dim = msp.add_linear_dim(base=(20, 10), p1=(20, 20), p2=(60, 20), dxfattribs={"layer": "A-ANNO-DIMS"})
    dim.render()
    arrow = doc.blocks.new("NORTH-ARROW")
    arrow.add_lwpolyline([(0, 0), (2, 0), (1, 5)], close=True)
    msp.add_blockref("NORTH-ARROW", (170, 110), dxfattribs={"layer": "A-ANNO"})
    msp.add_text("SITE PLAN 1:500", dxfattribs={"layer": "A-ANNO", "height": 3}).set_placement((60, 110))
    doc.layout("Layout1").add_text("paper", dxfattribs={"layer": "C-PTS"}).set_placement((10, 10))
    doc.saveas(path)


PLAIN_BOUNDARY = [(0, 0), (120, 0), (120, 80), (0, 80)]
PLAIN_OBSTACLES = [("hut", [(20, 20), (45, 20), (45, 35), (20, 35)]),
                   ("store", [(70, 40), (95, 40), (95, 52.5), (82.5, 60), (70, 60)])]
PLAIN_PAD = [(0, 0), (12, 0), (12, 8), (0, 8)]  # a block, inserted at (30, 55) with no rotation or scale
PLAIN_POINTS = [("A", (5, 5)), ("B", (110, 70))]


def plain(dxf_path, yaml_dxf_path, yaml_path):
    doc = ezdxf.new("R2000")
    msp = doc.modelspace()
    msp.add_lwpolyline(PLAIN_BOUNDARY, close=True, dxfattribs={"layer": "SITE"})
    for name, pts in PLAIN_OBSTACLES:
        msp.add_lwpolyline(pts, close=True, dxfattribs={"layer": "OBST"})
        cx = sum(p[0] for p in pts) / len(pts)
        cy = sum(p[1] for p in pts) / len(pts)
        msp.add_text(name, dxfattribs={"layer": "OBST"}).set_placement((cx, cy))
    pad = doc.blocks.new("PAD")
    pad.add_lwpolyline(PLAIN_PAD, close=True)
    msp.add_blockref("PAD", (30, 55), dxfattribs={"layer": "OBST"})
    msp.add_text("pad", dxfattribs={"layer": "OBST"}).set_placement((35, 58))
    for name, p in PLAIN_POINTS:
        msp.add_text(name, dxfattribs={"layer": "PTS"}).set_placement(p)
    doc.saveas(dxf_path)
    rest = ("workers:\n  - id: w\n    radius: 0.3\n    speed: 1.2\n"
            "    trips: [{from: A, to: B, depart: 0}]\n"
            "planning: {sample_spacing: 2}\n")
    Path(yaml_dxf_path).write_text(
        "sitesim: 1\nsite:\n  dxf: plain.dxf\n  scale: 1\n"
        "  layers: {boundary: SITE, obstacles: [OBST], points: PTS}\n" + rest)
    pad = [(x + 30, y + 55) for x, y in PLAIN_PAD]
    fmt = lambda pts: "[" + ", ".join(f"[{x!r}, {y!r}]" for x, y in pts) + "]"
    obstacles = "".join(f"    - {{id: {n}, polygon: {fmt(p)}}}\n" for n, p in PLAIN_OBSTACLES + [("pad", pad)])
    points = "".join(f"    {n}: [{x!r}, {y!r}]\n" for n, (x, y) in PLAIN_POINTS)
    Path(yaml_path).write_text(
        "sitesim: 1\nsite:\n  boundary: " + fmt(PLAIN_BOUNDARY) + "\n  points:\n" + points +
        "  obstacles:\n" + obstacles + rest)


if __name__ == "__main__":
    out = Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    site_plan(out / "site-plan.dxf")
    plain(out / "plain.dxf", out / "plain-dxf.yaml", out / "plain-yaml.yaml")
