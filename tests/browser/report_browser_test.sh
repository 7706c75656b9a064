#!/bin/sh
# Browser test of report.html: runs a scenario, opens its report from
# a file URL in headless Chromium with ?selftest=1 (the page's script then
# checks that the map is drawn, that the slider moves the replay and that a
# click opens a trip's (s, t) diagram) and asserts the verdict in the DOM.
# Usage: report_browser_test.sh SITESIM SCENARIO.yaml WORKDIR
# Exit: 0 pass, 1 fail, 77 skipped (no Chromium; set CHROMIUM=/path to choose one).
set -u
sitesim=$1 scenario=$2 work=$3
. "$(dirname "$0")/find_chromium.sh"

rm -rf "$work" && mkdir -p "$work" || exit 1
"$sitesim" run "$scenario" -o "$work/out" --quiet || { echo "FAIL: sitesim run"; exit 1; }
[ -s "$work/out/report.html" ] || { echo "FAIL: no report.html"; exit 1; }
profile=$(mktemp -d "$work/profile.XXXXXX")
# No network, no first-run work, a fixed virtual time budget for the page's script.
timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-background-networking \
  --disable-component-update --disable-sync --no-first-run --disable-extensions \
  --user-data-dir="$profile" --virtual-time-budget=10000 \
  --dump-dom "file://$work/out/report.html?selftest=1" >"$work/dom.html" 2>"$work/chromium.log"
status=$?
rm -rf "$profile"
[ $status -eq 0 ] || { echo "FAIL: chromium exited with $status"; tail -20 "$work/chromium.log"; exit 1; }
verdict=$(grep -o '<pre id="selftest-result">SELFTEST [^<]*' "$work/dom.html" | sed 's/<pre id="selftest-result">//')
echo "$verdict"
case "$verdict" in
  "SELFTEST PASS "*) ;;
  *) echo "FAIL: self-test did not pass (DOM in $work/dom.html)"; exit 1 ;;
esac
# The map, replay and trip-click checks must each have run and passed.
for check in map replay trip_click; do
  echo "$verdict" | grep -q "\"$check\":true" || { echo "FAIL: check $check missing"; exit 1; }
done
# Drawn elements, asserted on the DOM itself (not only the script's word).
grep -q '<polygon class="obstacle' "$work/dom.html" || { echo "FAIL: no obstacle drawn"; exit 1; }
grep -q '<polyline class="plan"' "$work/dom.html" || { echo "FAIL: no (s, t) plan drawn"; exit 1; }
echo "PASS"
