#!/usr/bin/env bash
# One-step set-up for sitesim on Debian 12 (run as root, or with sudo available).
#
#   ./setup.sh          install what is missing, build Release into build/,
#                       and run the main job: the flagship fleet-size sweep
#                       (tools/main_job.sh; outputs in out/flagship/)
#   ./setup.sh --test   the same set-up and build, then the whole test suite,
#                       the sanitizer job's CI subset (tools/sanitize.sh --ci:
#                       a Debug ASan/UBSan build in build-asan/) and a bounded
#                       fuzzing run (tools/fuzz.sh, 60 s per target)
#
# Idempotent: packages already installed are not touched, and an unchanged
# tree rebuilds in seconds. Environment: JOBS (build/test parallelism,
# default nproc), SITESIM_WERROR (ON by default: the build is warning-clean),
# SITESIM_FUZZ_SECONDS (per fuzz target with --test, default 60; 0 builds only),
# SITESIM_SANITIZE_SKIP (1 skips the sanitizer job, for a local run in a hurry).
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")"

mode=run
case "${1:-}" in
  "" ) ;;
  --test) mode=test ;;
  -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
  *) echo "setup.sh: unknown argument '$1' (use --test or nothing)" >&2; exit 2 ;;
esac

packages=(build-essential cmake ninja-build pkg-config libeigen3-dev libboost-dev libboost-graph-dev
          libfcl-dev libyaml-cpp-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev
          libdxflib-dev                      # site.dxf: CAD site layouts
          libproj-dev                        # site.geo: GeoJSON outputs in WGS84 lon/lat (PROJ)
          python3-pyproj                     # the GeoJSON test projects back independently (tests/geojson)
          libcli11-dev                       # the command line: options, --help, --version (apps/sitesim)
          libxml2-dev                        # schedule.import: MS Project (MSPDI) and Primavera P6 XML
          libhowardhinnant-date-dev tzdata   # calendar.time_zone: IANA zones with daylight saving (date/tz.h, system tzdata)
          python3 python3-pytest python3-ezdxf  # the DXF tests (ezdxf drawings, pytest); the main job's and browser checks
          pybind11-dev python3-dev python3-numpy  # the Python module (python/, docs/python.md)
          python3-pandas python3-shapely      # its tests and example: pandas tables, shapely geometry
          chromium   # chromium: the report's browser test (tests/browser)
          clang libfuzzer-14-dev   # the fuzz targets (fuzz/, tools/fuzz.sh)
          clang-format             # the layout check (tools/format.sh, ctest format_check)
          slurm-wlm munge parallel)  # the cluster tests: a private Slurm and GNU parallel (tests/cluster)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup.sh: installing ${missing[*]}" >&2
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo=sudo; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

jobs=${JOBS:-$(nproc)}
if [ ! -f build/build.ninja ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSITESIM_WERROR="${SITESIM_WERROR:-ON}" >/dev/null
fi
cmake --build build -j "$jobs"

if [ "$mode" = test ]; then
  ctest --test-dir build --output-on-failure -j "$jobs"
  JOBS="$jobs" tools/sanitize.sh --ci  # Debug + ASan/UBSan, the engine and planning suites
  JOBS="$jobs" FUZZ_SEED="${FUZZ_SEED:-1}" tools/fuzz.sh "${SITESIM_FUZZ_SECONDS:-60}"
else
  tools/main_job.sh
fi
