#!/usr/bin/env bash
# Regenerates a frozen evaluation suite (docs/evaluation.md#frozen-suites): the scene files
# <out>/<family>/<family>-<seed>.yaml, each `aif scene random --family F --seed S` with the
# default knobs and robot, and the manifest <out>/suite.yaml that `aif eval --suite` reads.
#
#   scripts/make-suite.sh [VERSION [OUT_DIR [AIF_BINARY]]]   # default: v1 suites/v1 build/aif
#                                                            # (of the repository)
#
# A version is frozen once committed: tests/suite_test.cpp regenerates v1 and checks that every
# file equals the repository's byte for byte, so a generator change that alters a room fails
# there. Such a change gets a new version (a new case below, written to suites/v2), never a
# silently different v1; an existing folder is never overwritten. The folder is written whole or
# not at all (built aside, then moved).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
version="${1:-v1}"
out="${2:-$root/suites/$version}"
aif="${3:-$root/build/aif}"

case "$version" in
  v1)
    # 7 families x 50 scenes x 2 episode seeds = 700 episodes (100 per family: a 100% success
    # has a Wilson 95% lower bound of 96.3%), under a minute on 2 cores.
    families="furnished divider zigzag utrap corridor narrow-door house"
    scene_seeds="$(seq -s ' ' 1 50)"
    episode_seeds="1 2"
    ;;
  *)
    echo "make-suite.sh: $version: unknown suite version (known: v1)" >&2
    exit 2
    ;;
esac
[ -x "$aif" ] || { echo "make-suite.sh: $aif: no aif binary (build it first)" >&2; exit 2; }
# A made suite is frozen: never overwritten (remove the folder by hand to make it anew before it
# is committed; compare against a committed one by writing elsewhere).
if [ -e "$out" ]; then
  echo "make-suite.sh: $out exists: a suite is frozen once made; write to another folder to compare" >&2
  exit 2
fi

# Built beside the target (one filesystem), so the final move is one rename.
mkdir -p "$(dirname "$out")"
work="$(mktemp -d "$(dirname "$out")/.make-suite.XXXXXX")"
trap 'rm -rf "$work"' EXIT
list() { echo "$*" | sed 's/ /, /g'; }
{
  echo "# aif evaluation suite $version, written by scripts/make-suite.sh: do not edit (a change makes a"
  echo "# new version). Each scene <family>/<family>-<seed>.yaml is \`aif scene random --family <family>"
  echo "# --seed <seed>\` with the default knobs and robot; each runs once per episode seed"
  echo "# (\`aif run --scene <file> --seed <episode seed>\`). Run them all with \`aif eval --suite $version\`."
  echo "suite: $version"
  echo "families:"
  for f in $families; do
    echo "  - {family: $f, scene_seeds: [$(list $scene_seeds)], episode_seeds: [$(list $episode_seeds)]}"
  done
} > "$work/suite.yaml"
for f in $families; do
  mkdir -p "$work/$f"
  for s in $scene_seeds; do
    "$aif" scene random --family "$f" --seed "$s" --out "$work/$f/$f-$s.yaml"
  done
done
chmod 755 "$work"
mv "$work" "$out"
trap - EXIT
echo "make-suite.sh: suite $version in $out ($(echo $families | wc -w) families, $(find "$out" -name '*-*.yaml' | wc -l) scenes)"
