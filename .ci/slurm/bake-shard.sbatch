#!/usr/bin/env bash
#SBATCH --job-name=phantom-bake-shard
#SBATCH --cpus-per-task=1
#SBATCH --ntasks=1
# One shard of a transfer bake: array task I of N bakes the vertices of shard I/N into OUTDIR/shard-I.bin.
#   sbatch --array=0-$((N-1)) bake-shard.sbatch PHANTOM_BAKE MESH OUTDIR N [bake options...]
# N is passed, not read from SLURM_ARRAY_TASK_COUNT, so that one task resubmitted alone
# (--array=I) bakes the same shard. The file appears under its name only when whole.
set -euo pipefail
bake=$1 mesh=$2 out=$3 shards=$4
shift 4
exec "$bake" "$mesh" --shard "$SLURM_ARRAY_TASK_ID/$shards" --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --out "$out/shard-$SLURM_ARRAY_TASK_ID.bin" "$@"
