#!/usr/bin/env bash
# The GNU parallel block of docs/sweeps.md, run as the doc writes it in a
# scratch directory holding scenarios/, with sitesim on the PATH; its merged
# sweep.csv and sweep.svg must be the single-machine sweep's byte for byte.
# usage: gnu_parallel_doc_test.sh BUILD_DIR SOURCE_DIR SCRATCH_DIR
set -euo pipefail
build=$1 src=$2 scratch=$3
here=$(dirname "$(readlink -f "$0")")
source "$here/doc_block.sh"
skip() { echo "SKIPPED: $*" >&2; exit 77; }
command -v parallel >/dev/null || skip "GNU parallel is not installed (setup.sh installs it)"
parallel --version 2>/dev/null | grep -q "GNU parallel" || skip "'parallel' is not GNU parallel (moreutils?)"

rm -rf "$scratch" && mkdir -p "$scratch/work" "$scratch/dry"
doc_block "$src/docs/sweeps.md" gnu-parallel >"$scratch/block.sh"
ln -s "$src/scenarios" "$scratch/work/scenarios"
ln -s "$src/scenarios" "$scratch/dry/scenarios"

# Which sweep the block runs: the block itself under a recording sitesim.
make_recording_shim "$scratch/shim"
(cd "$scratch/dry" && PATH="$scratch/shim/bin:$PATH" bash "$scratch/block.sh" </dev/null)
first_sweep=$(grep -l -x sweep "$scratch"/shim/calls/* | head -n 1)
mapfile -t words < <(sweep_words_without_shard <"$first_sweep")

export PATH="$build/bin:$PATH"
cd "$scratch/work"
sitesim "${words[@]}" -o "$scratch/reference"
bash "$scratch/block.sh" </dev/null
shards=$(ls -d "$scratch"/work/out/shard-*/runs | wc -l)
[ "$shards" -gt 1 ] || { echo "FAIL: the block ran $shards shard(s), not several" >&2; exit 1; }
merged="$scratch/work/$(grep -o -- '-o [^ ]*' "$scratch/block.sh" | tail -n 1 | cut -c4-)"
for f in sweep.csv sweep.svg; do
  cmp "$scratch/reference/$f" "$merged/$f" || { echo "FAIL: merged $f differs from the single-machine sweep" >&2; exit 1; }
done
echo "PASS: the doc's GNU parallel block gives the single-machine sweep.csv and sweep.svg byte for byte"
