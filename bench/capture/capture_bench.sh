#!/bin/bash
# capture_bench.sh GLTAPE PROG_STORM [RUNS]
# Capture cost per call and trace size, measured in one run against the same
# program untraced and against `apitrace trace`, on prog-storm (200000
# glColor3f/glNormal3f/glVertex3f calls per frame, 64x64 window, 30 frames)
# and on glxgears. Prints ns/call over untraced, bytes/call and the ratios.
# Each configuration runs RUNS times (default 3); the fastest run counts.
set -u
GLTAPE=$1; STORM=$2; RUNS=${3:-3}
if [ -z "${GLTAPE_IN_XVFB:-}" ]; then
    command -v xvfb-run >/dev/null 2>&1 || { echo "xvfb-run not found"; exit 77; }
    GLTAPE_IN_XVFB=1 exec xvfb-run -a -s "-screen 0 1280x1024x24" "$0" "$@"
fi
work=$(mktemp -d /tmp/gltape-capture-bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
have_apitrace=0; command -v apitrace >/dev/null && have_apitrace=1

# The same allocator behaviour for every run: glibc raises its mmap
# threshold when a big block is freed, which the shim's chunk buffers do, and
# that alone made Mesa's per-frame allocations cheaper (traced runs faster than
# untraced). llvmpipe rasterizes on the calling thread, for steadier timings.
export GLIBC_TUNABLES=glibc.malloc.mmap_threshold=33554432 LP_NUM_THREADS=0

# run_storm CMD...: prints "WALL CPU" (the program's own frame-loop time and
# the process's user+system CPU seconds, compression thread included).
run_storm() {
    local wall cpu
    wall=$(/usr/bin/time -f "%U %S" -o time.out "$@" 2>/dev/null | sed -n 's/.*seconds=\([0-9.]*\).*/\1/p')
    cpu=$(awk '{print $1+$2}' time.out)
    [ -n "$wall" ] && echo "$wall $cpu"
}
best_storm() {  # N CMD...: the fastest wall time of N runs and the smallest CPU time
    local n=$1; shift
    local bw="" bc="" r w c
    for _ in $(seq "$n"); do
        r=$(run_storm "$@") || continue
        [ -z "$r" ] && continue
        w=${r% *}; c=${r#* }
        if [ -z "$bw" ] || awk "BEGIN{exit !($w < $bw)}"; then bw=$w; fi
        if [ -z "$bc" ] || awk "BEGIN{exit !($c < $bc)}"; then bc=$c; fi
    done
    echo "$bw $bc"
}
storm_args="--frames 30 --calls-per-frame 200000"
ns() { awk "BEGIN{printf \"%.1f\", ($1-$2)*1e9/$3}"; }

echo "== prog-storm $storm_args (best of $RUNS; apitrace best of ${APITRACE_RUNS:=1}) =="
read -r w_plain c_plain <<< "$(best_storm "$RUNS" "$STORM" $storm_args)"
read -r w_g c_g <<< "$(best_storm "$RUNS" "$GLTAPE" capture -o storm.gltape -- "$STORM" $storm_args)"
calls=$("$GLTAPE" info storm.gltape | sed -n 's/^calls: //p')
gbytes=$(stat -c %s storm.gltape)
printf "%-15s wall %7.3f s  cpu %7.3f s\n" untraced "$w_plain" "$c_plain"
printf "%-15s wall %7.3f s  cpu %7.3f s  %7s ns/call (wall)  %7s ns/call (cpu)  %6.2f bytes/call\n" \
    "gltape capture" "$w_g" "$c_g" "$(ns "$w_g" "$w_plain" "$calls")" "$(ns "$c_g" "$c_plain" "$calls")" \
    "$(awk "BEGIN{print $gbytes/$calls}")"
if [ $have_apitrace = 1 ]; then
    read -r w_a c_a <<< "$(best_storm "$APITRACE_RUNS" apitrace trace -o storm.trace "$STORM" $storm_args)"
    abytes=$(stat -c %s storm.trace)
    printf "%-15s wall %7.3f s  cpu %7.3f s  %7s ns/call (wall)  %7s ns/call (cpu)  %6.2f bytes/call\n" \
        "apitrace trace" "$w_a" "$c_a" "$(ns "$w_a" "$w_plain" "$calls")" "$(ns "$c_a" "$c_plain" "$calls")" \
        "$(awk "BEGIN{print $abytes/$calls}")"
    echo "($calls calls, counted in gltape's trace; apitrace records the same calls)"
    printf "ratio gltape/apitrace: cost %.3f (wall) %.3f (cpu), bytes %.3f\n" \
        "$(awk "BEGIN{a=$w_a-$w_plain; print (a>0 ? ($w_g-$w_plain)/a : 0)}")" \
        "$(awk "BEGIN{a=$c_a-$c_plain; print (a>0 ? ($c_g-$c_plain)/a : 0)}")" "$(awk "BEGIN{print $gbytes/$abytes}")"
fi

if [ -n "${CALL_COST:-}" ] && [ -x "$CALL_COST" ]; then
    echo "== calling-thread CPU time per call ($(basename "$CALL_COST"), best frame of each run, best of $RUNS runs) =="
    shim="$(dirname "$GLTAPE")/../capture/libgltape-capture.so"
    cc_best() {
        local b="" t
        for _ in $(seq "$RUNS"); do
            t=$("$@" 2>/dev/null | sed -n 's/^call-cost: \([0-9.]*\) .*/\1/p')
            [ -z "$t" ] && continue
            if [ -z "$b" ] || awk "BEGIN{exit !($t < $b)}"; then b=$t; fi
        done
        echo "$b"
    }
    cc_plain=$(cc_best "$CALL_COST")
    cc_gltape=$(cc_best env LD_PRELOAD="$shim" GLTAPE_OUTPUT="$work/cc.gltape" "$CALL_COST")
    cc_api=""
    [ $have_apitrace = 1 ] && cc_api=$(APITRACE_RUNS=1 RUNS=1 cc_best apitrace trace -o cc.trace "$CALL_COST")
    printf "untraced        %7.2f ns/call\n" "$cc_plain"
    printf "gltape          %7.2f ns/call  (+%.2f ns/call on the calling thread; target 30)\n" "$cc_gltape" \
        "$(awk "BEGIN{print $cc_gltape-$cc_plain}")"
    [ -n "$cc_api" ] && printf "apitrace        %7.2f ns/call  (+%.2f ns/call)\n" "$cc_api" "$(awk "BEGIN{print $cc_api-$cc_plain}")"
fi

if command -v glxgears >/dev/null; then
    echo "== glxgears (6 s per run, FPS as glxgears reports it over its first 5 s) =="
    gears_fps() { timeout -s INT 6.5 "$@" 2>/dev/null | sed -n 's/.*= \([0-9.]*\) FPS.*/\1/p' | head -1; }
    best_fps() {
        local b="" t
        for _ in $(seq "$RUNS"); do
            t=$(gears_fps "$@")
            [ -z "$t" ] && continue
            if [ -z "$b" ] || awk "BEGIN{exit !($t > $b)}"; then b=$t; fi
        done
        echo "$b"
    }
    "$GLTAPE" capture --frames 300 -o gears.gltape -- glxgears > /dev/null 2>&1
    gcalls=$("$GLTAPE" info gears.gltape | sed -n 's/^calls: //p')
    gframes=$("$GLTAPE" info gears.gltape | sed -n 's/^frames: //p')
    per_frame=$(awk "BEGIN{print $gcalls/$gframes}")
    f_plain=$(best_fps glxgears)
    f_gltape=$(best_fps env LD_PRELOAD="$(dirname "$GLTAPE")/../capture/libgltape-capture.so" GLTAPE_OUTPUT=$work/g.gltape glxgears)
    printf "calls per frame %.1f\n" "$per_frame"
    printf "untraced        %8.1f FPS\n" "$f_plain"
    ns_g=$(awk "BEGIN{print (1/$f_gltape - 1/$f_plain)*1e9/$per_frame}")
    printf "gltape          %8.1f FPS  %8.1f ns/call over untraced   %6.2f bytes/call\n" "$f_gltape" "$ns_g" \
        "$(awk "BEGIN{print $(stat -c %s gears.gltape)/$gcalls}")"
    if [ $have_apitrace = 1 ]; then
        f_api=$(best_fps apitrace trace -o gears.trace glxgears)
        ns_a=$(awk "BEGIN{print (1/$f_api - 1/$f_plain)*1e9/$per_frame}")
        # apitrace's bytes per call: its trace of the timed run, calls estimated from its FPS.
        acalls=$(awk "BEGIN{print $f_api*6.5*$per_frame}")
        printf "apitrace        %8.1f FPS  %8.1f ns/call over untraced   ~%5.2f bytes/call (calls estimated)\n" \
            "$f_api" "$ns_a" "$(awk "BEGIN{print $(stat -c %s gears.trace)/$acalls}")"
        printf "ratio gltape/apitrace: cost %.3f\n" "$(awk "BEGIN{print (($ns_a > 0) ? $ns_g/$ns_a : 0)}")"
    fi
fi
