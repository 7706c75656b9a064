#!/bin/sh
# Screenshot test of a sweep's report.html: sweeps the flagship scenario
# (few replications, to stay fast), takes a 1280x800 headless-Chromium
# screenshot of the report (its first screen) and asserts that the trade-off
# chart is drawn there: the red points and lines of the chart (#c0392b) appear
# above the fold, and the page's first lines hold the computed reading.
# Usage: sweep_report_screenshot_test.sh SITESIM SCENARIO.yaml WORKDIR
# Exit: 0 pass, 1 fail, 77 skipped (no Chromium).
set -u
sitesim=$1 scenario=$2 work=$3
here=$(dirname "$0")
. "$here/find_chromium.sh"

rm -rf "$work" && mkdir -p "$work" || exit 1
"$sitesim" sweep "$scenario" --set fleets.trucks.count=1..8 --replications 3 --jobs 2 --quiet -o "$work/out" ||
  { echo "FAIL: sitesim sweep"; exit 1; }
grep -q '<p id="reading">From 1 to 8 trucks the job is' "$work/out/report.html" || { echo "FAIL: no reading"; exit 1; }
profile=$(mktemp -d "$work/profile.XXXXXX")
timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-background-networking \
  --disable-component-update --disable-sync --no-first-run --disable-extensions --hide-scrollbars \
  --user-data-dir="$profile" --window-size=1280,800 --screenshot="$work/first-screen.png" \
  "file://$work/out/report.html" >"$work/chromium.log" 2>&1
status=$?
rm -rf "$profile"
[ $status -eq 0 ] && [ -s "$work/first-screen.png" ] || { echo "FAIL: no screenshot ($status)"; tail -20 "$work/chromium.log"; exit 1; }
set -- $(python3 "$here/png_colour_count.py" "$work/first-screen.png" c0392b 800 40)
echo "screenshot ${1}x${2}: $3 chart-red pixels in the first screen ($work/first-screen.png)"
[ "$1" = 1280 ] && [ "$2" = 800 ] || { echo "FAIL: screenshot is not 1280x800"; exit 1; }
# 16 points of radius 4 (about 50 px each) and their joining lines: far more than 300 px.
[ "$3" -ge 300 ] || { echo "FAIL: the trade-off chart is not on the first screen"; exit 1; }
echo "PASS"
