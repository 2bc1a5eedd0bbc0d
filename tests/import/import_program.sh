#!/bin/sh
# import_program.sh GLTAPE API PROGRAM [ARGS...]
# Runs one of tests/programs' programs twice on the system GL (under Xvfb):
# traced by apitrace (`apitrace trace --api API`, API gl or egl) and
# captured by `gltape capture`. Imports the apitrace trace and checks that
# the imported trace
#  - imports with nothing reported as not imported;
#  - has the captured trace's frame count and the same context records
#    (their framebuffer configs: `gltape dump --events`);
#  - replays on soft and on osmesa (where available) to the captured trace's
#    frames: the same hashes of every frame's colour, depth and stencil.
# Exits 77 (skipped) when apitrace is not installed.
set -eu
gltape=$1 api=$2
shift 2
if ! command -v apitrace >/dev/null 2>&1; then
    echo "import_program.sh: apitrace not found, skipping" >&2
    exit 77
fi
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() {
    echo "import_program.sh: $*" >&2
    exit 1
}
export LIBGL_ALWAYS_SOFTWARE=1 LP_NUM_THREADS=1
# In a sanitizer build the program is instrumented and apitrace preloads its
# wrapper ahead of the ASan runtime: let ASan accept that order.
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0" \
apitrace trace --api "$api" -o "$dir/t.trace" "$@" >"$dir/apitrace.log" 2>&1 ||
    { cat "$dir/apitrace.log" >&2; fail "apitrace trace failed"; }
"$gltape" capture -o "$dir/captured.gltape" -- "$@" >"$dir/capture.log" 2>&1 ||
    { cat "$dir/capture.log" >&2; fail "gltape capture failed"; }
"$gltape" import "$dir/t.trace" -o "$dir/imported.gltape" 2>"$dir/import.log" ||
    { cat "$dir/import.log" >&2; fail "gltape import failed"; }
cat "$dir/import.log"
if grep -q "not imported" "$dir/import.log"; then
    fail "the import left things out"
fi
frames() { "$gltape" info "$1" | sed -n 's/^frames: //p'; }
captured_frames=$(frames "$dir/captured.gltape")
imported_frames=$(frames "$dir/imported.gltape")
if [ -z "$captured_frames" ] || [ "$captured_frames" = 0 ]; then
    fail "the captured trace has no frames"
fi
[ "$captured_frames" = "$imported_frames" ] ||
    fail "the imported trace has $imported_frames frames, the captured one $captured_frames"
# "-- context HANDLE created (share S, rgba 8880 depth 24 ...)": the config (handles differ from run to run)
contexts() { "$gltape" dump --events "$1" | sed -n 's/^-- context [0-9]* created (share [0-9]*, \(.*\))$/\1/p'; }
contexts "$dir/captured.gltape" >"$dir/captured.contexts"
contexts "$dir/imported.gltape" >"$dir/imported.contexts"
test -s "$dir/captured.contexts" || fail "no context record in the captured trace's dump"
cat "$dir/imported.contexts"
diff "$dir/captured.contexts" "$dir/imported.contexts" >&2 ||
    fail "the imported trace's context records differ from the captured trace's (< captured, > imported)"
# Each frame's colour, depth and stencil hashes on a backend (compare
# --golden's .hashes file, written by --update-golden), of trace $1 into $2.
hashes() {
    mkdir -p "$2/trace" "$2/golden"
    cp "$1" "$2/trace/t.gltape"
    "$gltape" compare --a "$backend" --b soft --golden "$2/golden" --update-golden "$2/trace/t.gltape" >"$2/log" 2>&1 ||
        { cat "$2/log" >&2; fail "$1 does not replay on $backend"; }
    grep '^frame ' "$2/golden/t.hashes" >"$2.hashes" || fail "no frame hashes of $1 on $backend"
}
compared=0
for backend in soft osmesa; do
    if "$gltape" replay --list-backends 2>/dev/null | grep -q "^$backend: not available"; then
        echo "backend $backend not available here: not compared"
        continue
    fi
    hashes "$dir/captured.gltape" "$dir/captured.$backend"
    hashes "$dir/imported.gltape" "$dir/imported.$backend"
    diff "$dir/captured.$backend.hashes" "$dir/imported.$backend.hashes" >&2 ||
        fail "frames on $backend differ between the captured (<) and the imported (>) trace"
    echo "$backend: the same $(wc -l <"$dir/imported.$backend.hashes") frames (colour, depth, stencil):"
    cat "$dir/imported.$backend.hashes"
    compared=$((compared + 1))
done
[ $compared -gt 0 ] || fail "no backend to compare on"
