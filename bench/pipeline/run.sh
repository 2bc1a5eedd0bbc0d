#!/bin/sh
# bench/pipeline/run.sh BUILD_DIR: replay speed of our software pipeline
# (gltape replay --backend soft) against Mesa llvmpipe (--backend osmesa,
# LP_NUM_THREADS=$LP_THREADS) and Mesa softpipe (GALLIUM_DRIVER=softpipe),
# measured in one run on the same machine, best of $RUNS rounds (each round
# replays on the three backends in turn).
#
#   corpus:   every traces/*.gltape (3 frames each)
#   TRACE_DIR="DIR..." every DIR/*.gltape too (traces of real programs, e.g.
#             /tmp/gltape-apps); softpipe replays their first
#             $SOFTPIPE_FRAMES frames only (it is slow)
#   glxgears: $GEARS_FRAMES frames at 300x300 and at 1024x768, captured here
#             under Xvfb; softpipe replays the first $SOFTPIPE_FRAMES frames
#
# Each replay's time is split as `gltape replay --benchmark` prints it: the
# first frame (start-up: context creation, Mesa's shader compilation) and
# the frames after it (steady state). Columns:
#   first_ms   soft's and llvmpipe's first frame, milliseconds; first_x =
#              llvmpipe's / soft's (above 1: soft starts faster)
#   fps        frames per second after the first frame (steady state) of
#              soft, llvmpipe and softpipe; soft/llvm and soft/spipe are the
#              ratios of those (soft fps / other fps)
#   all/llvm   the ratio over the whole replay, first frame included
# Best of $RUNS: the smallest first-frame time and the smallest steady-state
# time of the rounds, each backend apart (a slow spell of the shared
# machine hits all three alike).
#
# TRACES="bump fog" limits the rows to the traces of those names,
# CORPUS=0 skips the corpus, GEARS_SIZES="" the glxgears rows.
#
# Ends with the lowest and the median steady-state soft/llvmpipe ratio
# against issue 24's goal (lowest >= 1.5, median >= 3) and the lowest
# soft/softpipe (target >= 10).
set -u
BUILD=${1:?usage: run.sh BUILD_DIR}
RUNS=${RUNS:-9}
GEARS_FRAMES=${GEARS_FRAMES:-2000}
SOFTPIPE_FRAMES=${SOFTPIPE_FRAMES:-300}
LP_THREADS=${LP_THREADS:-2}
GEARS_SIZES=${GEARS_SIZES-300x300 1024x768}  # empty: no glxgears rows
TRACE_DIR=${TRACE_DIR:-}
CORPUS=${CORPUS:-1}
GLTAPE=$BUILD/cli/gltape
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
W=$(mktemp -d /tmp/bench-pipeline-XXXXXX)
trap 'rm -rf "$W"' EXIT
[ -x "$GLTAPE" ] || { echo "bench-pipeline: $GLTAPE not built"; exit 1; }

# One replay: once TRACE BACKEND ENV FRAMES prints "FIRST REST", the first
# frame's seconds and those of the frames after it, or nothing if it failed.
once() {
  # shellcheck disable=SC2086
  env $3 "$GLTAPE" replay "$1" --backend "$2" $4 --benchmark 2>/dev/null | awk '
    /^first frame [0-9.]* s; steady state [0-9]* frames in [0-9.]* s:/ { first = $3; rest = $10 }
    /^first frame [0-9.]* s; steady state: no frames/ { first = $3; rest = 0 }
    /^replayed [0-9]* frames, [0-9]* calls in [0-9.]* s:/ { total = $7 }
    END { if (total != "" && first != "") print first, rest; else if (total != "") print total, 0 }'
}
# the smaller of two times ("" and FAIL lose)
best_of() { awk -v a="$1" -v b="$2" 'BEGIN{ if (a == "" || a == "FAIL") print b; else if (b == "" || b == "FAIL" || a + 0 < b + 0) print a; else print b }'; }
frames_of() { "$GLTAPE" info "$1" 2>/dev/null | sed -n 's/^frames: *\([0-9]*\).*/\1/p' | head -1; }

