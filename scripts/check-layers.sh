#!/usr/bin/env bash
# The library's layers (CMakeLists.txt, docs/architecture.md) as include rules: a layer's sources
# include only its own headers and those of the layers below it.
#   core   src/{world,agent,planner,voices,routines,controllers,episode}: no io, eval or render
#   io     src/io, and the procedural rooms (src/world/random_scene.cpp, src/world/families/,
#          built with aif_io: they read their knobs through the config's checks): no eval or render
#   eval   src/eval: no render
#   batch  src/batch, include/aif/batch: the core and threads only (no io, eval or render)
#   front ends  apps/aif, python/src: public headers (include/aif/) and their own only; and
#               every public header is one the front ends reach (directly or through another)
#   fit    src/fit, include/aif/fit: over eval (no render; of the batch only its private worker
#          pool, for the recovery study's threads)
# The io layer's public headers are listed here (the others in include/aif/ are the core's, and
# include/aif/eval/, include/aif/render/ are their layers'). Run by ctest (Layers.IncludeRules).
set -euo pipefail
shopt -s nullglob  # a pattern that matches nothing (no .inl today) adds no word
cd "$(dirname "$0")/.."
io_headers='version|temp_paths|nearest_name|config_io|scene_io|outputs|run_log|topdown|files|recorded_episode|presets|random_scene|suite'
status=0
check() {  # layer, forbidden include pattern, folders...
  local layer=$1 pattern=$2
  shift 2
  local hits
  hits=$(grep -rnE "#include \"aif/(${pattern})" "$@" --include='*.cpp' --include='*.hpp' --include='*.inl' || true)
  if [ -n "$hits" ]; then
    echo "layer $layer includes a header of a layer above it:"
    echo "$hits"
    status=1
  fi
}
core_dirs=(src/agent src/planner src/voices src/routines src/controllers src/episode)
for f in src/world/*.cpp src/world/*.hpp; do
  [ "$f" = src/world/random_scene.cpp ] || core_dirs+=("$f")
done
core_headers=()
for f in include/aif/*.hpp include/aif/*.def; do
  base=$(basename "$f"); base=${base%.*}
  [[ "$base" =~ ^(${io_headers})$ ]] || core_headers+=("$f")
done
check core "(${io_headers})\.hpp|eval/|render/|batch/|fit/" "${core_dirs[@]}" "${core_headers[@]}"
check io "eval/|render/|batch/|fit/" src/io src/world/random_scene.cpp src/world/families
check batch "(${io_headers})\.hpp|eval/|render/|fit/" src/batch include/aif/batch
check eval "render/|fit/" src/eval include/aif/eval
check fit "render/|batch/" src/fit include/aif/fit
# The front ends (the CLI in apps/aif, the Python module in python/src) include the library's
# public headers (include/aif/) and their own, never a private one of src/.
for f in apps/aif/*.cpp apps/aif/*.hpp python/src/*.cpp python/src/*.hpp; do
  while IFS= read -r header; do
    [ -f "$(dirname "$f")/$header" ] && continue
    echo "front end $f includes $header: neither a public header (aif/...) nor one of its own"
    status=1
  done < <(sed -n 's/^#include "\([^"]*\)".*/\1/p' "$f" | grep -v '^aif/' || true)
done
# A public header is one the front ends need: every file of include/aif is included by a front
# end, or by a public header one includes. One that no front end reaches belongs beside its
# sources in src/.
reached=()
frontier=$(sed -n 's/^#include "\(aif\/[^"]*\)".*/\1/p' apps/aif/*.cpp apps/aif/*.hpp python/src/*.cpp python/src/*.hpp | sort -u)
declare -A seen=()
while [ -n "$frontier" ]; do
  next=""
  for h in $frontier; do
    [ -n "${seen[$h]:-}" ] && continue
    seen[$h]=1
    reached+=("$h")
    [ -f "include/$h" ] && next+=" $(sed -n 's/^#include "\(aif\/[^"]*\)".*/\1/p' "include/$h")"
  done
  frontier=$(echo "$next" | tr ' ' '\n' | sort -u | grep . || true)
done
while IFS= read -r f; do
  h=${f#include/}
  [ -n "${seen[$h]:-}" ] && continue
  echo "public header $f: no front end (apps/aif, python/src) includes it, even through another; move it beside its sources in src/"
  status=1
done < <(find include/aif -type f \( -name '*.hpp' -o -name '*.inl' -o -name '*.def' \) | sort)
# Every io header named above exists (a renamed one would silently leave the rules).
for h in ${io_headers//|/ }; do
  [ -f "include/aif/$h.hpp" ] || { echo "io header include/aif/$h.hpp listed but missing"; status=1; }
done
[ $status -eq 0 ] && echo "layers: include rules hold"
exit $status
