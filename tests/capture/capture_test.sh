#!/bin/bash
# capture_test.sh CASE: one end-to-end test of `gltape capture` (tests/capture/CMakeLists.txt).
# Environment: GLTAPE (the gltape binary), PROGS (folder of prog-*), SCENES
# (folder of scene-*). Runs itself under xvfb-run; exits 77 (skip) without it
# or when the program it needs was not built.
set -u
case_name=$1
if [ -z "${GLTAPE_IN_XVFB:-}" ]; then
    command -v xvfb-run >/dev/null 2>&1 || { echo "xvfb-run not found: skipped"; exit 77; }
    GLTAPE_IN_XVFB=1 exec xvfb-run -a -s "-screen 0 1280x1024x24" "$0" "$@"
fi
work=$(mktemp -d /tmp/gltape-capture-test.XXXXXX)
trap 'cd /; rm -rf "$work"' EXIT
cd "$work"

fail() { echo "FAIL ($case_name): $*"; exit 1; }
need() { [ -x "$1" ] || { echo "$1 not built: skipped"; exit 77; }; }
field() { "$GLTAPE" info "$1" 2>/dev/null | sed -n "s/^$2: //p" | head -1; }
expect_field() {  # FILE KEY VALUE
    local got; got=$(field "$1" "$2")
    [ "$got" = "$3" ] || { "$GLTAPE" info "$1"; fail "$1: $2 is '$got', expected '$3'"; }
}
expect_size() {  # FILE WxH
    "$GLTAPE" info "$1" | grep -q "^drawable sizes:.* $2 " || { "$GLTAPE" info "$1"; fail "$1: no drawable size $2"; }
}
expect_dump() {  # FILE REGEX
    "$GLTAPE" dump --events "$1" | grep -Eq "$2" || fail "$1: dump has no line matching '$2'"
}
complete() { "$GLTAPE" info "$1" 2>/dev/null | grep -q '^format: [0-9.]*$'; }
wait_frames() {  # FILE: until the running program's trace shows a frame (30 s at most)
    local f
    for _ in $(seq 60); do
        sleep 0.5
        f=$(field "$1" frames); [ "${f:-0}" -gt 0 ] && return 0
    done
    return 1
}
capture() { "$GLTAPE" capture "$@" 2> capture.err; local rc=$?; cat capture.err >&2; return $rc; }

case $case_name in
arrays)  # client arrays, image sizes, returned names, select results
    need "$HERE/capture-test-arrays"
    capture -o t.gltape -- "$HERE/capture-test-arrays" || fail "exit status $?"
    expect_field t.gltape frames 1
    expect_dump t.gltape '^-- client array 0 \(size 3, type GL_FLOAT, stride 12, first 2\): \{?.*'
    expect_dump t.gltape '^-- client array 2 \(size 4, type GL_UNSIGNED_BYTE, stride 4, first 5\)'
    expect_dump t.gltape '^-- client array 0 \(size 3, type GL_FLOAT, stride 12, first 11\)'
    expect_dump t.gltape '^-- client array 31 \(size 10791, .*stride 20, first 0\)'
    # glGenTextures' names (bytes), the texture: (7 rows of 16 + 4 skipped + 8) * 4 = 496 bytes,
    # the select buffer: one hit record (1 name, zmin, zmax, name 7)
    expect_dump t.gltape '^-- output of parameter 1: \{1, 0, 0, 0, 2, 0, 0, 0\}'
    expect_dump t.gltape '^[0-9]+ glTexImage2D\(.*blob\(496 bytes'
    expect_dump t.gltape '^-- output of parameter 1: \{1, 0, 0, 0, .*, 7, 0, 0, 0\}'
    ;;
