#!/usr/bin/env bash
# The Slurm job array of docs/sweeps.md, as the doc writes it, on a private
# single-node Slurm: submitted with `sbatch --wait`, merged with the doc's
# merge command, and compared byte for byte with the single-machine sweep.
# Only what the doc says the script depends on is set: sitesim on the PATH,
# $SCRATCH, and the submit directory holding scenarios/.
# usage: slurm_doc_array_test.sh BUILD_DIR SOURCE_DIR SCRATCH_DIR
set -euo pipefail
build=$1 src=$2 scratch=$3
here=$(dirname "$(readlink -f "$0")")
source "$here/doc_block.sh"
source "$here/slurm_cluster.sh"
cluster_check

rm -rf "$scratch" && mkdir -p "$scratch/submit" "$scratch/scratch"
doc_block "$src/docs/sweeps.md" slurm-array >"$scratch/fleet-sweep.sbatch"
doc_block "$src/docs/sweeps.md" slurm-merge >"$scratch/merge.sh"
ln -s "$src/scenarios" "$scratch/submit/scenarios"
cd "$scratch/submit"
export SCRATCH="$scratch/scratch"

# Which sweep the script runs: task 1 of 1 under a recording sitesim.
make_recording_shim "$scratch/shim"
PATH="$scratch/shim/bin:$PATH" SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=1 bash "$scratch/fleet-sweep.sbatch"
mapfile -t words < <(sweep_words_without_shard <"$(ls "$scratch"/shim/calls/* | head -n 1)")
[ "${words[0]}" = sweep ] || { echo "the doc's script does not run 'sitesim sweep': ${words[*]}" >&2; exit 1; }

export PATH="$build/bin:$PATH"
sitesim "${words[@]}" -o "$scratch/reference"

cluster_start
start=$(date +%s)
sbatch --wait "$scratch/fleet-sweep.sbatch"
echo "job array finished in $(( $(date +%s) - start )) s"
# It ran as an array: one task (and its log) per index of its --array line.
size=$(sed -n 's/^#SBATCH --array=1-\([0-9]*\).*/\1/p' "$scratch/fleet-sweep.sbatch")
logs=$(ls "$scratch"/submit/slurm-*_*.out | wc -l)
[ -n "$size" ] && [ "$logs" = "$size" ] || { echo "FAIL: $logs task logs for --array=1-$size" >&2; exit 1; }
bash "$scratch/merge.sh"

merged="$scratch/submit/$(grep -o -- '-o [^ ]*' "$scratch/merge.sh" | head -n 1 | cut -c4-)"
for f in sweep.csv sweep.svg; do
  cmp "$scratch/reference/$f" "$merged/$f" || { echo "FAIL: merged $f differs from the single-machine sweep" >&2; exit 1; }
done
echo "PASS: the doc's job array gives the single-machine sweep.csv and sweep.svg byte for byte"
