"""A site plan written by ezdxf, read through site.dxf and checked with shapely
against the drawing's exact geometry: arcs within the stated 0.01 tolerance,
blocks exploded where they are inserted, names from the texts."""
import math
import sys
from pathlib import Path

import pytest
from shapely.geometry import Point, Polygon

import sitesim

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tests" / "dxf"))
import make_site_plans  # noqa: E402

TOL = 0.01  # docs/scenario-format.md, section 4.1


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    d = tmp_path_factory.mktemp("plan")
    make_site_plans.site_plan(d / "site-plan.dxf")
    (d / "s.yaml").write_text("sitesim: 1\nsite:\n  dxf: site-plan.dxf\n"
                              "  layers: {boundary: C-PROP, obstacles: [A-BLDG, C-TEMP, C-SPOIL], points: C-PTS}\n")
    sc = sitesim.load(d / "s.yaml")
    assert sc.warnings and "2 entities on the listed layers" in sc.warnings[0]["message"]
    return sc.site


def obstacle(site, name):
    return Polygon(next(o["polygon"] for o in site["obstacles"] if o["id"] == name))


def test_ids_come_from_texts_in_drawing_order(site):
    assert [o["id"] for o in site["obstacles"]] == ["Block A", "Block B", "cabin-1", "cabin-2", "spoil"]
    assert site["points"] == {"gate": (5.0, 60.0), "store": (150.0, 20.0), "yard": (80.0, 100.0)}


def test_arcs_are_within_the_tolerance(site):
    # Block B: a 40 x 20 rectangle with a half-circle bay of radius 5 on (100..110, 40).
    b = obstacle(site, "Block B")
    exact = Point(105, 40).buffer(5, resolution=4096).union(Polygon([(90, 20), (130, 20), (130, 40), (90, 40)]))
    assert b.is_valid and b.symmetric_difference(exact).area < math.pi * 5 * TOL
    assert b.hausdorff_distance(exact) <= TOL + 1e-9
    # The property line's quarter circle of radius 20 about (160, 100).
    boundary = Polygon(site["boundary"])
    corner = [p for p in site["boundary"] if p[0] > 160 and p[1] > 100]
    assert corner and all(abs(math.dist(p, (160, 100)) - 20) < 1e-9 for p in corner)
    assert abs(boundary.area - (180 * 120 - 400 + math.pi * 400 / 4)) < math.pi * 20 / 2 * TOL


def test_blocks_are_exploded_where_inserted(site):
    assert obstacle(site, "cabin-1").equals(Polygon([(20, 80), (28, 80), (28, 83), (20, 83)]))
    turned = obstacle(site, "cabin-2")  # rotated 90 degrees about its insertion point (45, 75)
    assert turned.hausdorff_distance(Polygon([(45, 75), (45, 83), (42, 83), (42, 75)])) < 1e-12
