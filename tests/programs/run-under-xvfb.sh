#!/bin/sh
# run-under-xvfb.sh PROGRAM [ARGS...]
# Runs PROGRAM on a private Xvfb server (xvfb-run -a) and returns its exit
# status. Returns 77 (the ctest SKIP_RETURN_CODE of the "programs" tests)
# when xvfb-run is not installed.
if ! command -v xvfb-run >/dev/null 2>&1; then
    echo "run-under-xvfb.sh: xvfb-run not found, skipping" >&2
    exit 77
fi
exec xvfb-run -a -s "-screen 0 1280x1024x24" "$@"
