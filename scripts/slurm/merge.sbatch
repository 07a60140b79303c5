#!/usr/bin/env bash
# The merge step of a sweep: `aif report` over every shard folder below the sweep folder, into
# $1/report (report.md with the comparison table, summary.json, merged episodes, plots).
#
#   sbatch --dependency=afterok:<array job id> scripts/slurm/merge.sbatch out/sweep
#
# Environment: AIF the aif binary (default build/aif).
#SBATCH --job-name=aif-merge
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
set -euo pipefail
aif=${AIF:-build/aif}
sweep=${1:?usage: merge.sbatch SWEEP_FOLDER}
exec "$aif" report "$sweep" --out "$sweep/report"
