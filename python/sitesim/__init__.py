"""sitesim for notebooks: load a scenario, run it, plan a trip, build a roadmap.

    import sitesim, pandas
    sc = sitesim.load("scenarios/earthmoving.yaml", set={"fleets.trucks.count": 3})
    res = sitesim.run(sc, replications=10, jobs=2)
    res.summary["conflicts"]["residual"]
    pandas.DataFrame(res.trips)

See docs/python.md.
"""
import json as _json

from . import _native

__version__ = _native.version
Scenario = _native.Scenario

__all__ = ["ScenarioError", "Scenario", "Result", "load", "run", "plan", "roadmap", "__version__"]


class ScenarioError(ValueError):
    """Bad input: the message holds every diagnostic, one a line, as the CLI prints them;
    `diagnostics` holds them as dicts (severity, file, line, column, path, message, text)."""

    def __init__(self, diagnostics):
        self.diagnostics = list(diagnostics)
        super().__init__("\n".join(d["text"] for d in self.diagnostics))


class Result:
    """What sitesim.run returns. `summary` is summary.json as a dict; `activities`,
    `trips` and `conflicts` are the CSV files' columns as NumPy arrays (NaN for an
    empty number cell, "" for an empty text cell), so `pandas.DataFrame(res.trips)`
    is trips.csv (with a calendar, its wall-clock columns included)."""

    def __init__(self, raw, columns):
        self.summary = _json.loads(raw["summary"])
        # With a calendar the tables end with wall-clock columns, as the CSV files do.
        clocks = _CLOCK_COLUMNS if raw["calendar"] else {}
        self.activities = _arrays(raw["activities"], columns["activities"] + clocks.get("activities", []))
        self.trips = _arrays(raw["trips"], columns["trips"] + clocks.get("trips", []))
        self.conflicts = _arrays(raw["conflicts"], columns["conflicts"])

    def __repr__(self):
        return "<sitesim.Result: %d trips, %d conflicts>" % (len(self.trips["trip"]), len(self.conflicts["trip"]))


# The CSV files' columns (docs/cli.md) and their NumPy types, so that an empty
# table still has every column.
_COLUMNS = {
    "activities": [("replication", "i8"), ("activity", "U"), ("start", "f8"), ("finish", "f8"), ("cycles", "i8"),
                   ("finished", "?"), ("down_time", "f8")],
    "trips": [("replication", "i8"), ("trip", "i8"), ("worker", "U"), ("source", "U"), ("activity", "U"),
              ("epoch", "i8"), ("depart", "f8"), ("status", "U"), ("reason", "U"), ("length", "f8"),
              ("arrive", "f8"), ("wait", "f8"), ("naive_arrive", "f8"), ("alternatives", "i8"),
              ("naive_conflicts", "i8"), ("residual_conflicts", "i8"), ("exposure", "f8"), ("min_clearance", "f8"),
              ("shortest_length", "f8"), ("shortest_arrive", "f8"), ("detour", "f8")],
    "conflicts": [("replication", "i8"), ("trip", "i8"), ("worker", "U"), ("body", "U"), ("kind", "U"),
                  ("begin", "f8"), ("end", "f8"), ("min_separation", "f8"), ("x", "f8"), ("y", "f8"),
                  ("ttc", "f8"), ("pet", "f8"), ("part", "U")],
}

# With a calendar (docs/scenario-format.md section 9.7): local site time, ISO
# 8601 (with the offset when the calendar has a time zone), "" where empty.
_CLOCK_COLUMNS = {
    "activities": [("start_clock", "U"), ("finish_clock", "U")],
    "trips": [("depart_clock", "U"), ("arrive_clock", "U")],
}


def _arrays(cols, spec):
    import numpy as np
    return {name: np.asarray(cols.get(name, []), dtype=dtype) for name, dtype in spec}


def _yaml_value(v):
    """A Python value as the YAML text of a --set value."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_yaml_value(x) for x in v) + "]"
    return str(v)


def load(path, set=None):
    """Loads and validates a scenario file; `set` maps --set keys to values
    (`{"fleets.trucks.count": 3, "planning.velocity": "paper"}`). Raises
    ScenarioError with every diagnostic when the file has errors. Warnings are
    in the returned scenario's `warnings`."""
    sets = [(str(k), _yaml_value(v)) for k, v in (set or {}).items()]
    scenario, diagnostics = _native.load(str(path), sets)
    if scenario is None:
        raise ScenarioError(diagnostics)
    scenario.warnings = [d for d in diagnostics if d["severity"] == "warning"]
    return scenario


def run(scenario, replications=None, jobs=1, seed=None):
    """Runs every replication (`replications` overrides run.replications, `seed`
    run.seed); the figures do not depend on `jobs`. Returns a Result."""
    if replications is not None and not 1 <= replications <= 100000:
        raise ValueError("replications must be 1 to 100000 (got %r)" % (replications,))
    if jobs < 1:
        raise ValueError("jobs must be at least 1 (got %r)" % (jobs,))
    return Result(_native.run(scenario, replications, jobs, seed), _COLUMNS)


def plan(scenario, trip=0, seed=None):
    """The planned trip number `trip` (trips.csv's `trip` column) of the first
    replication: status, path (a list of (x, y)), the STOP/MOVE plan and timing."""
    found = _native.plan(scenario, trip, seed)
    if found is None:
        raise IndexError("the first replication has no trip %r" % (trip,))
    import numpy as np
    found["path"] = np.asarray(found["path"], dtype="f8").reshape(-1, 2)
    return found


def roadmap(scenario):
    """The GVD roadmap of the initial layout: `vertices` (an N x 2 array) and
    `edges` (columns a, b, length, clearance)."""
    import numpy as np
    raw = _native.roadmap(scenario)
    return {"vertices": np.asarray(raw["vertices"], dtype="f8").reshape(-1, 2),
            "edges": {k: np.asarray(raw["edges"].get(k, []), dtype=t)
                      for k, t in (("a", "i8"), ("b", "i8"), ("length", "f8"), ("clearance", "f8"))}}
