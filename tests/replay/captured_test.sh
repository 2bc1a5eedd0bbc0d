#!/bin/sh
# Replays a trace captured from tests/programs/prog-readpixels (Mesa llvmpipe
# under Xvfb, with --snapshots) on BACKEND and checks the frame count and
# that --verify passes (the same implementation recorded it; soft, our own
# pipeline, is held to the frame count and a verify run that finishes only).
#   captured_test.sh GLTAPE PROG_READPIXELS BACKEND
# Exit 77 (skipped) without xvfb-run or when the capture cannot run.
set -u
GLTAPE=$1 PROG=$2 BACKEND=$3
command -v xvfb-run >/dev/null || { echo "xvfb-run missing: skipped"; exit 77; }
W=$(mktemp -d /tmp/replay-captured-XXXXXX)
trap 'rm -rf "$W"' EXIT
if ! xvfb-run -a -s "-screen 0 640x480x24" "$GLTAPE" capture -o "$W/rp.gltape" --snapshots -- "$PROG" --frames 3 \
    >"$W/capture.out" 2>&1; then
  cat "$W/capture.out"; echo "capture failed: skipped"; exit 77
fi
run() {
  if [ "$BACKEND" = window ]; then
    xvfb-run -a -s "-screen 0 640x480x24" "$GLTAPE" replay "$W/rp.gltape" --backend window "$@"
  else
    "$GLTAPE" replay "$W/rp.gltape" --backend "$BACKEND" "$@"
  fi
}
out=$(run --benchmark 2>&1); rc=$?
echo "$out"
if [ $rc -eq 2 ] && echo "$out" | grep -q "backend"; then echo "backend $BACKEND not available: skipped"; exit 77; fi
echo "$out" | tail -1 | grep -q "^replayed 3 frames, " || { echo "FAIL: expected 3 frames"; exit 1; }
out=$(run --verify 2>&1); rc=$?
echo "$out"
last=$(echo "$out" | grep -E "^readbacks: " | tail -1)
echo "$last" | grep -Eq "^readbacks: [0-9]+ verified, [0-9]+ differed$" || { echo "FAIL: last line"; exit 1; }
n=$(echo "$last" | sed 's/readbacks: \([0-9]*\) .*/\1/')
# 3 frames x (rgba + depth + sub-rectangle) glReadPixels + 3 snapshots x (colour + depth).
[ "$n" -ge 9 ] || { echo "FAIL: only $n readbacks verified"; exit 1; }
if [ "$BACKEND" != soft ]; then
  [ $rc -eq 0 ] || { echo "FAIL: --verify on $BACKEND (llvmpipe, as recorded) exit $rc"; exit 1; }
  echo "$last" | grep -q ", 0 differed$" || { echo "FAIL: differences"; exit 1; }
fi
echo PASS
