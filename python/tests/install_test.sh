#!/usr/bin/env bash
# cmake --install into a fresh prefix; the package there imports and runs a scenario.
# usage: install_test.sh BUILD_DIR PYTHON PACKAGE_DIR_IN_PREFIX SCRATCH SOURCE_DIR
set -euo pipefail
build=$1 python=$2 rel=$3 scratch=$4 src=$5
rm -rf "$scratch"
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
cd "$scratch"
PYTHONPATH="$scratch/prefix/$rel" "$python" -c "
import sitesim, sys
assert sitesim.__file__.startswith('$scratch/prefix/'), sitesim.__file__
res = sitesim.run(sitesim.load('$src/scenarios/earthmoving.yaml'))
print('installed sitesim', sitesim.__version__, 'ran', len(res.trips['trip']), 'trips')
"
