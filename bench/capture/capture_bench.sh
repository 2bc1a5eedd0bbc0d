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

storm_seconds() {  # prints the program's own wall time of its frame loop
    "$@" 2>/dev/null | sed -n 's/.*seconds=\([0-9.]*\).*/\1/p'
}
best() {  # best of RUNS: command...
    local b="" t
    for _ in $(seq "$RUNS"); do
        t=$("$@")
        [ -z "$t" ] && continue
        if [ -z "$b" ] || awk "BEGIN{exit !($t < $b)}"; then b=$t; fi
    done
    echo "$b"
}
storm_args="--frames 30 --calls-per-frame 200000"

echo "== prog-storm $storm_args =="
t_plain=$(best storm_seconds "$STORM" $storm_args)
t_gltape=$(best storm_seconds "$GLTAPE" capture -o storm.gltape -- "$STORM" $storm_args)
calls=$("$GLTAPE" info storm.gltape | sed -n 's/^calls: //p')
gbytes=$(stat -c %s storm.gltape)
printf "untraced        %8.3f s\n" "$t_plain"
printf "gltape capture  %8.3f s   %8.1f ns/call over untraced   %6.2f bytes/call (%d calls, %d bytes)\n" \
    "$t_gltape" "$(awk "BEGIN{print ($t_gltape-$t_plain)*1e9/$calls}")" "$(awk "BEGIN{print $gbytes/$calls}")" "$calls" "$gbytes"
if [ $have_apitrace = 1 ]; then
    t_api=$(best storm_seconds apitrace trace -o storm.trace "$STORM" $storm_args)
    abytes=$(stat -c %s storm.trace)
    ns_g=$(awk "BEGIN{print ($t_gltape-$t_plain)*1e9/$calls}")
    ns_a=$(awk "BEGIN{print ($t_api-$t_plain)*1e9/$calls}")
    printf "apitrace trace  %8.3f s   %8.1f ns/call over untraced   %6.2f bytes/call (%d bytes; calls counted by gltape)\n" \
        "$t_api" "$ns_a" "$(awk "BEGIN{print $abytes/$calls}")" "$abytes"
    printf "ratio gltape/apitrace: cost %.3f, size %.3f\n" \
        "$(awk "BEGIN{print ($ns_a > 0) ? $ns_g/$ns_a : 0}")" "$(awk "BEGIN{print $gbytes/$abytes}")"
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
        printf "ratio gltape/apitrace: cost %.3f\n" "$(awk "BEGIN{print ($ns_a > 0) ? $ns_g/$ns_a : 0}")"
    fi
fi