row() {  # NAME TRACE [SOFTPIPE_FRAMES]
  name=$1 trace=$2
  n=$(frames_of "$trace")
  [ -n "$n" ] || n=0
  pn=$n
  pf=""
  if [ -n "${3:-}" ] && [ "$3" -lt "$n" ]; then pn=$3; pf="--frames 0-$(($3 - 1))"; fi
  # $RUNS rounds, each replaying on the three backends in turn
  sa=FAIL sb=FAIL la=FAIL lb=FAIL pa=FAIL pb=FAIL i=0
  while [ $i -lt "$RUNS" ]; do
    # shellcheck disable=SC2046
    set -- $(once "$trace" soft "SOFTGL_THREADS=${SOFTGL_THREADS:-}" "") FAIL FAIL
    sa=$(best_of "$1" "$sa") sb=$(best_of "$2" "$sb")
    # shellcheck disable=SC2046
    set -- $(once "$trace" osmesa "LP_NUM_THREADS=$LP_THREADS" "") FAIL FAIL
    la=$(best_of "$1" "$la") lb=$(best_of "$2" "$lb")
    if [ -n "${SKIP_SOFTPIPE:-}" ]; then
      :
    else
      # shellcheck disable=SC2046
      set -- $(once "$trace" osmesa "GALLIUM_DRIVER=softpipe" "$pf") FAIL FAIL
      pa=$(best_of "$1" "$pa") pb=$(best_of "$2" "$pb")
    fi
    i=$((i + 1))
  done
  awk -v name="$name" -v n="$n" -v pn="$pn" -v sa="$sa" -v sb="$sb" -v la="$la" -v lb="$lb" -v pb="$pb" 'BEGIN {
    if (sa == "FAIL" || la == "FAIL") { printf "%-26s replay failed (soft %s, llvmpipe %s)\n", name, sa, la; exit }
    sf = (sb > 0) ? (n - 1) / sb : 0; lf = (lb > 0) ? (n - 1) / lb : 0;
    pcol = "-"; rcol = "-";
    if (pb != "FAIL" && pb > 0) { pfps = (pn - 1) / pb; pcol = sprintf("%.1f", pfps); rcol = sprintf("%.1f", sf / pfps) }
    printf "%-26s %6d %9.1f %9.1f %7.2f %9.1f %9.1f %9s %9.2f %10s %8.2f\n", name, n, 1000 * sa, 1000 * la, la / sa,
      sf, lf, pcol, (lf > 0) ? sf / lf : 0, rcol, (la + lb) / (sa + sb);
  }' | tee -a "$W/rows"
}

echo "bench-pipeline: $(nproc) cores, LP_NUM_THREADS=$LP_THREADS, SOFTGL_THREADS=${SOFTGL_THREADS:-cores}, best of $RUNS rounds; load average $(uptime | sed 's/.*load average: //')"
printf '%-26s %6s %9s %9s %7s %9s %9s %9s %9s %10s %8s\n' trace frames soft_1st_ms llvm_1st_ms first_x \
  soft_fps llvm_fps spipe_fps soft/llvm soft/spipe all/llvm
if [ "$CORPUS" != 0 ]; then
  for t in "$ROOT"/traces/*.gltape; do
    n=$(basename "$t" .gltape)
    case " ${TRACES:-$n} " in *" $n "*) row "$n" "$t" ;; esac
  done
fi
for d in $TRACE_DIR; do
  for t in "$d"/*.gltape; do
    [ -f "$t" ] || continue
    n=$(basename "$t" .gltape)
    case " ${TRACES:-$n} " in *" $n "*) row "$n" "$t" "$SOFTPIPE_FRAMES" ;; esac
  done
done
if [ -z "$GEARS_SIZES" ]; then
  :
elif command -v glxgears >/dev/null && command -v xvfb-run >/dev/null; then
  for geo in $GEARS_SIZES; do
    xvfb-run -a -s "-screen 0 1280x1024x24" "$GLTAPE" capture -o "$W/gears-$geo.gltape" --frames "$GEARS_FRAMES" -- \
      glxgears -geometry "$geo" >/dev/null 2>&1
    if "$GLTAPE" info "$W/gears-$geo.gltape" >/dev/null 2>&1; then
      row "glxgears-$geo" "$W/gears-$geo.gltape" "$SOFTPIPE_FRAMES"
    else
      echo "glxgears $geo: capture failed"
    fi
  done
else
  echo "(glxgears or xvfb-run not installed: glxgears rows skipped)"
fi
echo "load average after: $(uptime | sed 's/.*load average: //')"
# steady-state soft/llvmpipe: column 9; soft/softpipe: column 10
sort -g -k9,9 "$W/rows" | awk '$0 !~ /failed/ { r[++n] = $9; who[n] = $1 }
  END { if (n == 0) exit;
        med = (n % 2) ? r[(n + 1) / 2] : (r[n / 2] + r[n / 2 + 1]) / 2;
        printf "steady-state soft/llvmpipe: lowest %.2f (%s), median %.2f over %d traces; goal lowest >= 1.5: %s, median >= 3: %s\n",
          r[1], who[1], med, n, (r[1] >= 1.5) ? "met" : "NOT met", (med >= 3) ? "met" : "NOT met" }'
awk '$10 != "-" && $0 !~ /failed/ { r = $10; if (min == "" || r < min) { min = r; who = $1 } }
     END { if (min != "") { v = "NOT met"; if (min >= 10) v = "met";
           printf "lowest soft/softpipe: %.1f (%s); target >= 10: %s\n", min, who, v } }' "$W/rows"
