#!/usr/bin/env bash
# One shard of an `aif eval` sweep per Slurm array task. Task K of an array 1-N runs the episodes
# i with i mod N = K - 1 into $AIF_OUT/shard-K. It always passes --resume, so a task that was
# preempted or requeued continues where it stopped instead of starting again.
#
#   AIF_OUT=out/sweep AIF_SHARDS=8 sbatch --array=1-8 scripts/slurm/eval-array.sbatch \
#       --episodes 1000 --scenes random --seed 1 --controller aif
#
# Environment: AIF_OUT (required) the sweep folder; AIF_SHARDS (required) the shard count N;
# AIF the aif binary (default build/aif). N is not taken from the array: a task resubmitted on
# its own (sbatch --array=3) must still run shard 3/N, not 3/1.
#
#   AIF_OUT=out/sweep AIF_SHARDS=8 sbatch --array=3 scripts/slurm/eval-array.sbatch <same options>
# Then merge with scripts/slurm/merge.sbatch (scripts/slurm/sweep.sh submits both).
#SBATCH --job-name=aif-eval
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail
aif=${AIF:-build/aif}
out=${AIF_OUT:?set AIF_OUT to the sweep folder}
k=${SLURM_ARRAY_TASK_ID:?submit this script as an array job (sbatch --array=1-N)}
n=${AIF_SHARDS:?set AIF_SHARDS to the shard count N of the sweep (scripts/slurm/sweep.sh does)}
exec "$aif" eval "$@" --shard "$k/$n" --resume --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet \
    --out "$out/shard-$k"
