#!/usr/bin/env bash
# The main job of ./setup.sh: the fleet-size trade-off of the flagship
# scenario (scenarios/flagship.yaml): 1 to 8 trucks x 20 replications.
# Prints the trade-off table and its reading; writes sweep.csv,
# intervals.csv, sweep.svg and report.html to OUT (default out/flagship/).
# SITESIM names the binary (default build/bin/sitesim).
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")/.."
sitesim=${SITESIM:-build/bin/sitesim}
out=${1:-out/flagship}
"$sitesim" validate scenarios/flagship.yaml
"$sitesim" sweep scenarios/flagship.yaml --set fleets.trucks.count=1..8 --replications 20 --jobs 2 -o "$out"
echo "open $out/report.html for the trade-off chart"
