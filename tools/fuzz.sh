#!/usr/bin/env bash
# Builds the two libFuzzer targets (fuzz/) with clang, AddressSanitizer and
# UBSan in build-fuzz/, then runs each for SECONDS (default 60):
#
#   tools/fuzz.sh [SECONDS]          e.g. tools/fuzz.sh 3600 for a long run by hand
#                                    (0: build only)
#
# Seeds: tests/invalid, tests/hostile and scenarios/ for the loader (with the
# dictionary fuzz/loader.dict), fuzz/corpus/planner for the planner. The
# corpus grows in build-fuzz/corpus/<target>/ across runs; a crash, leak,
# timeout (> 10 s for one input) or memory blow-up (> 2048 MB) is saved to
# build-fuzz/findings/ and makes the script exit 1. Logs: build-fuzz/logs/.
# Committed findings (fuzz/findings/<target>-*, fixed) are replayed first.
# Environment: FUZZ_TARGETS (default "loader planner"), JOBS (build parallelism),
# FUZZ_SEED (libFuzzer's -seed; unset: a random seed per run. ./setup.sh --test
# sets 1, so CI explores the same inputs first on every run).
# docs/fuzzing.md says how to reproduce and minimise a finding.
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")/.."

seconds=${1:-60}
[[ "$seconds" =~ ^[0-9]+$ ]] || { echo "usage: tools/fuzz.sh [SECONDS]" >&2; exit 2; }
targets=${FUZZ_TARGETS:-loader planner}
dir=build-fuzz

if [ ! -f "$dir/build.ninja" ]; then
  launcher=()
  if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  # -O1 -g without NDEBUG: assertions stay live, stacks stay readable.
  CXX=clang++ cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DSITESIM_FUZZ=ON -DSITESIM_SANITIZE=ON \
    -DSITESIM_BUILD_TESTS=OFF -DSITESIM_BUILD_BENCH=OFF "${launcher[@]}" >/dev/null
fi
build_targets=()
for t in $targets; do build_targets+=("${t}_fuzz"); done
cmake --build "$dir" -j "${JOBS:-$(nproc)}" --target "${build_targets[@]}"

[ "$seconds" -gt 0 ] || exit 0

mkdir -p "$dir/findings" "$dir/logs"
# Seeds are copied into one directory per target: libFuzzer runs a file given
# on its command line once instead of fuzzing it.
seed_dir() {  # seed_dir TARGET: prints the directory holding its seeds
  local seeds="$dir/seeds/$1"
  rm -rf "$seeds"; mkdir -p "$seeds"
  if [ "$1" = loader ]; then
    find tests/invalid tests/hostile scenarios -name '*.yaml' -size -64k -print0 |
      while IFS= read -r -d '' f; do cp "$f" "$seeds/$(echo "$f" | tr / _)"; done
  else
    cp fuzz/corpus/"$1"/* "$seeds"/
  fi
  echo "$seeds"
}

failed=0
for t in $targets; do
  corpus="$dir/corpus/$t"; mkdir -p "$corpus"
  seeds=$(seed_dir "$t")
  opts=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
        -artifact_prefix="$dir/findings/$t-")
  if [ -n "${FUZZ_SEED:-}" ]; then opts+=(-seed="$FUZZ_SEED"); fi
  case "$t" in
    loader) opts+=(-dict=fuzz/loader.dict -max_len=8192) ;;
    planner) opts+=(-max_len=512) ;;
  esac
  # Past findings (fuzz/findings/<target>-*) are regression inputs: each must
  # now pass, and a failing one is reported without fuzzing further.
  mapfile -t replay < <(find fuzz/findings -maxdepth 1 -type f -name "$t-*" | sort)
  if ((${#replay[@]})); then
    if ! "$dir/bin/${t}_fuzz" "${replay[@]}" > "$dir/logs/$t-replay.log" 2>&1; then
      echo "fuzz.sh: $t: a past finding fails again (fuzz/findings/); the report:" >&2
      grep -E -m1 -A30 'ERROR: |invariant violated|runtime error' "$dir/logs/$t-replay.log" >&2 || tail -n 40 "$dir/logs/$t-replay.log" >&2
      failed=1
      continue
    fi
    echo "fuzz.sh: $t: ${#replay[@]} past finding(s) replayed, all pass" >&2
  fi
  echo "fuzz.sh: $t for $seconds s (log: $dir/logs/$t.log)" >&2
  before=$(find "$dir/findings" -type f | wc -l)
  rc=0
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 "$dir/bin/${t}_fuzz" "${opts[@]}" "$corpus" "$seeds" \
    > "$dir/logs/$t.log" 2>&1 || rc=$?
  after=$(find "$dir/findings" -type f | wc -l)
  grep -E '^(#[0-9]+ +DONE|stat::number_of_executed_units|stat::average_exec_per_sec|stat::peak_rss_mb)' \
    "$dir/logs/$t.log" | sed "s/^/fuzz.sh: $t: /" >&2 || true
  if [ "$rc" -ne 0 ] || [ "$after" -gt "$before" ]; then
    echo "fuzz.sh: $t: FINDING (exit $rc); the input is in $dir/findings/, the report:" >&2
    if compgen -G "fuzz/findings/open/$t-*" >/dev/null; then
      echo "fuzz.sh: $t: (known open findings, maybe this one: $(echo fuzz/findings/open/$t-*))" >&2
    fi
    grep -E -m1 -A30 'ERROR: |invariant violated|runtime error|==[0-9]+==' "$dir/logs/$t.log" >&2 || tail -n 40 "$dir/logs/$t.log" >&2
    failed=1
  fi
done
exit "$failed"
