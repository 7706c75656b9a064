#!/usr/bin/env bash
# `sitesim sweep --slurm` on a private single-node Slurm, with a fault: the
# script's array runs, one task is scancel'ed mid-run, the dependent merge
# job must be cancelled and `merge` must refuse, naming exactly the runs
# without a record; the script run again (its tasks --resume) must run only
# those, leave every existing record untouched, and merge into the
# single-machine sweep's sweep.csv and sweep.svg byte for byte.
# usage: slurm_generated_kill_test.sh BUILD_DIR SOURCE_DIR SCRATCH_DIR
set -euo pipefail
build=$1 src=$2 scratch=$3
here=$(dirname "$(readlink -f "$0")")
source "$here/slurm_cluster.sh"
cluster_check
sitesim="$build/bin/sitesim"
scenario="$src/scenarios/earthmoving.yaml"
tasks=4 victim=3
fail() { echo "FAIL: $*" >&2; exit 1; }

rm -rf "$scratch" && mkdir -p "$scratch"
# The victim must still be running when scancel reaches it: size the sweep
# so that a task takes about 2.5 s on this machine (R from 20 to 400).
t0=$(date +%s%N)
"$sitesim" sweep "$scenario" --set fleets.trucks.count=1..8 --replications 5 -q --shard 1/1 -o "$scratch/timing"
per_run_us=$(( ($(date +%s%N) - t0) / 1000 / 40 ))
reps=$(( 2500000 / (2 * (per_run_us > 1 ? per_run_us : 1)) ))
reps=$(( reps < 20 ? 20 : reps > 400 ? 400 : reps ))
echo "a run takes about $per_run_us us here: --replications $reps"
sweep=(--set fleets.trucks.count=1..8 --replications "$reps")
"$sitesim" sweep "$scenario" "${sweep[@]}" -o "$scratch/sweep" --slurm --tasks "$tasks" >"$scratch/submit.sh"
grep -q -- "--array=1-$tasks " "$scratch/submit.sh" || fail "no --array=1-$tasks in the script"
grep -q -- "--dependency=afterok:" "$scratch/submit.sh" || fail "no dependent merge job in the script"
runs=$("$sitesim" sweep "$scenario" "${sweep[@]}" --list-runs | tail -n +2 | wc -l)
"$sitesim" sweep "$scenario" "${sweep[@]}" --quiet --jobs 2 -o "$scratch/reference"

cluster_start
cd "$scratch"
out=$(bash submit.sh)
echo "$out"
array=$(echo "$out" | sed -n 's/^submitted array job \([0-9]*\) .* merge job \([0-9]*\);.*/\1/p')
merge=$(echo "$out" | sed -n 's/^submitted array job \([0-9]*\) .* merge job \([0-9]*\);.*/\2/p')
[ -n "$array" ] && [ -n "$merge" ] || fail "cannot read the job ids from: $out"

# Task 3 holds runs i with i % 4 == 2: kill it once its first record exists.
victim_records() { find "$scratch/sweep/runs" -name 'run-*.json' 2>/dev/null |
  sed 's/.*run-0*\([0-9][0-9]*\)\.json/\1/' | awk -v t="$tasks" -v k="$victim" '$1 % t == k - 1' | wc -l; }
for _ in $(seq 1 600); do [ "$(victim_records)" -gt 0 ] && break; sleep 0.05; done
scancel "${array}_${victim}"
wait_jobs_gone "$array,$merge" 120
left=$(victim_records)
[ "$left" -lt $((runs / tasks)) ] || fail "task $victim finished all its runs before scancel (test too fast)"
echo "task $victim was cancelled after $left of $((runs / tasks)) runs"
[ ! -e "$scratch/sweep/sweep.csv" ] || fail "the merge job ran although a task was cancelled"
scontrol show job "$merge" | grep -q "JobState=CANCELLED" || fail "merge job $merge was not cancelled"

# merge refuses and names the missing runs (the first 10 of them).
missing=$(for i in $(seq 0 $((runs - 1))); do
  [ -e "$(printf '%s/sweep/runs/run-%06d.json' "$scratch" "$i")" ] || echo "$i"; done)
count=$(echo "$missing" | wc -l)
list=$(echo "$missing" | head -n 10 | paste -sd, | sed 's/,/, /g')
if "$sitesim" merge "$scratch/sweep" -o "$scratch/early" 2>"$scratch/merge.err"; then fail "merge accepted an incomplete set"; fi
grep -qF "$count of $runs runs are missing (run $list" "$scratch/merge.err" ||
  fail "merge did not name the missing runs ($count: $list): $(cat "$scratch/merge.err")"

# Resubmit: only the missing runs run; existing records stay as they were.
before=$(cd "$scratch/sweep/runs" && stat -c '%n %i %Y' run-*.json)
out=$(bash submit.sh)
merge=$(echo "$out" | sed -n 's/.* merge job \([0-9]*\);.*/\1/p')
sbatch --wait --quiet --dependency=afterany:"$merge" --output=/dev/null --wrap true
scontrol show job "$merge" | grep -q "JobState=COMPLETED" || fail "merge job $merge did not complete"
after=$(cd "$scratch/sweep/runs" && stat -c '%n %i %Y' $(echo "$before" | cut -d' ' -f1))
[ "$before" = "$after" ] || fail "the resubmitted tasks rewrote records that were complete"
for f in sweep.csv sweep.svg; do
  cmp "$scratch/reference/$f" "$scratch/sweep/$f" || fail "merged $f differs from the single-machine sweep"
done
echo "PASS: killed task resumed; merged sweep.csv and sweep.svg equal the single-machine sweep byte for byte"