procaddress)  # functions outside the model: one Untraced record each, only for those called
    need "$HERE/capture-test-procaddress"
    untraced() { "$GLTAPE" dump --events "$1" | sed -n 's/^-- untraced function used: //p' | sort | tr '\n' ' '; }
    capture -o t.gltape -- "$HERE/capture-test-procaddress" > out.txt || fail "exit status $?: $(cat out.txt)"
    grep -q '^capture-test-procaddress: ok$' out.txt || fail "no ok: $(cat out.txt)"
    expect_field t.gltape frames 1
    complete t.gltape || fail "trace not finished"
    # the two it called (less any that the model has come to record as calls)
    want=""
    for f in glClearDepthf glDepthRangef; do
        "$GLTAPE" dump t.gltape | grep -Eq "^[0-9]+ $f\(" || want="$want$f "
    done
    got=$(untraced t.gltape)
    [ "$got" = "$want" ] || fail "untraced: '$got', expected '$want' (50 looked up, 2 called)"
    # through dlsym: its own functions, several arguments on the stack, varargs, 8 threads' first call
    capture -o s.gltape -- "$HERE/capture-test-procaddress" --self > self.txt || fail "--self: exit status $?: $(cat self.txt)"
    grep -q '^capture-test-procaddress: ok$' self.txt || fail "--self: no ok: $(cat self.txt)"
    got=$(untraced s.gltape)
    [ "$got" = "glGltapeTestAdd glGltapeTestMix glGltapeTestVarSum " ] || fail "--self: untraced: '$got'"
    # GLTAPE_DISABLE: the real pointers, nothing written
    GLTAPE_DISABLE=1 capture -o d.gltape -- "$HERE/capture-test-procaddress" --self > dis.txt || fail "disabled: exit status $?"
    grep -q '^capture-test-procaddress: ok$' dis.txt || fail "disabled: no ok: $(cat dis.txt)"
    ;;
scene)
    need "$SCENES/scene-gears"
    capture -o t.gltape -- "$SCENES/scene-gears" --frames 3 --size 200x150 || fail "exit status $?"
    expect_field t.gltape frames 3
    expect_size t.gltape 200x150
    expect_dump t.gltape '^[0-9]+ glBegin\(GL_'
    expect_dump t.gltape '^-- context [0-9]+ created'
    complete t.gltape || fail "trace not finished"
    ;;
scene-frames)  # --frames ends an endless run cleanly, exit status 0
    need "$SCENES/scene-primitives"
    capture --frames 4 -o t.gltape -- "$SCENES/scene-primitives" --frames 100000 --size 96x64 || fail "exit status $?"
    expect_field t.gltape frames 4
    expect_size t.gltape 96x64
    complete t.gltape || fail "trace not finished"
    ;;
glxgears)
    command -v glxgears >/dev/null || { echo "glxgears missing: skipped"; exit 77; }
    capture --frames 60 -- glxgears || fail "exit status $?"
    [ -f glxgears.gltape ] || fail "no glxgears.gltape"
    expect_field glxgears.gltape frames 60
    expect_size glxgears.gltape 300x300
    expect_dump glxgears.gltape '^[0-9]+ glCallList\('
    ;;
glfw)
    need "$PROGS/prog-glfw"
    capture -o t.gltape -- "$PROGS/prog-glfw" --frames 6 || fail "exit status $?"
    expect_field t.gltape frames 7   # glfwCreateWindow swaps once itself, then the program's 6
    expect_size t.gltape 128x96
    expect_size t.gltape 160x120
    expect_dump t.gltape '^[0-9]+ glXGetProcAddress(ARB)?\("gl'
    expect_dump t.gltape '^[0-9]+ glClear\('
    ;;
sdl)
    # SDL2 dlopens libGL and gets every GL function from SDL_GL_GetProcAddress
    need "$PROGS/prog-sdl"
    capture -o t.gltape -- "$PROGS/prog-sdl" --frames 5 || fail "exit status $?"
    expect_field t.gltape frames 5
    expect_size t.gltape 128x96
    expect_size t.gltape 160x120
    expect_dump t.gltape '^[0-9]+ glXGetProcAddress(ARB)?\("glBegin"'
    expect_dump t.gltape '^[0-9]+ glBegin\(GL_QUADS\)'
    expect_dump t.gltape '^[0-9]+ glXSwapBuffers\('
    ;;
