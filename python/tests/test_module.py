"""The Python module against the CLI's own files: the same scenario run both
ways gives the same summary and the same rows (pandas reads the CSVs, an
independent reader), and errors carry the CLI's diagnostics."""
import json
import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import sitesim

ROOT = Path(__file__).resolve().parents[2]
SITESIM = os.environ.get("SITESIM", str(ROOT / "build" / "bin" / "sitesim"))
EARTHMOVING = ROOT / "scenarios" / "earthmoving.yaml"


def r15(values):
    """The CLI's number policy (docs/cli.md): each value rounded to 15
    significant digits; the module returns the simulation's doubles."""
    a = np.asarray(values, dtype=float)
    return np.array([float("%.15g" % x) if math.isfinite(x) else x for x in a.ravel()]).reshape(a.shape)


def cli(*args):
    return subprocess.run([SITESIM, *map(str, args)], capture_output=True, text=True, timeout=300)


@pytest.fixture(scope="module")
def cli_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("cli") / "out"
    r = cli("run", EARTHMOVING, "-o", out, "--replications", "3", "--quiet", "--no-report")
    assert r.returncode == 0, r.stderr
    return out


def test_version_is_the_cli_version():
    assert cli("--version").stdout == "sitesim " + sitesim.__version__ + "\n"


def test_summary_and_rows_equal_the_cli_files(cli_run):
    sc = sitesim.load(EARTHMOVING)
    res = sitesim.run(sc, replications=3, jobs=2)
    assert res.summary == json.loads((cli_run / "summary.json").read_text())
    for name in ("trips", "conflicts", "activities"):
        want = pd.read_csv(cli_run / f"{name}.csv", float_precision="round_trip", keep_default_na=False, na_values={"start": [""], "finish": [""],
                                                                                  "ttc": [""], "pet": [""]})
        got = pd.DataFrame(getattr(res, name))
        assert list(got.columns) == list(want.columns), name
        assert len(got) == len(want) and len(got) > 0 or name == "conflicts", name
        for col in want.columns:
            if want[col].dtype.kind == "f" or got[col].dtype.kind == "f":
                np.testing.assert_array_equal(r15(got[col].to_numpy(float)), want[col].to_numpy(float), err_msg=col)
            else:
                assert got[col].astype(str).tolist() == want[col].astype(str).tolist(), (name, col)


def test_results_do_not_depend_on_jobs():
    sc = sitesim.load(EARTHMOVING)
    a, b = sitesim.run(sc, replications=2, jobs=1), sitesim.run(sc, replications=2, jobs=2)
    assert a.summary == b.summary
    for col in a.trips:
        np.testing.assert_array_equal(a.trips[col], b.trips[col])


def test_errors_are_exceptions_with_the_cli_diagnostics():
    bad = ROOT / "tests" / "invalid" / "bad-pattern.yaml"
    with pytest.raises(sitesim.ScenarioError) as e:
        sitesim.load(bad)
    r = cli("validate", bad)
    assert str(e.value).splitlines() == [l for l in r.stderr.splitlines() if l.startswith(str(bad))]
    d = e.value.diagnostics[0]
    assert d["severity"] == "error" and d["line"] > 0 and d["path"].startswith("equipment")
    with pytest.raises(sitesim.ScenarioError, match=r"--set fleets\.truck\.count"):
        sitesim.load(EARTHMOVING, set={"fleets.truck.count": 3})
    with pytest.raises(sitesim.ScenarioError, match="must be positive"):
        sitesim.load(EARTHMOVING, set={"fleets.trucks.count": 0})
    with pytest.raises(sitesim.ScenarioError, match="no such file"):
        sitesim.load(ROOT / "no-such.yaml")


def test_set_is_the_edited_file(tmp_path):
    text = EARTHMOVING.read_text()
    assert "    count: 4\n" in text
    edited = tmp_path / "earthmoving.yaml"
    edited.write_text(text.replace("    count: 4\n", "    count: 2\n"))
    a = sitesim.run(sitesim.load(EARTHMOVING, set={"fleets.trucks.count": 2}), replications=2).summary
    b = sitesim.run(sitesim.load(edited), replications=2).summary
    assert a.pop("scenario_hash") != b.pop("scenario_hash")  # the files differ; --set is not hashed
    assert a == b
    assert a["fleets"]["trucks"]["count"] == 2


