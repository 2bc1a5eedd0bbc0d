#!/usr/bin/env bash
# Both sides of the default tolerance policy, on the corpus and on any
# directories of traces given (e.g. the apps-dev traces that
# ../shared/fidelity/apps-compare.sh leaves in /tmp/gltape-apps):
#   detection   bench-conformance-perturbation: random single-call
#               perturbations, fraction of the significant ones detected
#   agreement   gltape compare of conformant implementations: llvmpipe vs
#               softpipe, soft vs llvmpipe; fraction of frames that match
# Usage: bench/conformance/run.sh BUILD [TRACE_DIR...]   (PER_KIND=N, default 5)
set -u
build=$(readlink -f "${1:?usage: run.sh BUILD [TRACE_DIR...]}"); shift
src=$(cd "$(dirname "$0")/../.." && pwd)
gltape=$build/cli/gltape
perturb=$build/bench/conformance/bench-conformance-perturbation
[ -x "$gltape" ] && [ -x "$perturb" ] || { echo "build gltape and bench-conformance-perturbation in $build first"; exit 2; }
sets=("corpus:$src/traces")
for d in "$@"; do sets+=("$(basename "$d"):$d"); done
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
for s in "${sets[@]}"; do
  name=${s%%:*}; dir=${s#*:}
  traces=("$dir"/*.gltape)
  [ -e "${traces[0]}" ] || { echo "$name: no traces in $dir"; continue; }
  echo "== $name: ${#traces[@]} traces"
  "$perturb" --per-kind "${PER_KIND:-5}" "${traces[@]}" | sed -n '/^| kind /,$p'
  for pair in "osmesa osmesa:env.GALLIUM_DRIVER=softpipe" "soft osmesa"; do
    set -- $pair
    line=$("$gltape" compare --a "$1" --b "$2" "${traces[@]}" 2>&1 | grep -E '^frames:' | tail -n 1)
    m=$(sed -nE 's/^frames: ([0-9]+) matched.*/\1/p' <<<"$line"); d=$(sed -nE 's/.* ([0-9]+) differed.*/\1/p' <<<"$line")
    if [ -n "$m" ] && [ -n "$d" ] && [ $((m + d)) -gt 0 ]; then
      echo "agreement $1 vs $2: $line ($(awk -v m="$m" -v d="$d" 'BEGIN{printf "%.1f%%", 100*m/(m+d)}') of frames match)"
    else
      echo "agreement $1 vs $2: no result (${line:-compare printed no summary})"
    fi
  done
done
