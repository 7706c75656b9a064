#!/usr/bin/env bash
# The sanitizer job: a Debug build (assertions on, -O1) with AddressSanitizer +
# UndefinedBehaviorSanitizer (SITESIM_SANITIZE=ON) in build-asan/, then a
# stated subset of the suite there. Any sanitizer report fails the test that
# raised it (halt_on_error, and UBSan aborts instead of printing and going on).
#
#   tools/sanitize.sh        the full job: every target, and every ctest except
#     - the labels hostile (its cases run under `ulimit -v`, which ASan's
#       shadow memory cannot live in), browser and cluster (external programs
#       that sanitize nothing of ours);
#     - the Python tests (the module is not built: an instrumented extension
#       cannot be loaded by an uninstrumented interpreter);
#     - the eight planning tests that take more than 30 CPU-s each under
#       ASan, the loader's scaling tests and the install consumer, named in
#       SANITIZE_EXCLUDE below: the same code paths run in the shorter tests
#       of their suites.
#   tools/sanitize.sh --ci   the CI subset (./setup.sh --test runs it): only
#       the engine and planning test executables (engine_tests,
#       engine_simpy_examples_tests, planning_tests) and the libraries they
#       link, their tests less SANITIZE_EXCLUDE. The coroutine engine and the
#       geometry/space-time numerics are where memory and UB errors hide; the
#       full job's build alone would not fit CI's 30-minute budget beside the
#       Release build and suite (docs/performance.md, "The sanitizer job").
# Environment: JOBS (default nproc); SITESIM_SANITIZE_SKIP=1 skips the job
# (prints that it did), for a local ./setup.sh --test in a hurry.
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")/.."

if [ "${SITESIM_SANITIZE_SKIP:-0}" = 1 ]; then
  echo "sanitize.sh: skipped (SITESIM_SANITIZE_SKIP=1)"
  exit 0
fi
mode=full
case "${1:-}" in
  "") ;;
  --ci) mode=ci ;;
  *) echo "sanitize.sh: unknown argument '$1' (use --ci or nothing)" >&2; exit 2 ;;
esac
jobs=${JOBS:-$(nproc)}
dir=build-asan
# The tests that take more than 30 CPU-s each in this build (measured one by
# one; docs/performance.md, "The sanitizer job"): their Release runs stay in
# the suite, and the code they drive runs here in the shorter tests of their
# suites. LoaderScaling and install_consumer only matter to the full job.
SANITIZE_EXCLUDE='^(AccelPlanOracle\.SafePlansNeverTouchTheTrueBodyAndMatchTheGrid|BoxPlanOracle\.ExactPlansAreSafeAsEarlyAsTheGridAndNoLaterThanDisks|BoxSafety\.PostEncroachmentTimeMatchesBruteForceOnRandomCrossings|MachineOracle\.NoSafePlanComesWithinReachOfAPart|ReversingAccel\.KnotsAreOnTheTrueMotionAndFlaggedWhileReversing|ReversingAccel\.SafePlansNeverTouchTheTrueBodyOrZoneAndMatchTheGrid|ReversingPlanOracle\.ExactPlansAreSafeFromBodyAndZoneAndAsEarlyAsTheGrid|RoadmapOracle\.PathIsFoundExactlyWhenStartAndGoalShareAFreeRegion)$|^LoaderScaling\.|^install_consumer$'

# Debug keeps the assertions; -O1 (AddressSanitizer's recommended level) instead
# of Debug's -O0, under which the Eigen/Boost-heavy planning tests ran 100-400x
# slower than in Release; -g1 (line tables only) gives the reports' stack lines
# at a fraction of -g's build time. Configured every time, so an older
# build-asan/ picks the flags up.
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
      -DSITESIM_SANITIZE=ON -DSITESIM_PYTHON=OFF -DSITESIM_BUILD_BENCH=OFF \
      -DSITESIM_WERROR="${SITESIM_WERROR:-ON}" >/dev/null
ci_targets=(engine_tests engine_simpy_examples_tests planning_tests)
start=$(date +%s)
if [ "$mode" = ci ]; then
  cmake --build "$dir" -j "$jobs" --target "${ci_targets[@]}"
else
  cmake --build "$dir" -j "$jobs"
fi
built=$(date +%s)
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
if [ "$mode" = ci ]; then
  # Each gtest carries its executable's name as a label (tests/CMakeLists.txt).
  ctest --test-dir "$dir" --output-on-failure -j "$jobs" -L "^($(IFS='|'; echo "${ci_targets[*]}"))\$" \
        -E "$SANITIZE_EXCLUDE"
else
  ctest --test-dir "$dir" --output-on-failure -j "$jobs" -LE 'hostile|browser|cluster' -E "$SANITIZE_EXCLUDE"
fi
echo "sanitize.sh: build $((built - start)) s, tests $(($(date +%s) - built)) s"