glx)
    need "$PROGS/prog-glx"
    capture -o t.gltape -- "$PROGS/prog-glx" --frames 3 || fail "exit status $?"
    expect_field t.gltape frames 3
    expect_size t.gltape 128x96
    expect_dump t.gltape '^[0-9]+ glMultiTexCoord2fARB\('
    ;;
egl-x11)
    need "$PROGS/prog-egl-x11"
    capture -o t.gltape -- "$PROGS/prog-egl-x11" --frames 3 || fail "exit status $?"
    expect_field t.gltape frames 3
    expect_size t.gltape 128x96
    expect_dump t.gltape '^[0-9]+ eglSwapBuffers\('
    ;;
egl-surfaceless)
    need "$PROGS/prog-egl-surfaceless"
    capture -o t.gltape -- "$PROGS/prog-egl-surfaceless" --frames 3 || fail "exit status $?"
    expect_field t.gltape frames 3
    expect_size t.gltape 128x96
    expect_dump t.gltape '^[0-9]+ eglGetProcAddress\("glClear"\)'
    expect_dump t.gltape '^[0-9]+ glClear\('
    capture -o n.gltape -- "$PROGS/prog-egl-surfaceless" --frames 3 --no-pbuffer || fail "exit status $?"
    expect_field n.gltape frames 3   # single-buffered (no surface): glFinish ends frames
    ;;
threads)
    need "$PROGS/prog-threads"
    capture -o t.gltape -- "$PROGS/prog-threads" --frames 3 --threads 2 || fail "exit status $?"
    expect_field t.gltape frames 6
    expect_field t.gltape contexts 2
    [ "$(field t.gltape threads)" -ge 2 ] || fail "threads: $(field t.gltape threads)"
    expect_dump t.gltape '^-- thread [1-9]'
    capture -o e.gltape -- "$PROGS/prog-threads" --frames 2 --threads 8 || fail "exit status $?"
    expect_field e.gltape frames 16
    expect_field e.gltape contexts 8
    ;;
exec)  # the preload is inherited: each GL program after an exec writes its own trace
    need "$PROGS/prog-glx"
    capture -o t.gltape -- sh -c "\"$PROGS/prog-glx\" --frames 2 && exec \"$PROGS/prog-glx\" --frames 3" ||
        fail "exit status $?"
    expect_field t.gltape frames 2
    expect_field t.1.gltape frames 3
    ;;
sigint)  # ^C reaches the program: trace complete, gltape capture reports the signal
    need "$PROGS/prog-storm"
    # (a background job starts with SIGINT ignored: give it the default back)
    env --default-signal=INT "$GLTAPE" capture -o t.gltape -- "$PROGS/prog-storm" --frames 100000000 \
        --calls-per-frame 3000 > /dev/null 2>&1 &
    pid=$!
    wait_frames t.gltape || fail "no frames while running"
    child=$(pgrep -P $pid | head -1)
    [ -n "$child" ] || fail "no program process"
    kill -INT "$child"; wait $pid; rc=$?
    [ $rc = 130 ] || fail "gltape capture returned $rc, expected 130 (SIGINT)"
    complete t.gltape || { "$GLTAPE" info t.gltape; fail "trace not finished after SIGINT"; }
    ;;
fork)
    need "$PROGS/prog-fork"
    capture -o t.gltape -- "$PROGS/prog-fork" --frames 3 || fail "exit status $?"
    expect_field t.gltape frames 3
    expect_size t.gltape 128x96
    child=$(ls t.[0-9]*.gltape 2>/dev/null | head -1)
    [ -n "$child" ] || fail "no child trace t.PID.gltape"
    expect_field "$child" frames 3
    expect_size "$child" 160x120
    complete "$child" || fail "child trace not finished"
    capture -o e.gltape -- "$PROGS/prog-fork" --frames 2 --child-exits || fail "exit status $?"
    expect_field e.gltape frames 2
    ;;
