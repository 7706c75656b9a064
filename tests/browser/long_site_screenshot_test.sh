#!/bin/sh
# Screenshot test of report.html on a long thin site (8:1): runs the
# scenario, takes 1280x1600 and 1920x1600 headless-Chromium screenshots and
# measures the site map there: the boundary's fill (#f6f8f4, report.css .boundary) must
# span more than 80% of the page width. The map is the page's first section,
# so it is on this screenshot.
# Usage: long_site_screenshot_test.sh SITESIM SCENARIO.yaml WORKDIR
# Exit: 0 pass, 1 fail, 77 skipped (no Chromium).
set -u
sitesim=$1 scenario=$2 work=$3
here=$(dirname "$0")
. "$here/find_chromium.sh"

rm -rf "$work" && mkdir -p "$work" || exit 1
"$sitesim" run "$scenario" -o "$work/out" --quiet --no-geojson || { echo "FAIL: sitesim run"; exit 1; }
# 1280 px and 1920 px wide windows: on the wider one the page's 1200 px text
# column alone would give the site 57%, so the map must leave that column.
for width in 1280 1920; do
  profile=$(mktemp -d "$work/profile.XXXXXX")
  timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-background-networking \
    --disable-component-update --disable-sync --no-first-run --disable-extensions --hide-scrollbars \
    --user-data-dir="$profile" --window-size=$width,1600 --virtual-time-budget=5000 \
    --screenshot="$work/page-$width.png" "file://$work/out/report.html" >"$work/chromium.log" 2>&1
  status=$?
  rm -rf "$profile"
  [ $status -eq 0 ] && [ -s "$work/page-$width.png" ] || { echo "FAIL: no screenshot ($status)"; tail -20 "$work/chromium.log"; exit 1; }
  set -- $(python3 "$here/png_extent.py" "$work/page-$width.png" f6f8f4 1)
  echo "screenshot ${1}x${2}: site fill from x=$3 to x=$4 ($5 px; $work/page-$width.png)"
  [ "$1" = "$width" ] || { echo "FAIL: screenshot is not $width wide"; exit 1; }
  [ "$5" -ge 10000 ] || { echo "FAIL: no site map on the screenshot"; exit 1; }
  # More than 80% of the page width, from the first to the last site pixel.
  drawn=$(($4 - $3 + 1))
  [ $((drawn * 10)) -gt $((width * 8)) ] || { echo "FAIL: the site is drawn $drawn px wide, not more than 80% of $width"; exit 1; }
done
echo "PASS"
