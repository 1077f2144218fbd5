#!/usr/bin/env bash
#SBATCH --job-name=phantom-bake-merge
#SBATCH --cpus-per-task=1
#SBATCH --ntasks=1
# Joins OUTDIR/shard-0.bin .. shard-(N-1).bin into OUTDIR/merged.bin; submit it with
# --dependency=afterok:ARRAY_JOB_ID so it runs once every shard has succeeded.
#   sbatch --dependency=afterok:ID merge.sbatch PHANTOM_BAKE OUTDIR N
set -euo pipefail
bake=$1 out=$2 shards=$3
files=()
for ((i = 0; i < shards; ++i)); do files+=("$out/shard-$i.bin"); done
exec "$bake" merge "${files[@]}" --out "$out/merged.bin"
