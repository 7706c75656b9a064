#!/bin/sh
# Runs the main job (tools/main_job.sh) into WORKDIR with the built sitesim,
# then checks its sweep.csv with the independent script and its console
# output for the trade-off table and reading.
# Usage: main_job_test.sh SITESIM SOURCE_DIR WORKDIR
set -u
sitesim=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" || exit 1
start=$(date +%s)
SITESIM="$sitesim" "$src/tools/main_job.sh" "$work/out" >"$work/stdout.txt" 2>"$work/stderr.txt" ||
  { echo "FAIL: main job"; cat "$work/stderr.txt"; exit 1; }
echo "main job: $(( $(date +%s) - start )) s"
cat "$work/stdout.txt"
grep -q "makespan s \[95% CI\]" "$work/stdout.txt" || { echo "FAIL: no trade-off table"; exit 1; }
grep -q "^From 1 to 8 trucks the job is" "$work/stdout.txt" || { echo "FAIL: no reading"; exit 1; }
for f in sweep.csv intervals.csv sweep.svg report.html; do
  [ -s "$work/out/$f" ] || { echo "FAIL: no $f"; exit 1; }
done
grep -q '<p id="reading">From 1 to 8 trucks' "$work/out/report.html" || { echo "FAIL: report has no reading"; exit 1; }
python3 "$src/tests/flagship/check_tradeoff.py" "$work/out"
status=$?
[ $status -eq 0 ] || exit 1
# The script must catch what it looks for: a flat makespan and a negative interval.
mkdir -p "$work/broken"
cp "$work/out/intervals.csv" "$work/broken/"
python3 - "$work/out/sweep.csv" "$work/broken/sweep.csv" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
for r in rows[2:5]:
    r[1] = rows[1][1]          # makespan of 2..4 trucks = that of 1: flat
rows[3][rows[0].index("conflicts.exposure_ci95_lo")] = "-0.5"
csv.writer(open(sys.argv[2], "w", newline="")).writerows(rows)
PY
out=$(python3 "$src/tests/flagship/check_tradeoff.py" "$work/broken") && { echo "FAIL: the check passed a broken sweep.csv"; exit 1; }
echo "$out" | grep -q "makespan not strictly decreasing" || { echo "FAIL: flat makespan not caught"; exit 1; }
echo "$out" | grep -q "goes below 0" || { echo "FAIL: negative interval not caught"; exit 1; }
echo "PASS (and the check fails a broken copy)"
