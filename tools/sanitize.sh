#!/usr/bin/env bash
# The sanitizer job (not yet part of ./setup.sh --test: see the README):
# a Debug build with AddressSanitizer + UndefinedBehaviorSanitizer
# (SITESIM_SANITIZE=ON) in build-asan/, then a stated subset of the suite
# there. Any sanitizer report fails the test that raised it (halt_on_error,
# and UBSan aborts instead of printing and going on).
#
# The subset: every ctest except
#   - the labels hostile (its cases run under `ulimit -v`, which ASan's
#     shadow memory cannot live in), browser and cluster (external programs
#     that sanitize nothing of ours);
#   - the Python tests (the module is not built: an instrumented extension
#     cannot be loaded by an uninstrumented interpreter);
#   - the long planning and runner oracles and the scaling tests named in
#     SANITIZE_EXCLUDE below: the same code paths run in the shorter tests
#     of their suites, and each of these alone takes minutes under ASan.
#
#   tools/sanitize.sh            configure if needed, build, run the subset
# Environment: JOBS (default nproc); SITESIM_SANITIZE_SKIP=1 skips the job
# (prints that it did), for a local ./setup.sh --test in a hurry.
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")/.."

if [ "${SITESIM_SANITIZE_SKIP:-0}" = 1 ]; then
  echo "sanitize.sh: skipped (SITESIM_SANITIZE_SKIP=1)"
  exit 0
fi
jobs=${JOBS:-$(nproc)}
dir=build-asan
SANITIZE_EXCLUDE='^(RoadmapOracle|RoadmapFclOracle|RoadmapSearchOracle|VelocityPlanOracle|VelocitySweepOracle|BoxPlanOracle|LoaderScaling)\.|^install_consumer$'

if [ ! -f "$dir/build.ninja" ]; then
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DSITESIM_SANITIZE=ON -DSITESIM_PYTHON=OFF \
        -DSITESIM_BUILD_BENCH=OFF -DSITESIM_WERROR="${SITESIM_WERROR:-ON}" >/dev/null
fi
start=$(date +%s)
cmake --build "$dir" -j "$jobs"
built=$(date +%s)
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
ctest --test-dir "$dir" --output-on-failure -j "$jobs" -LE 'hostile|browser|cluster' -E "$SANITIZE_EXCLUDE"
echo "sanitize.sh: build $((built - start)) s, tests $(($(date +%s) - built)) s"
