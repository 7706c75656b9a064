"""site.dxf through the CLI, on drawings written by ezdxf (make_site_plans.py)."""
import csv
import os
import subprocess
from pathlib import Path

import pytest

import make_site_plans

SITESIM = os.environ.get("SITESIM", "sitesim")


def sitesim(*args):
    return subprocess.run([SITESIM, *map(str, args)], capture_output=True, text=True, timeout=120)


@pytest.fixture(scope="module")
def plans(tmp_path_factory):
    d = tmp_path_factory.mktemp("dxf")
    make_site_plans.site_plan(d / "site-plan.dxf")
    make_site_plans.plain(d / "plain.dxf", d / "plain-dxf.yaml", d / "plain-yaml.yaml")
    return d


def test_same_site_from_dxf_and_yaml_gives_the_same_roadmap_bytes(plans):
    a, b = plans / "a.json", plans / "b.json"
    for scenario, out in ((plans / "plain-dxf.yaml", a), (plans / "plain-yaml.yaml", b)):
        r = sitesim("roadmap", scenario, "--from", "A", "--to", "B", "--json", out, "--quiet")
        assert r.returncode == 0, r.stderr
    assert a.read_bytes() == b.read_bytes()
    assert len(a.read_bytes()) > 1000  # a real roadmap, not two empty ones


SITE_PLAN_YAML = """sitesim: 1
site:
  dxf: site-plan.dxf
  layers: {boundary: C-PROP, obstacles: [A-BLDG, C-TEMP, C-SPOIL], points: C-PTS}
  points:
    office: [70, 10]
  obstacles:
    - {id: spoil, initially: absent}
    - {id: fence, rect: {min: [100, 60], max: [110, 62]}}
workers:
  - id: w
    radius: 0.3
    speed: 1.2
    trips: [{from: gate, to: store, depart: 0}, {from: office, to: yard, depart: 30}]
activities:
  - {id: clear, duration: 300}
  - {id: heap, after: [clear], duration: 60, layout: {add: [spoil]}}
run: {horizon: 1h}
"""


def test_site_plan_with_arcs_blocks_and_unrelated_layers(plans):
    scenario = plans / "site-plan.yaml"
    scenario.write_text(SITE_PLAN_YAML)
    r = sitesim("validate", scenario)
    assert r.returncode == 0, r.stderr
    # Block A, Block B, the two cabins, spoil (drawn) and fence (YAML).
    assert "ok (6 obstacles" in r.stdout, r.stdout
    # The cabin block's cross LINE (twice) and the CIRCLE-free obstacle layers: only the lines are reported.
    assert "2 entities on the listed layers are not closed polylines" in r.stderr, r.stderr
    out = plans / "run"
    r = sitesim("run", scenario, "-o", out, "--quiet")
    assert r.returncode == 0, r.stderr
    with open(out / "epochs.csv") as f:
        epochs = list(csv.DictReader(f))
    first = epochs[0]["obstacles"].split(";")
    assert sorted(first) == sorted(["Block A", "Block B", "cabin-1", "cabin-2", "fence"]), epochs[0]
    assert any("spoil" in e["obstacles"].split(";") for e in epochs[1:]), epochs
    with open(out / "trips.csv") as f:
        trips = list(csv.DictReader(f))
    assert len(trips) == 2 and all(t["status"] == "safe" for t in trips), trips


@pytest.mark.parametrize("layers, message", [
    ("{boundary: C-PROP, obstacles: [A-BLDX]}", "layer 'A-BLDX' is not in site-plan.dxf (did you mean 'A-BLDG'?)"),
    ("{boundary: A-BLDG}", "layer 'A-BLDG' of site-plan.dxf holds more than one outline"),
    ("{boundary: C-PROP, obstacles: [L-TREES]}", "2 entities on the listed layers are not closed polylines"),
])
def test_layer_errors(plans, layers, message):
    scenario = plans / "layers.yaml"
    scenario.write_text(f"sitesim: 1\nsite:\n  dxf: site-plan.dxf\n  layers: {layers}\n")
    r = sitesim("validate", scenario)
    assert message in r.stderr, r.stderr


def test_open_and_self_intersecting_outlines_name_the_entity(tmp_path):
    import ezdxf
    doc = ezdxf.new("R2000")
    msp = doc.modelspace()
    msp.add_lwpolyline([(0, 0), (50, 0), (50, 50), (0, 50)], close=True, dxfattribs={"layer": "SITE"})
    open_line = msp.add_lwpolyline([(10, 10), (20, 10), (20, 20)], dxfattribs={"layer": "OBST"})
    bow = msp.add_lwpolyline([(30, 30), (40, 40), (40, 30), (30, 40)], close=True, dxfattribs={"layer": "OBST"})
    doc.saveas(tmp_path / "bad.dxf")
    (tmp_path / "s.yaml").write_text("sitesim: 1\nsite:\n  dxf: bad.dxf\n  layers: {boundary: SITE, obstacles: [OBST]}\n")
    r = sitesim("validate", tmp_path / "s.yaml")
    assert r.returncode == 2
    assert f"bad.dxf: entity {open_line.dxf.handle} (LWPOLYLINE on layer 'OBST', line" in r.stderr, r.stderr
    assert "is an open polyline" in r.stderr
    assert f"entity {bow.dxf.handle} (LWPOLYLINE on layer 'OBST'" in r.stderr
    assert "is not a simple polygon: it is self-intersecting" in r.stderr
