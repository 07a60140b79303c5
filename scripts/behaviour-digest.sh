#!/usr/bin/env bash
# Digests of what the agent does, with the wall-clock fields removed, for proving that a change
# meant to keep behaviour (a refactor, a speed-up) keeps it: run it before and after, and diff.
#
#   scripts/behaviour-digest.sh [AIF_BINARY] > before.txt    # default: build/aif
#
# It runs a 600-episode evaluation on random rooms (--seed 1), a 100-seed evaluation of the
# default room, the frozen suite v1, and `aif run` with candidates.csv for seeds 0-4 of the
# default room, and prints one sha256 per output file. AIF_DIGEST_ARGS adds arguments to every
# command (e.g. AIF_DIGEST_ARGS="--preset navigator"). Left out: the wall-clock fields
# (wall_time_s, steps_per_second, summary.json's timing), the build (aif_version, aif_commit:
# before and after differ) and run.json (it carries a digest of the whole effective config, which
# changes whenever a config key is added; summary.json's copy of it too). Set AIF_DIGEST_KEEP=DIR
# to keep the outputs there.
set -euo pipefail
aif="${1:-build/aif}"
aif="$(cd "$(dirname "$aif")" && pwd)/$(basename "$aif")"
work="${AIF_DIGEST_KEEP:-$(mktemp -d)}"
mkdir -p "$work"
[ -n "${AIF_DIGEST_KEEP:-}" ] || trap 'rm -rf "$work"' EXIT

read -r -a extra <<< "${AIF_DIGEST_ARGS:-}"

digest() { printf '%s  %s\n' "$(sha256sum | cut -d' ' -f1)" "$1"; }

eval_digest() {  # name, aif eval arguments...
  local name="$1"
  shift
  rm -rf "$work/$name"
  "$aif" eval --quiet --jobs 2 --out "$work/$name" "${extra[@]}" "$@" >/dev/null
  jq -c 'del(.wall_time_s)' "$work/$name/episodes.jsonl" | jq -s -c 'sort_by(.index)[]' |
    digest "$name/episodes.jsonl"
  jq -S 'del(.timing, .run.config_digest, .run.aif_version, .run.aif_commit)' "$work/$name/summary.json" |
    digest "$name/summary.json"
}

eval_digest random600 --episodes 600 --scenes random --seed 1
eval_digest default100 --episodes 100 --scenes default --seed 0
eval_digest suite-v1 --suite v1

for seed in 0 1 2 3 4; do
  out="$work/run$seed"
  rm -rf "$out"
  "$aif" run --quiet --seed "$seed" --log-candidates --out "$out" "${extra[@]}"
  for f in steps.csv candidates.csv map.pgm map.yaml uncertainty.pgm visits.pgm topdown.svg; do
    digest "run$seed/$f" < "$out/$f"
  done
  jq -S 'del(.wall_time_s, .steps_per_second, .aif_version, .aif_commit)' "$out/summary.json" |
    digest "run$seed/summary.json"
done
