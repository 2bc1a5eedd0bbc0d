#!/bin/sh
# bench/pipeline/run.sh BUILD_DIR: replay speed of our software pipeline
# (gltape replay --backend soft) against Mesa llvmpipe (--backend osmesa,
# LP_NUM_THREADS=$LP_THREADS) and Mesa softpipe (GALLIUM_DRIVER=softpipe),
# measured in one run on the same machine, best of $RUNS rounds (each round
# replays on the three backends in turn).
#
#   corpus:   every traces/*.gltape (whole replay, 3 frames each: context
#             creation and Mesa's shader compilation included, as a CI job
#             pays them)
#   glxgears: $GEARS_FRAMES frames at 300x300 and at 1024x768, captured here
#             under Xvfb; softpipe replays the first $SOFTPIPE_FRAMES frames
#             only (it is slow): its fps is over those frames
#
# TRACES="bump fog" limits the corpus rows to those traces, GEARS_SIZES=""
# skips the glxgears rows (quick checks; the full run is the measurement).
#
# Prints frames per second and the ratios soft/llvmpipe (target >= 1.0) and
# soft/softpipe (target >= 10), ratio = soft fps / other fps.
set -u
BUILD=${1:?usage: run.sh BUILD_DIR}
RUNS=${RUNS:-9}
GEARS_FRAMES=${GEARS_FRAMES:-2000}
SOFTPIPE_FRAMES=${SOFTPIPE_FRAMES:-300}
LP_THREADS=${LP_THREADS:-2}
GEARS_SIZES=${GEARS_SIZES-300x300 1024x768}  # empty: no glxgears rows
GLTAPE=$BUILD/cli/gltape
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
W=$(mktemp -d /tmp/bench-pipeline-XXXXXX)
trap 'rm -rf "$W"' EXIT
[ -x "$GLTAPE" ] || { echo "bench-pipeline: $GLTAPE not built"; exit 1; }

# seconds of one replay: once TRACE BACKEND ENV FRAMES
once() {
  # shellcheck disable=SC2086
  env $3 "$GLTAPE" replay "$1" --backend "$2" $4 --benchmark 2>/dev/null |
    sed -n 's/^replayed [0-9]* frames, [0-9]* calls in \([0-9.]*\) s:.*/\1/p' | tail -1
}
# the smaller of two times ("" and FAIL lose)
best_of() { awk -v a="$1" -v b="$2" 'BEGIN{ if (a == "" || a == "FAIL") print b; else if (b == "" || b == "FAIL" || a + 0 < b + 0) print a; else print b }'; }
frames_of() { "$GLTAPE" info "$1" 2>/dev/null | sed -n 's/^frames: *\([0-9]*\).*/\1/p' | head -1; }

row() {  # NAME TRACE [SOFTPIPE_FRAMES]
  n=$(frames_of "$2")
  [ -n "$n" ] || n=0
  pn=$n
  pf=""
  if [ -n "${3:-}" ] && [ "$3" -lt "$n" ]; then pn=$3; pf="--frames 0-$(($3 - 1))"; fi
  # $RUNS rounds, each replaying on the three backends in turn, best time of
  # each: a slow spell of the (shared) machine hits all three alike
  s=FAIL l=FAIL p=FAIL i=0
  while [ $i -lt "$RUNS" ]; do
    s=$(best_of "$(once "$2" soft "SOFTGL_THREADS=${SOFTGL_THREADS:-}" "")" "$s")
    l=$(best_of "$(once "$2" osmesa "LP_NUM_THREADS=$LP_THREADS" "")" "$l")
    p=$(best_of "$(once "$2" osmesa "GALLIUM_DRIVER=softpipe" "$pf")" "$p")
    i=$((i + 1))
  done
  awk -v name="$1" -v n="$n" -v pn="$pn" -v s="$s" -v l="$l" -v p="$p" 'BEGIN {
    if (s == "FAIL" || l == "FAIL") { printf "%-26s replay failed (soft %s, llvmpipe %s)\n", name, s, l; exit }
    sf = n / s; lf = n / l;
    pcol = "failed"; rcol = "-";
    if (p != "FAIL") { pfps = pn / p; pcol = sprintf("%.1f", pfps); rcol = sprintf("%.1f", sf / pfps) }
    printf "%-26s %6d %10.1f %10.1f %10s %9.2f %10s\n", name, n, sf, lf, pcol, sf / lf, rcol;
  }' | tee -a "$W/rows"
}

echo "bench-pipeline: $(nproc) cores, LP_NUM_THREADS=$LP_THREADS, SOFTGL_THREADS=${SOFTGL_THREADS:-cores}, best of $RUNS rounds"
printf '%-26s %6s %10s %10s %10s %9s %10s\n' trace frames soft_fps llvm_fps spipe_fps soft/llvm soft/spipe
for t in "$ROOT"/traces/*.gltape; do
  n=$(basename "$t" .gltape)
  case " ${TRACES:-$n} " in *" $n "*) row "$n" "$t" ;; esac
done
if [ -z "$GEARS_SIZES" ]; then
  :
elif command -v glxgears >/dev/null && command -v xvfb-run >/dev/null; then
  for geo in $GEARS_SIZES; do
    xvfb-run -a -s "-screen 0 1280x1024x24" "$GLTAPE" capture -o "$W/gears-$geo.gltape" --frames "$GEARS_FRAMES" -- \
      glxgears -geometry "$geo" >/dev/null 2>&1
    if "$GLTAPE" info "$W/gears-$geo.gltape" >/dev/null 2>&1; then
      row "glxgears $geo" "$W/gears-$geo.gltape" "$SOFTPIPE_FRAMES"
    else
      echo "glxgears $geo: capture failed"
    fi
  done
else
  echo "(glxgears or xvfb-run not installed: glxgears rows skipped)"
fi
awk '$0 !~ /failed/ { r = $(NF - 1); if (min == "" || r < min) { min = r; who = $1 " " $2 } }
     END { if (min != "") { v = "NOT met"; if (min >= 1.0) v = "met";
           printf "lowest soft/llvmpipe: %.2f (%s); target >= 1.0: %s\n", min, who, v } }' "$W/rows"
awk '$NF != "-" && $0 !~ /failed/ { r = $NF; if (min == "" || r < min) { min = r; who = $1 " " $2 } }
     END { if (min != "") { v = "NOT met"; if (min >= 10) v = "met";
           printf "lowest soft/softpipe: %.1f (%s); target >= 10: %s\n", min, who, v } }' "$W/rows"
