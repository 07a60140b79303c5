#!/usr/bin/env bash
# The parameter-recovery study of docs/fitting.md: the default agent with softmax selection at
# precision 3 (a mean posterior entropy of about 0.9 nats), 20 samples each of 10, 30, 100 and
# 300 episodes, in the default room with the object's place known and with it to be searched
# for. Writes out/recovery-known/ and out/recovery-search/ (recovery.json, the figures) and
# prints the tables.
#
#   scripts/recovery-study.sh [AIF_BINARY]    # default: build/aif (scripts/build.sh makes it)
set -euo pipefail
cd "$(dirname "$0")/.."
aif="${1:-build/aif}"
[ -x "$aif" ] || scripts/build.sh >/dev/null
common=(recovery --precision 3 --episodes 10,30,100,300 --repeats 20 --seed 0)
"$aif" "${common[@]}" --out out/recovery-known
"$aif" "${common[@]}" --set task.object_known=false --out out/recovery-search
