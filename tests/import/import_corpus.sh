#!/bin/sh
# import_corpus.sh GLTAPE SCENE_EXE NAME GOLDEN_DIR FRAMES NATIVE_TRACE KNOWN_DIFFERENCES
# Traces the corpus program with apitrace on the system GL (under Xvfb, as
# traces.recapture.NAME does with gltape capture), imports the .trace, and
# checks that the imported trace
#  - has FRAMES frames and replays on soft to the committed golden hashes;
#  - gets the same per-frame verdicts from `compare --a soft --b osmesa` as
#    the committed native trace NATIVE_TRACE (known differences listed).
# Exits 77 (skipped) when apitrace is not installed.
set -eu
gltape=$1 exe=$2 name=$3 golden=$4 frames=$5 native=$6 known=$7
if ! command -v apitrace >/dev/null 2>&1; then
    echo "import_corpus.sh: apitrace not found, skipping" >&2
    exit 77
fi
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# In a sanitizer build the program is instrumented and apitrace preloads its
# wrapper ahead of the ASan runtime: let ASan accept that order.
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0" \
LIBGL_ALWAYS_SOFTWARE=1 LP_NUM_THREADS=1 apitrace trace -o "$dir/$name.trace" "$exe" --frames "$frames" >"$dir/apitrace.log" 2>&1 ||
    { cat "$dir/apitrace.log" >&2; exit 1; }
"$gltape" import "$dir/$name.trace" -o "$dir/$name.gltape"
"$gltape" info "$dir/$name.gltape" | grep -q "^frames: $frames$" ||
    { echo "import_corpus.sh: the imported trace does not have $frames frames" >&2; "$gltape" info "$dir/$name.gltape" >&2; exit 1; }
"$gltape" compare --a soft --b soft --golden "$golden" "$dir/$name.gltape"
# Verdicts soft vs osmesa, frame by frame: the imported trace's must be the native one's.
verdicts() {
    "$gltape" compare --a soft --b osmesa --tolerance default --expect "$known" "$1" >"$2.log" 2>&1 || true
    sed -n 's/^  frame \([0-9]*\) \([a-z]*\).*/frame \1 \2/p; /^frames: /p' "$2.log"
}
mkdir "$dir/native"
cp "$native" "$dir/native/$name.gltape"
verdicts "$dir/native/$name.gltape" "$dir/native" >"$dir/native.verdicts"
verdicts "$dir/$name.gltape" "$dir/imported" >"$dir/imported.verdicts"
if ! diff "$dir/native.verdicts" "$dir/imported.verdicts" >&2; then
    echo "import_corpus.sh: soft-vs-osmesa verdicts of the imported trace differ from the native trace's" >&2
    cat "$dir/native.log" "$dir/imported.log" >&2
    exit 1
fi
test -s "$dir/native.verdicts" || { echo "import_corpus.sh: no verdicts in compare's output" >&2; cat "$dir/native.log" >&2; exit 1; }
cat "$dir/imported.verdicts"