readpixels)
    need "$PROGS/prog-readpixels"
    capture -o t.gltape -- "$PROGS/prog-readpixels" --frames 2 || fail "exit status $?"
    expect_field t.gltape frames 2
    expect_dump t.gltape '^-- output of parameter 6: blob'
    ;;
exit-with-threads)  # --frames ends a program whose other thread still runs: no teardown beside it
    need "$PROGS/prog-exit-with-threads"
    "$PROGS/prog-exit-with-threads" --frames 3 > plain.out || fail "without capture: exit status $?"
    grep -q '^prog-exit-with-threads: 3 frames$' plain.out || fail "without capture: no clean end"
    for run in 1 2 3; do
        rm -f t.gltape
        # (its teardown exits 3 or 4 if it runs while the worker thread runs)
        capture --frames 2 -o t.gltape -- "$PROGS/prog-exit-with-threads" --frames 1000000 > out.txt ||
            fail "run $run: exit status $?"
        expect_field t.gltape frames 2
        complete t.gltape || fail "run $run: trace not finished"
        "$GLTAPE" dump --events t.gltape > dump.txt || fail "run $run: trace not readable"
        [ "$(grep -c 'glXSwapBuffers(' dump.txt)" = 2 ] || fail "run $run: not 2 swaps"
        # stdio flushed before the end: both frames' lines (fully buffered to a file)
        grep -q '^prog-exit-with-threads: drawing frame 1$' out.txt || fail "run $run: stdout lost: $(cat out.txt)"
        grep -q 'drawing frame 2' out.txt && fail "run $run: ran past the second frame"
    done
    ;;
before-context)
    need "$PROGS/prog-before-context"
    capture -o t.gltape -- "$PROGS/prog-before-context" || fail "exit status $?"
    expect_field t.gltape frames 1
    ;;
snapshots)
    need "$SCENES/scene-gears"
    capture --snapshots -o t.gltape -- "$SCENES/scene-gears" --frames 2 --size 64x48 || fail "exit status $?"
    expect_field t.gltape snapshots 2
    expect_dump t.gltape '^-- snapshot 64x48 \(colour, depth'
    ;;
no-overwrite)
    need "$SCENES/scene-gears"
    for i in 1 2 3; do capture -- "$SCENES/scene-gears" --frames 1 --size 32x32 || fail "exit status $?"; done
    for f in scene-gears.gltape scene-gears.1.gltape scene-gears.2.gltape; do
        [ -f $f ] || fail "missing $f: $(ls)"
        expect_field $f frames 1
    done
    ;;
full-disk)
    need "$PROGS/prog-storm"
    mkdir full
    if mount -t tmpfs -o size=64k tmpfs full 2>/dev/null; then
        out=full/t.gltape; how="a 64 KiB tmpfs"
        trap 'cd /; umount "$work/full"; rm -rf "$work"' EXIT
        run() { "$@"; }
    else
        out=t.gltape; how="RLIMIT_FSIZE 64 KiB"
        run() { (trap '' XFSZ; ulimit -f 64; "$@"); }
    fi
    echo "output on $how"
    run "$GLTAPE" capture -o $out -- "$PROGS/prog-storm" --frames 20 --calls-per-frame 60000 > storm.out 2> storm.err
    rc=$?
    cat storm.err
    [ $rc = 0 ] || fail "the program's exit status changed: $rc"
    grep -q '^prog-storm: frames=20 ' storm.out || fail "the program did not run to its end"
    [ "$(grep -c '^gltape: cannot write' storm.err)" = 1 ] || fail "expected one 'gltape: cannot write' line"
    ;;
