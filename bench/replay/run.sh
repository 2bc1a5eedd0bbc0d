#!/bin/sh
# bench/replay/run.sh BUILD_DIR: replay cost of `gltape replay` against
# apitrace's eglretrace and glretrace, on the same programs' traces and the
# same GL (Mesa llvmpipe), measured in one run, alternating, best of $RUNS.
#
#   storm:    prog-storm (tests/programs), $STORM_FRAMES frames of
#             $STORM_CALLS immediate-mode calls (call-heavy)
#   glxgears: $GEARS_FRAMES frames
#
# Each program is traced twice: by apitrace (apitrace trace) and by gltape
# (gltape capture; for prog-storm, bench-replay-storm-trace writes the same
# call stream if the capture fails). Replays: eglretrace --headless
# (surfaceless EGL) and glretrace (GLX on Xvfb) against gltape replay
# --backend egl (surfaceless EGL) and osmesa, all with --benchmark.
# Prints seconds, ns/call (calls = gltape's count of the trace's GL calls) and
# the ratio gltape/eglretrace; target on the storm: <= 0.25.
set -u
BUILD=${1:?usage: run.sh BUILD_DIR}
RUNS=${RUNS:-3}
STORM_FRAMES=${STORM_FRAMES:-30}
STORM_CALLS=${STORM_CALLS:-200000}
GEARS_FRAMES=${GEARS_FRAMES:-2000}
GLTAPE=$BUILD/cli/gltape
STORM=$BUILD/tests/programs/prog-storm
MKSTORM=$BUILD/bench/replay/bench-replay-storm-trace
W=$(mktemp -d /tmp/bench-replay-XXXXXX)
trap 'rm -rf "$W"' EXIT
export LP_NUM_THREADS=${LP_NUM_THREADS:-2}

for tool in apitrace eglretrace glretrace xvfb-run; do
  command -v $tool >/dev/null || { echo "bench-replay: $tool not installed; skipped"; exit 0; }
done
[ -x "$GLTAPE" ] || { echo "bench-replay: $GLTAPE not built"; exit 1; }

# seconds of one replay, from the tool's own summary line
apitrace_secs() { sed -n 's/^Rendered [0-9]* frames in \([0-9.e+-]*\) secs.*/\1/p' | tail -1; }
gltape_secs() { sed -n 's/^replayed [0-9]* frames, [0-9]* calls in \([0-9.]*\) s:.*/\1/p' | tail -1; }
min() { awk 'NR==1||$1<m{m=$1} END{print m}'; }

bench_one() {  # NAME APITRACE_TRACE GLTAPE_TRACE
  name=$1; at=$2; gt=$3
  calls=$("$GLTAPE" replay "$gt" --backend egl --benchmark 2>/dev/null | sed -n 's/^replayed [0-9]* frames, \([0-9]*\) calls.*/\1/p')
  [ -n "$calls" ] || { echo "$name: gltape replay failed"; "$GLTAPE" replay "$gt" --backend egl --benchmark; return; }
  : >"$W/egl" ; : >"$W/glx" ; : >"$W/g_egl" ; : >"$W/g_osmesa"
  i=0
  while [ $i -lt "$RUNS" ]; do
    WAFFLE_PLATFORM=surfaceless_egl eglretrace --headless --benchmark "$at" 2>/dev/null | apitrace_secs >>"$W/egl"
    xvfb-run -a -s "-screen 0 1024x768x24" glretrace --benchmark "$at" 2>/dev/null | apitrace_secs >>"$W/glx"
    "$GLTAPE" replay "$gt" --backend egl --benchmark 2>/dev/null | gltape_secs >>"$W/g_egl"
    "$GLTAPE" replay "$gt" --backend osmesa --benchmark 2>/dev/null | gltape_secs >>"$W/g_osmesa"
    i=$((i + 1))
  done
  e=$(min <"$W/egl"); x=$(min <"$W/glx"); ge=$(min <"$W/g_egl"); go=$(min <"$W/g_osmesa")
  echo "$name: $calls calls, best of $RUNS runs (seconds, ns/call):"
  awk -v c="$calls" -v e="$e" -v x="$x" -v ge="$ge" -v go="$go" 'BEGIN {
    printf "  eglretrace --headless  %8.3f s  %7.1f ns/call\n", e, e * 1e9 / c;
    printf "  glretrace (Xvfb GLX)   %8.3f s  %7.1f ns/call\n", x, x * 1e9 / c;
    printf "  gltape replay egl      %8.3f s  %7.1f ns/call   ratio to eglretrace %.3f\n", ge, ge * 1e9 / c, ge / e;
    printf "  gltape replay osmesa   %8.3f s  %7.1f ns/call   ratio to eglretrace %.3f\n", go, go * 1e9 / c, go / e;
  }'
}

# --- prog-storm ---
xvfb-run -a -s "-screen 0 1024x768x24" apitrace trace -o "$W/storm.trace" "$STORM" --frames "$STORM_FRAMES" \
  --calls-per-frame "$STORM_CALLS" >/dev/null 2>&1
xvfb-run -a -s "-screen 0 1024x768x24" "$GLTAPE" capture -o "$W/storm.gltape" -- "$STORM" --frames "$STORM_FRAMES" \
  --calls-per-frame "$STORM_CALLS" >/dev/null 2>&1
if ! "$GLTAPE" info "$W/storm.gltape" >/dev/null 2>&1; then
  echo "(gltape capture of prog-storm failed: storm trace written by bench-replay-storm-trace, same calls)"
  "$MKSTORM" "$W/storm.gltape" --frames "$STORM_FRAMES" --calls-per-frame "$STORM_CALLS"
fi
bench_one "storm (prog-storm, $STORM_FRAMES x $STORM_CALLS calls)" "$W/storm.trace" "$W/storm.gltape"
ratio=$(awk -v a="$(min <"$W/g_egl")" -v b="$(min <"$W/egl")" 'BEGIN{printf "%.3f", a/b}')
echo "storm target: gltape/eglretrace <= 0.25: $ratio $(awk -v r="$ratio" 'BEGIN{print (r <= 0.25) ? "(met)" : "(NOT met)"}')"

# --- glxgears ---
if command -v glxgears >/dev/null; then
  xvfb-run -a -s "-screen 0 1024x768x24" "$GLTAPE" capture -o "$W/gears.gltape" --frames "$GEARS_FRAMES" -- glxgears \
    >/dev/null 2>&1
  # apitrace has no frame limit: trace for a while, then keep the same frames.
  secs=$(awk -v f="$GEARS_FRAMES" 'BEGIN{print int(f / 300) + 5}')
  xvfb-run -a -s "-screen 0 1024x768x24" timeout -s TERM "$secs" apitrace trace -o "$W/gears-all.trace" glxgears \
    >/dev/null 2>&1
  apitrace trim --frames="0-$((GEARS_FRAMES - 1))" -o "$W/gears.trace" "$W/gears-all.trace" >/dev/null 2>&1 ||
    cp "$W/gears-all.trace" "$W/gears.trace"
  if "$GLTAPE" info "$W/gears.gltape" >/dev/null 2>&1; then
    bench_one "glxgears ($GEARS_FRAMES frames)" "$W/gears.trace" "$W/gears.gltape"
  else
    echo "glxgears: gltape capture failed; skipped"
  fi
fi
