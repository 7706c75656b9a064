#!/bin/sh
# Browser test of report.html with machines: runs a scenario with an
# excavator or a tower crane, opens its report in headless Chromium with
# ?selftest=1 (the page then checks, among the rest, that every machine is
# drawn and turns with its knots and that a crane's load is hidden while the
# hook is empty), asserts the verdict and the drawn part in the DOM, and
# takes a 1280x1600 screenshot of the page at the time given.
# Usage: report_machines_browser_test.sh SITESIM SCENARIO.yaml WORKDIR PART [TIME]
# Exit: 0 pass, 1 fail, 77 skipped (no Chromium; set CHROMIUM=/path to choose one).
set -u
sitesim=$1 scenario=$2 work=$3 part=$4 time=${5:-}
. "$(dirname "$0")/find_chromium.sh"

rm -rf "$work" && mkdir -p "$work" || exit 1
"$sitesim" run "$scenario" -o "$work/out" --quiet || { echo "FAIL: sitesim run"; exit 1; }
[ -s "$work/out/report.html" ] || { echo "FAIL: no report.html"; exit 1; }
chrome() {
  profile=$(mktemp -d "$work/profile.XXXXXX")
  timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-background-networking \
    --disable-component-update --disable-sync --no-first-run --disable-extensions \
    --user-data-dir="$profile" --virtual-time-budget=10000 "$@" 2>>"$work/chromium.log"
  s=$?
  rm -rf "$profile"
  return $s
}
chrome --dump-dom "file://$work/out/report.html?selftest=1" >"$work/dom.html" ||
  { echo "FAIL: chromium"; tail -20 "$work/chromium.log"; exit 1; }
verdict=$(grep -o '<pre id="selftest-result">SELFTEST [^<]*' "$work/dom.html" | sed 's/<pre id="selftest-result">//')
echo "$verdict"
case "$verdict" in
  "SELFTEST PASS "*) ;;
  *) echo "FAIL: self-test did not pass (DOM in $work/dom.html)"; exit 1 ;;
esac
echo "$verdict" | grep -q '"machines":true' || { echo "FAIL: check machines missing"; exit 1; }
grep -q "<rect class=\"part $part\"" "$work/dom.html" || { echo "FAIL: no $part drawn"; exit 1; }
# A screenshot to look at (not compared): the map at the chosen time.
if [ -n "$time" ]; then
  chrome --window-size=1280,1600 --screenshot="$work/replay.png" "file://$work/out/report.html?t=$time" >/dev/null ||
    { echo "FAIL: screenshot"; exit 1; }
  echo "screenshot: $work/replay.png"
fi
echo "PASS"
