#!/usr/bin/env bash
# Captures every corpus program into OUTDIR/<scene>.gltape on the system GL
# (Mesa llvmpipe under Xvfb). Regenerates the committed traces with:
#   traces/capture-all.sh traces            (from the repository root, after a build)
# Usage: traces/capture-all.sh OUTDIR [BUILD_DIR]
# Needs an X server: runs itself under xvfb-run when DISPLAY is unset.
set -euo pipefail
out=${1:?usage: capture-all.sh OUTDIR [BUILD_DIR]}
build=${2:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
gltape=$build/cli/gltape
[ -x "$gltape" ] || { echo "capture-all: $gltape not built" >&2; exit 2; }
if [ -z "${DISPLAY:-}" ]; then
  command -v xvfb-run >/dev/null || { echo "capture-all: no DISPLAY and no xvfb-run" >&2; exit 4; }
  exec xvfb-run -a -s "-screen 0 1280x1024x24" "$0" "$@"
fi
mkdir -p "$out"
# Mesa llvmpipe, deterministic: one rasterizer thread.
export LIBGL_ALWAYS_SOFTWARE=1 LP_NUM_THREADS=${LP_NUM_THREADS:-1}
status=0
for exe in "$build"/traces/scene-*; do
  [ -x "$exe" ] || continue
  name=${exe##*/scene-}
  rm -f "$out/$name.gltape"
  if "$gltape" capture -o "$out/$name.gltape" -- "$exe" --frames "${GLTAPE_CORPUS_FRAMES:-3}" >"$out/$name.log" 2>&1; then
    rm -f "$out/$name.log"
    echo "captured $name"
  else
    echo "capture-all: $name failed (see $out/$name.log)" >&2
    status=1
  fi
done
exit $status