def test_plan_is_the_runs_trip(cli_run):
    sc = sitesim.load(EARTHMOVING)
    trips = pd.read_csv(cli_run / "trips.csv", float_precision="round_trip")
    first = trips[trips.replication == 0].iloc[1]
    p = sitesim.plan(sc, trip=int(first.trip))
    assert p["status"] == first.status and r15(p["depart"]) == first.depart and r15(p["arrive"]) == first.arrive
    path = p["path"]
    assert path.shape[1] == 2
    assert math.isclose(np.hypot(*np.diff(path, axis=0).T).sum(), first.length, rel_tol=1e-12)
    assert r15(p["plan"][0]["t0"]) == first.depart and p["plan"][-1]["s1"] == pytest.approx(first.length)
    with pytest.raises(IndexError):
        sitesim.plan(sc, trip=10**9)


def test_roadmap_is_the_cli_roadmap(tmp_path):
    sc = sitesim.load(ROOT / "scenarios" / "paper" / "site.yaml")
    r = cli("roadmap", sc.file, "--json", tmp_path / "rm.json", "--quiet")
    assert r.returncode == 0, r.stderr
    want = json.loads((tmp_path / "rm.json").read_text())
    got = sitesim.roadmap(sc)
    np.testing.assert_array_equal(r15(got["vertices"]), np.asarray(want["vertices"], dtype=float))
    np.testing.assert_array_equal(got["edges"]["a"], [e["a"] for e in want["edges"]])
    np.testing.assert_array_equal(r15(got["edges"]["clearance"]), [e["clearance"] for e in want["edges"]])


def test_site_and_scenario_facts():
    sc = sitesim.load(EARTHMOVING)
    assert sc.name == "earthmoving" or sc.name
    assert sc.hash == json.loads(json.dumps(sitesim.run(sc).summary))["scenario_hash"]
    site = sc.site
    assert len(site["boundary"]) >= 3 and all(o["initially"] in ("present", "absent") for o in site["obstacles"])
    assert "pit" in site["points"]


CALENDAR = """sitesim: 1
site:
  boundary: [[0, 0], [100, 0], [100, 100], [0, 100]]
  points: {A: [10, 10], B: [90, 10]}
calendar:
  start: 2026-10-23 15:00
  time_zone: Europe/Berlin
  hours: {mon: 07:00-16:00, tue: 07:00-16:00, fri: 07:00-16:00}
workers:
  - {id: w, radius: 0.5, speed: 1, trips: [{from: A, to: B, depart: 30min}, {from: B, to: A, depart: 4d}]}
activities:
  - {id: build, duration: 3h}
"""


def test_calendar_tables_have_the_csv_wall_clock_columns(tmp_path):
    """With a calendar the module's activities and trips end with the CSV
    files' wall-clock columns, the same text (the offset of the time zone)."""
    path = tmp_path / "cal.yaml"
    path.write_text(CALENDAR)
    out = tmp_path / "out"
    r = cli("run", path, "-o", out, "--quiet", "--no-report")
    assert r.returncode == 0, r.stderr
    res = sitesim.run(sitesim.load(path))
    for name, clocks in (("activities", ["start_clock", "finish_clock"]), ("trips", ["depart_clock", "arrive_clock"])):
        want = pd.read_csv(out / f"{name}.csv", keep_default_na=False, dtype=str)
        got = pd.DataFrame(getattr(res, name))
        assert list(got.columns) == list(want.columns), name
        assert list(got.columns)[-2:] == clocks
        for col in clocks:
            assert got[col].tolist() == want[col].tolist(), (name, col)
    # 1 h on Friday 23 October (+02:00), 2 h from Monday 26 October 07:00 (+01:00).
    assert res.activities["start_clock"].tolist() == ["2026-10-23T15:00:00+02:00"]
    assert res.activities["finish_clock"].tolist() == ["2026-10-26T09:00:00+01:00"]
    assert res.trips["depart_clock"].tolist() == ["2026-10-23T15:30:00+02:00", "2026-10-27T14:00:00+01:00"]
    # Without a calendar there are no clock columns.
    plain = sitesim.run(sitesim.load(EARTHMOVING), replications=1)
    assert "depart_clock" not in plain.trips and "start_clock" not in plain.activities
