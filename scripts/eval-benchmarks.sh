#!/usr/bin/env bash
# The evaluation benchmarks of docs/evaluation.md, "Results (measured)": throughput (1,000 random
# rooms, --jobs 2), quality on 500 random rooms of default difficulty and on 100 seeds of the
# default room for the paper's agent, the baselines and every single-voice ablation, the same on
# the frozen suite v1 (every room family: the table of variants x families), and a clutter
# sweep for the plots. Writes out/bench/ (one run folder per variant) and out/bench/report*/
# (aif report).
#
#   scripts/eval-benchmarks.sh            # needs build/aif (scripts/build.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
aif=${AIF:-build/aif}
out=${1:-out/bench}
jobs=${JOBS:-2}
rm -rf "$out"
mkdir -p "$out"

echo "== throughput: 1000 random rooms, --jobs $jobs"
start=$(date +%s.%N)
"$aif" eval --quiet --episodes 1000 --scenes random --seed 1 --jobs "$jobs" --out "$out/throughput"
end=$(date +%s.%N)
awk -v s="$start" -v e="$end" 'BEGIN { printf "1000 episodes in %.1f s (%.0f episodes/s)\n", e - s, 1000 / (e - s) }' |
  tee "$out/throughput.txt"

variants=(
  "aif|"
  "reactive|--controller reactive"
  "random|--controller random"
  "no-goal|--ablate goal"
  "no-safety|--ablate safety"
  "no-epistemic|--ablate epistemic"
  "no-efficiency|--ablate efficiency"
  "no-memory|--ablate memory"
  "no-adapt|--no-adapt"
  "no-calibrate|--no-calibrate"
)
for v in "${variants[@]}"; do
  name=${v%%|*}
  args=${v#*|}
  echo "== $name"
  # shellcheck disable=SC2086
  "$aif" eval --quiet --episodes 500 --scenes random --seed 1 --jobs "$jobs" $args --out "$out/random/$name"
  # shellcheck disable=SC2086
  "$aif" eval --quiet --episodes 100 --scenes default --seed 0 --jobs "$jobs" $args --out "$out/default/$name"
  # shellcheck disable=SC2086
  "$aif" eval --quiet --suite v1 --jobs "$jobs" $args --out "$out/suite/$name"
done
for name in aif reactive random; do
  args=""
  [ "$name" = aif ] || args="--controller $name"
  echo "== clutter sweep: $name"
  # shellcheck disable=SC2086
  "$aif" eval --quiet --episodes 500 --scenes random --clutter 0.04:0.30 --seed 2 --jobs "$jobs" $args \
    --out "$out/clutter/$name"
done
# The table in the order of the variants above: random rooms first, then the default room.
folders=()
for set in random default; do
  for v in "${variants[@]}"; do folders+=("$out/$set/${v%%|*}"); done
done
"$aif" report "${folders[@]}" --no-plots --out "$out/report"
# The suite: a row per variant, a column per room family (success / SPL), then a block per family.
suite_folders=()
for v in "${variants[@]}"; do suite_folders+=("$out/suite/${v%%|*}"); done
"$aif" report "${suite_folders[@]}" --no-plots --out "$out/report-suite"
"$aif" report "$out/clutter/aif" "$out/clutter/reactive" "$out/clutter/random" --out "$out/report-clutter"
