#!/usr/bin/env bash
# Submits a sharded `aif eval` sweep to Slurm: an array of SHARDS tasks (eval-array.sbatch) and
# the merge step (merge.sbatch) that runs once every task has succeeded. Prints both job ids.
#
#   scripts/slurm/sweep.sh out/sweep 8 --episodes 1000 --scenes random --seed 1
#
# Extra sbatch options go in SBATCH_ARGS (e.g. SBATCH_ARGS="--partition=short"); the aif binary
# is $AIF (default build/aif, made absolute so the jobs find it from any folder).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=${1:?usage: sweep.sh OUT SHARDS [aif eval options...]}
shards=${2:?usage: sweep.sh OUT SHARDS [aif eval options...]}
shift 2
aif=$(realpath "${AIF:-build/aif}")
mkdir -p "$out"
out=$(realpath "$out")
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_ARGS:-} --array="1-$shards" --output="$out/slurm-%A_%a.out" \
    --export=ALL,AIF="$aif",AIF_OUT="$out",AIF_SHARDS="$shards" "$here/eval-array.sbatch" "$@")
array=${array%%;*}
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SBATCH_ARGS:-} --dependency="afterok:$array" --output="$out/slurm-merge-%j.out" \
    --export=ALL,AIF="$aif" "$here/merge.sbatch" "$out")
merge=${merge%%;*}
echo "array job $array ($shards shards), merge job $merge; report in $out/report"
