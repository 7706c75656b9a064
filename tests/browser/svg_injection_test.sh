#!/bin/sh
# Browser test of script injection through user text: a scenario whose ids,
# point names and name are <script> elements (each would set a
# data-pwned attribute on the document element) goes through `plan --svg`,
# `roadmap --svg` and `run` (report.html); each file is opened in headless
# Chromium and its DOM must have no data-pwned attribute and show the
# payload as text. A control SVG with a raw script proves the harness sees an
# injected script when there is one.
# Usage: svg_injection_test.sh SITESIM HOSTILE.yaml WORKDIR
# Exit: 0 pass, 1 fail, 77 skipped (no Chromium; set CHROMIUM=/path to choose one).
set -u
sitesim=$1 scenario=$2 work=$3
. "$(dirname "$0")/find_chromium.sh"

rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

# dump FILE DOM: the DOM of FILE after its scripts ran, flags as in report_browser_test.sh.
dump() {
  profile=$(mktemp -d "$work/profile.XXXXXX")
  timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-background-networking \
    --disable-component-update --disable-sync --no-first-run --disable-extensions \
    --user-data-dir="$profile" --virtual-time-budget=3000 \
    --dump-dom "file://$1" >"$2" 2>"$work/chromium.log"
  status=$?
  rm -rf "$profile"
  [ $status -eq 0 ] || { tail -20 "$work/chromium.log"; fail "chromium exited with $status on $1"; }
  [ -s "$2" ] || fail "empty DOM for $1"
}

printf '%s\n' '<svg xmlns="http://www.w3.org/2000/svg"><text>x</text><script>document.documentElement.setAttribute("data-pwned","control")</script></svg>' >"$work/control.svg"
dump "$work/control.svg" "$work/control.dom"
grep -q 'data-pwned="control"' "$work/control.dom" || fail "the control script did not run: the harness cannot see injections"
# The form the ids use (they may not hold '.', ',', ';' or '=') is seen too.
printf '%s\n' "<svg xmlns=\"http://www.w3.org/2000/svg\"><text>x</text><script>document['documentElement']['toggleAttribute']('data-pwned-control')</script></svg>" >"$work/control-id.svg"
dump "$work/control-id.svg" "$work/control-id.dom"
grep -qE 'data-pwned-control(="")?' "$work/control-id.dom" || fail "the id-form control script did not run"

"$sitesim" plan "$scenario" --svg "$work/st.svg" --json "$work/plan.json" >/dev/null || fail "sitesim plan"
"$sitesim" roadmap "$scenario" --from C --to D --svg "$work/roadmap.svg" --json "$work/roadmap.json" >/dev/null ||
  fail "sitesim roadmap"
"$sitesim" run "$scenario" -o "$work/run" --quiet || fail "sitesim run"

for file in st.svg roadmap.svg run/report.html; do
  dom="$work/$(echo "$file" | tr / -).dom"
  dump "$work/$file" "$dom"
  if grep -oE 'data-pwned[a-z-]*="[^"]*"' "$dom"; then fail "an injected script ran in $file"; fi
  grep -q '&lt;script&gt;document' "$dom" || fail "the payload is not shown as text in $file"
  echo "ok: $file"
done
echo "PASS"
