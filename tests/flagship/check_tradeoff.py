#!/usr/bin/env python3
"""Independent check of the main job's sweep.csv (the flagship trade-off).

Reads sweep.csv with the csv module only (no sitesim code) and asserts:
- makespan strictly decreasing from 1 to 4 trucks;
- a safety measure (exposure, naive conflicts or mean wait) increasing with
  fleet size, Spearman rank correlation >= 0.8 over 1..8 (computed here);
- the intervals of 1 and 8 trucks apart, for makespan and a safety measure;
- no interval of a non-negative figure below zero, no fraction's above one,
  and every interval holds its mean.
Usage: check_tradeoff.py SWEEP_DIR   (exit 0 pass, 1 fail)
"""
import csv
import math
import sys

KEY = "fleets.trucks.count"
SAFETY = ["conflicts.exposure", "conflicts.naive", "trips.mean_wait"]


def ranks(values):
    order = sorted(range(len(values)), key=lambda i: values[i])
    r = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            r[order[k]] = (i + j) / 2 + 1
        i = j + 1
    return r


def spearman(x, y):
    rx, ry = ranks(x), ranks(y)
    mx, my = sum(rx) / len(rx), sum(ry) / len(ry)
    sxy = sum((a - mx) * (b - my) for a, b in zip(rx, ry))
    sxx = sum((a - mx) ** 2 for a in rx)
    syy = sum((b - my) ** 2 for b in ry)
    return sxy / math.sqrt(sxx * syy) if sxx > 0 and syy > 0 else 0.0


def main(directory):
    # By position: the swept key's column comes first, then every metric as
    # M, M_ci95_lo, M_ci95_hi (fleets.trucks.count is both a key and a metric).
    with open(directory + "/sweep.csv", newline="") as f:
        table = list(csv.reader(f))
    header, body = table[0], table[1:]
    if header[0] != KEY or (len(header) - 1) % 3 != 0:
        return ["unexpected sweep.csv header: %s" % header[:4]]
    metrics = header[1::3]
    for i, m in enumerate(metrics):
        if header[2 + 3 * i] != m + "_ci95_lo" or header[3 + 3 * i] != m + "_ci95_hi":
            return ["sweep.csv columns of %s are not M, M_ci95_lo, M_ci95_hi" % m]
    rows = []
    for line in body:
        r = {"_swept": line[0]}
        for i, m in enumerate(metrics):
            r[m], r[m + "_ci95_lo"], r[m + "_ci95_hi"] = line[1 + 3 * i:4 + 3 * i]
        rows.append(r)
    failures = []
    by_n = {int(r["_swept"]): r for r in rows}
    if sorted(by_n) != list(range(1, 9)):
        return ["expected fleet sizes 1..8, got %s" % sorted(by_n)]
    makespans = [float(by_n[n]["makespan"]) for n in range(1, 5)]
    if not all(b < a for a, b in zip(makespans, makespans[1:])):
        failures.append("makespan not strictly decreasing over 1..4 trucks: %s" % makespans)
    best = None
    for m in SAFETY:
        rho = spearman(list(range(1, 9)), [float(by_n[n][m]) for n in range(1, 9)])
        print("Spearman(%s, trucks) = %.3f" % (m, rho))
        best = rho if best is None else max(best, rho)
    if best < 0.8:
        failures.append("no safety measure rises with Spearman >= 0.8 (best %.3f)" % best)
    # Enough replications that the ends are told apart: 1 and 8 trucks' intervals do not overlap.
    one, eight = by_n[1], by_n[8]
    if not float(eight["makespan_ci95_hi"]) < float(one["makespan_ci95_lo"]):
        failures.append("the makespan intervals of 1 and 8 trucks overlap")
    if not any(float(one[m + "_ci95_hi"]) < float(eight[m + "_ci95_lo"]) for m in SAFETY):
        failures.append("no safety measure's intervals of 1 and 8 trucks are apart")
    for r in rows:
        for m in metrics:
            if r[m] == "":
                continue
            mean, lo, hi = float(r[m]), float(r[m + "_ci95_lo"]), float(r[m + "_ci95_hi"])
            # Every figure of sweep.csv is non-negative (times, counts, shares).
            if lo < 0:
                failures.append("%s of %s trucks: interval [%g, %g] goes below 0" % (m, r["_swept"], lo, hi))
            if (m.endswith(".utilization") or m == "finished_fraction") and hi > 1:
                failures.append("%s of %s trucks: interval [%g, %g] goes above 1" % (m, r["_swept"], lo, hi))
            if not lo <= mean <= hi:
                failures.append("%s of %s trucks: mean %g outside [%g, %g]" % (m, r["_swept"], mean, lo, hi))
    with open(directory + "/intervals.csv", newline="") as f:
        named = {r["metric"]: r["method"] for r in csv.DictReader(f)}
    if set(named) != set(metrics):
        failures.append("intervals.csv does not name the method of every metric of sweep.csv")
    return failures


if __name__ == "__main__":
    problems = main(sys.argv[1])
    for p in problems:
        print("FAIL:", p)
    print("PASS" if not problems else "%d problem(s)" % len(problems))
    sys.exit(1 if problems else 0)
