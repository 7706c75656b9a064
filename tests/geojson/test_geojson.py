"""site.geojson, paths.geojson and conflicts.geojson of `sitesim run`, read
with json + shapely + pyproj and matched one to one against the CSVs."""
import csv
import json
import math
import os
import subprocess
from pathlib import Path

import pytest
from pyproj import Geod
from shapely.geometry import LinearRing, shape

SITESIM = os.environ.get("SITESIM", "sitesim")
ROOT = Path(__file__).resolve().parents[2]
GEOD = Geod(ellps="WGS84")
FT = 0.3048

# A site in feet, turned 30 degrees (its +x axis points north-north-east):
# a clockwise and a triangular obstacle, a pile put up mid-run that blocks
# one goal, a truck crossing the walkway (conflicts).
GEO_SITE = """sitesim: 1
name: geojson test site
units: {length: ft}
site:
  geo: {origin: [ORIGIN], rotation: ROTATION}
  boundary: [[0, 0], [300, 0], [300, 200], [0, 200]]
  points:
    a: [20, 100]
    b: [280, 100]
    c: [220, 15]
    d: [220, 185]
    e: [150, 45]
  obstacles:
    - {id: hut, polygon: [[110, 50], [110, 70], [190, 70], [190, 50]]}
    - {id: tri, polygon: [[60, 140], [100, 140], [80, 170]]}
    - {id: pile, rect: {min: [140, 30], max: [160, 48]}, initially: absent}
equipment:
  - {id: truck, radius: 6, speed: 2, route: [c, d], pattern: back-and-forth}
workers:
  - id: w
    radius: 1
    speed: 4
    trips:
      - {from: a, to: b, every: 37, start: 0, until: 30min}
      - {from: b, to: e, every: 7min, start: 1min, until: 30min}
activities:
  - {id: prep, duration: 10min}
  - {id: heap, after: [prep], duration: 20min, layout: {add: [pile]}}
planning: {alternatives: 1}
run: {seed: 3, replications: 2, horizon: 2h}
"""


def sitesim(*args):
    return subprocess.run([SITESIM, *map(str, args)], capture_output=True, text=True, timeout=300)


def run(scenario, out, *extra):
    r = sitesim("run", scenario, "-o", out, "--quiet", *extra)
    assert r.returncode == 0, r.stderr
    return out


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def load(path):
    with open(path) as f:
        return json.load(f)


def same_cell(cell, value):
    """A CSV cell and the property written for it."""
    if value is None:
        return cell == ""
    if isinstance(value, bool):
        return cell == ("true" if value else "false")
    if isinstance(value, (int, float)):
        return cell != "" and float(cell) == float(value)
    # Text cells starting like a formula get a leading ' in the CSV only.
    return cell == value or cell == "'" + value or cell == '"' + value.replace('"', '""') + '"'


def check_rows_match(features, csv_rows, key):
    assert len(features) == len(csv_rows)
    header = list(csv_rows[0].keys()) if csv_rows else []
    for f, row in zip(features, csv_rows):
        p = f["properties"]
        assert [k for k in p if k != "knot_times"] == header, "properties are the CSV's columns, in order"
        for k in header:
            assert same_cell(row[k], p[k]), (key, k, row[k], p[k])


class Local:
    """Local site coordinates: positions are x, y as written."""

    def __init__(self):
        self.unit = 1.0

    def xy(self, pos):
        return pos[0], pos[1]


class Geo:
    """WGS84 lon/lat back to site x, y through the geodesic from the origin:
    an azimuthal equidistant projection keeps distance and azimuth from its
    centre, so this is an independent inverse of the writer's projection."""

    def __init__(self, lat, lon, rotation, metres_per_unit):
        self.lat, self.lon, self.rotation, self.unit = lat, lon, rotation, metres_per_unit

    def xy(self, pos):
        lon, lat = pos
        assert -180 <= lon <= 180 and -90 <= lat <= 90
        az, _, dist = GEOD.inv(self.lon, self.lat, lon, lat)
        theta = math.radians(self.rotation - az)  # counter-clockwise from the site's +x axis
        d = dist / self.unit
        return d * math.cos(theta), d * math.sin(theta)


def close(proj, pos, x, y):
    """Within 1 mm on the ground."""
    px, py = proj.xy(pos)
    return math.hypot(px - x, py - y) * proj.unit <= 1e-3


