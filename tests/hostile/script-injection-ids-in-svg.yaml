# attack: ids, point names and the scenario name carry <script> elements and XML specials; every SVG/HTML writer must show them as text
# args: plan {file} --svg {out}/st.svg --json {out}/p.json --quiet
# exit: 0
# message: trip 0: safe
# args: roadmap {file} --from C --to D --svg {out}/roadmap.svg --json {out}/roadmap.json --quiet
# exit: 0
# message: path found
# args: run {file} -o {out} --quiet
# exit: 0
# The escaping itself is asserted by tests/apps/escaping_test.cpp and
# tests/browser/svg_injection_test.sh (headless Chromium): an injected script
# would set a data-pwned attribute on the document element (ids follow the id
# rule, no '.', ',', ';' or '=', so theirs reach it by subscripts and a
# one-argument call that adds data-pwned-<field>).
sitesim: 1
name: "</script><script>document.documentElement.setAttribute('data-pwned','name')</script>&\"'"
description: "</p><script>document.documentElement.setAttribute('data-pwned','description')</script>"
# units.length is m or ft, no free text, so the unit carries no payload.
units: {length: m}
site:
  boundary: [[0, 0], [240, 0], [240, 100], [0, 100]]
  points:
    C: [10, 10]
    D: [200, 90]
    "<script>document['documentElement']['toggleAttribute']('data-pwned-point')</script>": [30, 80]
  obstacles:
    - id: "<script>document['documentElement']['toggleAttribute']('data-pwned-obstacle')</script>&\"'"
      rect: {min: [130, 20], max: [170, 40]}
equipment:
  - id: "<script>document['documentElement']['toggleAttribute']('data-pwned-equipment')</script>&\"'"
    radius: 2.5
    speed: 2.0
    route: [[0, 50], [220, 50]]
    pattern: once
    start: 0
workers:
  - id: "<script>document['documentElement']['toggleAttribute']('data-pwned-worker')</script>&\"'"
    radius: 0.5
    speed: 1.0
    trips:
      - {path: [[100, 10], [100, 90]], depart: 10}
planning:
  velocity: exact
  safety_buffer: 1.0
run:
  seed: 1
  horizon: 1h
