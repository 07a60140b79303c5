#!/usr/bin/env bash
# The presets side by side with the baselines and single-addition ablations, on the default
# room and on procedural furnished rooms: one Markdown table, cells
# "success % / SPL / blocked / escapes" (means per episode).
#
#   scripts/ablation-table.sh [AIF_BINARY] [OUT_DIR]     # default: build/aif, out/ablation
#
# Episodes: AIF_DEFAULT_EPISODES (40) seeds of the default room, AIF_RANDOM_EPISODES (200)
# random rooms (--seed 1). Every run is an ordinary `aif eval` folder under OUT_DIR.
set -euo pipefail
cd "$(dirname "$0")/.."
aif="${1:-build/aif}"
out="${2:-out/ablation}"
n_default="${AIF_DEFAULT_EPISODES:-40}"
n_random="${AIF_RANDOM_EPISODES:-200}"
rows=(
  "paper|--preset paper"
  "default|--preset default"
  "navigator|--preset navigator"
  "reactive|--controller reactive"
  "random|--controller random"
  "paper + sweep collision|--preset paper --set plant.collision=sweep"
  "paper + blocked penalty|--preset paper --set voices.safety.blocked_penalty=3"
  "paper + blocked is contact|--preset paper --set escape.blocked_is_contact=true"
  "navigator - field goal|--preset navigator --set voices.goal.distance=euclidean"
  "navigator - unseen penalty|--preset navigator --set voices.safety.unseen_penalty=0"
  "navigator - contact evidence|--preset navigator --set map.contact_evidence=false"
  "navigator, object starting awake|--preset navigator --set world.object_starts_asleep=false"
  "default, Bullet rays and object awake|--preset default --set world.rays=bullet --set world.object_starts_asleep=false"
  "navigator, Bullet rays|--preset navigator --set world.rays=bullet"
)
cell() {  # summary.json -> "success% / SPL / blocked / escapes"
  jq -r '"\(.success_rate.value * 100 | . * 10 | round / 10)% / \(.metrics.spl.mean * 100 | round / 100) / \(.metrics.blocked_steps.mean * 10 | round / 10) / \(.metrics.escapes.mean * 100 | round / 100)"' "$1"
}
echo "| run | default room ($n_default seeds) | random furnished rooms ($n_random) |"
echo "|---|---|---|"
for row in "${rows[@]}"; do
  label=${row%%|*}
  args=${row#*|}
  slug=$(echo "$label" | tr -c 'a-z0-9\n' '-')
  # shellcheck disable=SC2086
  "$aif" eval --quiet --episodes "$n_default" --scenes default --seed 0 $args --out "$out/$slug-default" >/dev/null
  # shellcheck disable=SC2086
  "$aif" eval --quiet --episodes "$n_random" --scenes random --seed 1 $args --out "$out/$slug-random" >/dev/null
  echo "| $label | $(cell "$out/$slug-default/summary.json") | $(cell "$out/$slug-random/summary.json") |"
done