def check_outputs(out, proj, replications):
    site, paths, conflicts = (load(out / n) for n in ("site.geojson", "paths.geojson", "conflicts.geojson"))
    for doc in (site, paths, conflicts):
        assert doc["type"] == "FeatureCollection"
        for f in doc["features"]:
            assert f["type"] == "Feature"
            if f["geometry"] is not None:
                assert shape(f["geometry"]).is_valid or f["geometry"]["type"] == "LineString"
        if isinstance(proj, Local):
            assert doc["sitesim:crs"] == "local site coordinates"
        else:
            assert "sitesim:crs" in doc and "WGS84" in doc["sitesim:crs"]
            assert "crs" not in doc  # RFC 7946 has no crs member

    # trips.csv <-> paths.geojson, trajectories.csv <-> the LineStrings.
    trips = [r for r in rows(out / "trips.csv") if int(r["replication"]) in replications]
    check_rows_match(paths["features"], trips, "trip")
    knots = {}
    for r in rows(out / "trajectories.csv"):
        knots.setdefault((r["replication"], r["trip"]), []).append(r)
    for f, row in zip(paths["features"], trips):
        ks = knots.get((row["replication"], row["trip"]), [])
        g = f["geometry"]
        if not ks:
            assert g is None and row["status"] == "unreachable"
            continue
        coords = g["coordinates"] if g["type"] == "LineString" else [g["coordinates"]]
        assert len(coords) == len(ks) == len(f["properties"]["knot_times"])
        for pos, k, t in zip(coords, ks, f["properties"]["knot_times"]):
            assert float(k["t"]) == t
            assert close(proj, pos, float(k["x"]), float(k["y"])), (pos, k)
    assert any(f["geometry"] for f in paths["features"])

    # conflicts.csv <-> conflicts.geojson.
    crow = [r for r in rows(out / "conflicts.csv") if int(r["replication"]) in replications]
    check_rows_match(conflicts["features"], crow, "conflict")
    for f, row in zip(conflicts["features"], crow):
        assert f["geometry"]["type"] == "Point"
        assert close(proj, f["geometry"]["coordinates"], float(row["x"]), float(row["y"]))

    # site.geojson: valid, closed, counter-clockwise polygons; obstacles per epoch as epochs.csv lists them.
    kinds = {}
    for f in site["features"]:
        kinds.setdefault(f["properties"]["kind"], []).append(f)
        if f["geometry"]["type"] == "Polygon":
            ring = f["geometry"]["coordinates"][0]
            assert ring[0] == ring[-1], "closed ring"
            assert len(f["geometry"]["coordinates"]) == 1
            assert shape(f["geometry"]).is_valid
            assert LinearRing(ring).is_ccw, "RFC 7946: exterior rings counter-clockwise"
    assert len(kinds["boundary"]) == 1 and kinds["roadmap"]
    epochs = [r for r in rows(out / "epochs.csv") if int(r["replication"]) in replications]
    drawn = {}
    for f in kinds["obstacle"]:
        p = f["properties"]
        drawn.setdefault((str(p["replication"]), str(p["epoch"])), []).append(p)
    assert len(drawn) == len([e for e in epochs if e["obstacles"]])
    for e in epochs:
        got = drawn.get((e["replication"], e["epoch"]), [])
        assert [p["id"] for p in got] == ([i for i in e["obstacles"].split(";")] if e["obstacles"] else [])
        for p in got:
            assert p["start"] == float(e["start"]) and p["end"] >= p["start"]
    layouts = {f["properties"]["layout"] for f in kinds["roadmap"]}
    assert {p["layout"] for ps in drawn.values() for p in ps} <= layouts
    return site, paths, conflicts


@pytest.fixture(scope="module")
def geo_site(tmp_path_factory):
    d = tmp_path_factory.mktemp("geo")
    text = GEO_SITE.replace("ORIGIN", "48.8566, 2.3522").replace("ROTATION", "30")
    (d / "geo.yaml").write_text(text)
    (d / "local.yaml").write_text(text.replace("  geo: {origin: [48.8566, 2.3522], rotation: 30}\n", ""))
    return d


def test_geo_site_matches_the_csvs_within_a_millimetre(geo_site):
    out = run(geo_site / "geo.yaml", geo_site / "out-geo", "--geojson", "all")
    proj = Geo(48.8566, 2.3522, 30.0, FT)
    site, paths, conflicts = check_outputs(out, proj, {0, 1})
    assert conflicts["features"], "the truck crosses the walkway"
    assert any(f["geometry"] is None for f in paths["features"]), "the pile blocks a goal: an unreachable trip"
    # The boundary's corners, in order, back on the site.
    boundary = next(f for f in site["features"] if f["properties"]["kind"] == "boundary")
    ring = boundary["geometry"]["coordinates"][0]
    assert [tuple(round(v, 3) for v in proj.xy(p)) for p in ring] == [
        (0, 0), (300, 0), (300, 200), (0, 200), (0, 0)]
    # The site's +x axis at bearing 30 degrees: (300, 0) lies north-north-east of the origin.
    az, _, dist = GEOD.inv(2.3522, 48.8566, *ring[1])
    assert abs(az - 30.0) < 1e-4 and abs(dist - 300 * FT) < 1e-3  # 1e-9 degree rounding: 0.1 mm
    # 1e-9 degree: no position has more than nine decimals.
    for doc in (site, paths, conflicts):
        for f in doc["features"]:
            g = f["geometry"]
            if g is None:
                continue
            flat = json.dumps(g["coordinates"]).replace("[", " ").replace("]", " ").replace(",", " ").split()
            assert all(len(v.split(".")[1]) <= 9 for v in flat if "." in v and "e" not in v)
    assert site["sitesim:geo"]["origin"] == [48.8566, 2.3522] and site["sitesim:geo"]["rotation"] == 30


