#!/usr/bin/env bash
# The main job of ./setup.sh: validate and run the shipped earthmoving
# scenario; outputs go to out/earthmoving/.
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")/.."
build/bin/sitesim validate scenarios/earthmoving.yaml
build/bin/sitesim run scenarios/earthmoving.yaml -o out/earthmoving