write-eio)  # every trace write fails with EIO after 64 KiB (a preloaded injector)
    need "$PROGS/prog-storm"
    [ -n "${FAIL_WRITE_LIB:-}" ] && [ -f "$FAIL_WRITE_LIB" ] || { echo "fault injector not built: skipped"; exit 77; }
    # a sanitizer build's gltape needs its runtime first in its own preload too
    LD_PRELOAD="${SANITIZER_RUNTIME:+$SANITIZER_RUNTIME:}$FAIL_WRITE_LIB" "$GLTAPE" capture -o t.gltape -- "$PROGS/prog-storm" --frames 20 \
        --calls-per-frame 60000 > storm.out 2> storm.err
    rc=$?
    cat storm.err
    [ $rc = 0 ] || fail "the program's exit status changed: $rc"
    grep -q '^prog-storm: frames=20 ' storm.out || fail "the program did not run to its end"
    [ "$(grep -c '^gltape: cannot write' storm.err)" = 1 ] || fail "expected one 'gltape: cannot write' line"
    grep '^gltape: cannot write' storm.err | grep -q 'Input/output error' || fail "the line does not name EIO"
    # what was written before the failure is still a readable trace prefix
    "$GLTAPE" info t.gltape > /dev/null 2> info.err
    rc=$?
    [ $rc = 0 ] || [ $rc = 3 ] || fail "gltape info on the partial trace: exit $rc"
    ;;
read-only-dir)  # the output folder is a read-only file system
    need "$PROGS/prog-storm"
    mkdir ro
    mount -t tmpfs -o ro,size=64k tmpfs ro 2>/dev/null || { echo "cannot mount a read-only tmpfs here: skipped"; exit 77; }
    trap 'cd /; umount "$work/ro"; rm -rf "$work"' EXIT
    "$GLTAPE" capture -o ro/t.gltape -- "$PROGS/prog-storm" --frames 3 --calls-per-frame 3000 > storm.out 2> storm.err
    rc=$?
    cat storm.err
    [ $rc = 0 ] || fail "the program's exit status changed: $rc"
    grep -q '^prog-storm: frames=3 ' storm.out || fail "the program did not run to its end"
    [ "$(grep -c '^gltape: ' storm.err)" = 1 ] || fail "expected one line from the shim"
    grep '^gltape: ' storm.err | grep -q 'Read-only file system' || fail "the line does not say the file system is read-only"
    grep -q '^gltape capture: no trace written' storm.err || fail "gltape capture does not say no trace was written"
    ;;
sigkill)  # a slow program (small frames): only the flush timer puts data on disk
    need "$PROGS/prog-storm"
    "$GLTAPE" capture -o t.gltape -- "$PROGS/prog-storm" --frames 100000000 --calls-per-frame 30 > /dev/null 2>&1 &
    pid=$!
    # 30-call frames take many seconds to fill a chunk: frames on disk while
    # the program runs come from the 0.5 s flush timer.
    seen=0
    for _ in $(seq 60); do
        sleep 0.5
        seen=$(field t.gltape frames); seen=${seen:-0}
        [ "$seen" -gt 0 ] && break
    done
    [ "$seen" -gt 0 ] || fail "no frame reached the file while the program ran"
    sleep 1
    child=$(pgrep -P $pid | head -1)
    [ -n "$child" ] || fail "no program process"
    kill -KILL "$child"; wait $pid
    frames=$(field t.gltape frames)
    [ -n "$frames" ] && [ "$frames" -gt "$seen" ] || { "$GLTAPE" info t.gltape; fail "killed trace: $frames frames, $seen seen a second before"; }
    "$GLTAPE" info t.gltape
    ;;
sigterm)
    need "$PROGS/prog-storm"
    "$GLTAPE" capture -o t.gltape -- "$PROGS/prog-storm" --frames 100000000 --calls-per-frame 3000 > /dev/null 2>&1 &
    pid=$!
    wait_frames t.gltape || fail "no frames while running"
    kill -TERM $pid; wait $pid; rc=$?
    [ $rc = 143 ] || fail "gltape capture returned $rc, expected 143 (SIGTERM)"
    complete t.gltape || { "$GLTAPE" info t.gltape; fail "trace not finished after SIGTERM"; }
    [ "$(field t.gltape frames)" -gt 0 ] || fail "no frames"
    ;;
*)
    echo "unknown case $case_name"; exit 2 ;;
esac
echo "PASS ($case_name)"
