#!/usr/bin/env bash
# The main job of ./setup.sh: check the shipped earthmoving scenario and
# compute its roadmap; outputs go to out/earthmoving/.
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")/.."
bin=build/bin/sitesim
scenario=scenarios/earthmoving.yaml
out=out/earthmoving
"$bin" validate "$scenario"
if "$bin" --help | grep -q "sitesim run"; then
  "$bin" run "$scenario" -o "$out"
elif "$bin" --help | grep -q "sitesim roadmap"; then
  "$bin" roadmap "$scenario" --from office-door --to storage-door --json "$out/roadmap.json" --svg "$out/roadmap.svg"
  echo "wrote $out/roadmap.json and $out/roadmap.svg"
fi