def test_local_site_says_so_and_matches_the_csvs(geo_site):
    out = run(geo_site / "local.yaml", geo_site / "out-local", "--geojson", "all")
    site, paths, _ = check_outputs(out, Local(), {0, 1})
    assert site["sitesim:length_unit"] == "ft"
    # Local positions are the CSV numbers exactly.
    hut = next(f for f in site["features"] if f["properties"].get("id") == "hut")
    assert sorted(map(tuple, hut["geometry"]["coordinates"][0][:4])) == [(110, 50), (110, 70), (190, 50), (190, 70)]


def test_shipped_scenario_with_replications_and_byte_identical_across_jobs(tmp_path):
    scenario = ROOT / "scenarios" / "earthmoving.yaml"
    a = run(scenario, tmp_path / "j1", "--replications", "3", "--jobs", "1", "--geojson", "all")
    b = run(scenario, tmp_path / "j2", "--replications", "3", "--jobs", "2", "--geojson", "all")
    for name in ("site.geojson", "paths.geojson", "conflicts.geojson"):
        assert (a / name).read_bytes() == (b / name).read_bytes(), name
    check_outputs(a, Local(), {0, 1, 2})


def test_default_is_the_report_replication_only(tmp_path):
    scenario = ROOT / "scenarios" / "earthmoving.yaml"
    out = run(scenario, tmp_path / "r", "--replications", "3", "--report-replication", "2")
    _, paths, _ = check_outputs(out, Local(), {2})
    assert {f["properties"]["replication"] for f in paths["features"]} == {2}
    assert load(out / "paths.geojson")["sitesim:replications"] == "report"


def test_none_writes_no_geojson_and_bad_values_are_usage_errors(tmp_path):
    scenario = ROOT / "scenarios" / "earthmoving.yaml"
    for flag in (["--geojson", "none"], ["--no-geojson"]):
        out = run(scenario, tmp_path / flag[-1].strip("-"), *flag)
        assert not list(out.glob("*.geojson"))
        assert (out / "trips.csv").exists()
    r = sitesim("run", scenario, "-o", tmp_path / "bad", "--quiet", "--geojson", "every")
    assert r.returncode == 2 and "--geojson" in r.stderr
    r = sitesim("run", scenario, "-o", tmp_path / "bad", "--quiet", "--geojson", "all", "--no-geojson")
    assert r.returncode == 2


@pytest.mark.parametrize("origin,rotation", [("-33.8688, 151.2093", "-75"), ("0, 179.99", "180"), ("89.5, -45", "0")])
def test_other_places_and_rotations(geo_site, origin, rotation):
    lat, lon = (float(v) for v in origin.split(","))
    d = geo_site / ("p" + origin.replace(",", "_").replace(" ", "") + "_" + rotation)
    d.mkdir()
    (d / "s.yaml").write_text(GEO_SITE.replace("ORIGIN", origin).replace("ROTATION", rotation))
    out = run(d / "s.yaml", d / "out")
    check_outputs(out, Geo(lat, lon, float(rotation), FT), {0})


def test_calendar_adds_the_wall_clock_with_its_offset(geo_site, tmp_path):
    """With a calendar in a time zone, paths.geojson carries trips.csv's
    depart_clock and arrive_clock (with the UTC offset) like the CSV, byte
    for byte the same across --jobs."""
    text = (geo_site / "geo.yaml").read_text().replace(
        "activities:\n",
        "calendar:\n  start: 2026-03-29 01:50\n  time_zone: Europe/Berlin\n"
        "  hours: {sun: 00:00-24:00, mon: 00:00-24:00}\n"
        "activities:\n")
    (tmp_path / "cal.yaml").write_text(text)
    a = run(tmp_path / "cal.yaml", tmp_path / "j1", "--geojson", "all", "--jobs", "1")
    b = run(tmp_path / "cal.yaml", tmp_path / "j2", "--geojson", "all", "--jobs", "2")
    for name in ("paths.geojson", "trips.csv", "activities.csv"):
        assert (a / name).read_bytes() == (b / name).read_bytes(), name
    _, paths, _ = check_outputs(a, Geo(48.8566, 2.3522, 30, FT), {0, 1})
    clocks = [f["properties"]["depart_clock"] for f in paths["features"]]
    # 01:50 +01:00 at t = 0; ten minutes later the clocks read 03:00 +02:00.
    for f in paths["features"]:
        p = f["properties"]
        expect = "2026-03-29T01:" if p["depart"] < 600 else "2026-03-29T0"
        assert p["depart_clock"].startswith(expect), p
        assert p["depart_clock"].endswith("+01:00" if p["depart"] < 600 else "+02:00"), p
    assert any(c.endswith("+02:00") for c in clocks) and any(c.endswith("+01:00") for c in clocks)
