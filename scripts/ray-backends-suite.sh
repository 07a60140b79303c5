#!/usr/bin/env bash
# The frozen suite v1 with each ray backend (world.rays bullet and exact) for the presets default,
# navigator and paper, and a table of the per-family success rate and SPL of both, with bullet's
# 95% confidence intervals: the check docs/benchmarks.md ("Ray backends") reports, for deciding
# whether the exact backend may become the default. Writes out/ray-backends/<preset>-<backend>/.
#
#   scripts/ray-backends-suite.sh [OUT]    # needs build/aif (scripts/build.sh); 1-2 min
set -euo pipefail
cd "$(dirname "$0")/.."
aif=${AIF:-build/aif}
out=${1:-out/ray-backends}
jobs=${JOBS:-2}
mkdir -p "$out"
for preset in default navigator paper; do
  for rays in bullet exact; do
    rm -rf "$out/$preset-$rays"
    "$aif" eval --quiet --jobs "$jobs" --suite v1 --preset "$preset" --set world.rays="$rays" \
      --out "$out/$preset-$rays" >/dev/null
  done
done
python3 - "$out" <<'EOF'
import json, os, sys

out = sys.argv[1]

def families(preset, rays):
    with open(os.path.join(out, f"{preset}-{rays}", "summary.json")) as f:
        return json.load(f)["families"]

def episodes(preset, rays):
    with open(os.path.join(out, f"{preset}-{rays}", "episodes.jsonl")) as f:
        rows = [json.loads(line) for line in f]
    for r in rows:
        r.pop("wall_time_s", None)
    return {r["index"]: r for r in rows}

print("| preset | family | success bullet [95% CI] | success exact "
      "| SPL bullet [95% CI] | SPL exact | exact within the CIs |")
print("|---|---|---|---|---|---|---|")
for preset in ["default", "navigator", "paper"]:
    b, e = families(preset, "bullet"), families(preset, "exact")
    for name in b:
        sb, se = b[name]["success_rate"], e[name]["success_rate"]
        pb, pe = b[name]["metrics"]["spl"], e[name]["metrics"]["spl"]
        inside = (sb["ci95"][0] <= se["value"] <= sb["ci95"][1]
                  and pb["ci95"][0] <= pe["mean"] <= pb["ci95"][1])
        print(f"| {preset} | {name} | {sb['value']:.2f} [{sb['ci95'][0]:.2f}, {sb['ci95'][1]:.2f}] "
              f"| {se['value']:.2f} | {pb['mean']:.3f} [{pb['ci95'][0]:.3f}, {pb['ci95'][1]:.3f}] "
              f"| {pe['mean']:.3f} | {'yes' if inside else 'NO'} |")
print()
for preset in ["default", "navigator", "paper"]:
    b, e = episodes(preset, "bullet"), episodes(preset, "exact")
    differ = [i for i in b if b[i] != e.get(i)]
    success = sum(b[i]["success"] != e[i]["success"] for i in differ)
    steps = sum(b[i]["steps"] != e[i]["steps"] for i in differ)
    print(f"{preset}: {len(differ)} of {len(b)} episode records differ "
          f"({success} in success, {steps} in steps)")
EOF
