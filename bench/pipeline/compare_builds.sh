#!/bin/sh
# bench/pipeline/compare_builds.sh BASE_GLTAPE NEW_GLTAPE [TRACE...]: soft's
# replay speed in two builds of gltape, measured in one run on the same
# machine, best of $RUNS rounds per trace, each round replaying the trace on
# both builds in turn (so a slow spell of a shared machine hits both alike).
# Prints per trace the steady-state fps (`gltape replay --benchmark`, the
# frames after the first) of both and new/base; 1.00 is no change.
#
#   bench/pipeline/compare_builds.sh /tmp/before/bin/gltape build/cli/gltape
#
# Without TRACE arguments: every traces/*.gltape. For a change that adds
# work to the rasterizers (the pixel watch of `gltape history`, off unless a
# history is asked for, conformance/README.md) this shows its cost when off:
# new/base below 1.
set -u
BASE=${1:?usage: compare_builds.sh BASE_GLTAPE NEW_GLTAPE [TRACE...]}
NEW=${2:?usage: compare_builds.sh BASE_GLTAPE NEW_GLTAPE [TRACE...]}
shift 2
RUNS=${RUNS:-5}
root=$(cd "$(dirname "$0")/../.." && pwd)
[ $# -gt 0 ] || set -- "$root"/traces/*.gltape
steady() {  # GLTAPE TRACE -> seconds of the steady state, or "-"
  "$1" replay "$2" --backend soft --benchmark 2>/dev/null |
    sed -n 's/.*steady state [0-9]* frames in \([0-9.]*\) s.*/\1/p' | head -1
}
frames() {
  "$1" replay "$2" --backend soft --benchmark 2>/dev/null |
    sed -n 's/.*steady state \([0-9]*\) frames in.*/\1/p' | head -1
}
printf '%-28s %10s %10s %8s\n' trace base_fps new_fps new/base
for t in "$@"; do
  best_b="" best_n=""
  i=0
  while [ $i -lt "$RUNS" ]; do
    b=$(steady "$BASE" "$t"); n=$(steady "$NEW" "$t")
    best_b=$(awk -v a="$best_b" -v b="$b" 'BEGIN{ if (a == "" || b + 0 < a + 0) print b; else print a }')
    best_n=$(awk -v a="$best_n" -v b="$n" 'BEGIN{ if (a == "" || b + 0 < a + 0) print b; else print a }')
    i=$((i + 1))
  done
  f=$(frames "$NEW" "$t")
  awk -v name="$(basename "$t" .gltape)" -v f="$f" -v b="$best_b" -v n="$best_n" 'BEGIN{
    if (f + 0 == 0 || b + 0 == 0 || n + 0 == 0) { printf "%-28s %10s %10s %8s\n", name, "-", "-", "-"; exit }
    printf "%-28s %10.1f %10.1f %8.2f\n", name, f / b, f / n, b / n }'
done
