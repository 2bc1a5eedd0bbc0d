#!/bin/sh
# recapture.sh GLTAPE SCENE_EXE NAME GOLDEN_DIR FRAMES
# Captures the corpus program again on the system GL under Xvfb and checks
# that the new trace replays on soft to the committed golden hashes: the
# program, the capture and our pipeline are all deterministic, so it must.
set -eu
gltape=$1 exe=$2 name=$3 golden=$4 frames=$5
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
LIBGL_ALWAYS_SOFTWARE=1 LP_NUM_THREADS=1 "$gltape" capture -o "$dir/$name.gltape" -- "$exe" --frames "$frames"
"$gltape" info "$dir/$name.gltape" | grep -q "^frames: $frames$"
"$gltape" compare --a soft --b soft --golden "$golden" "$dir/$name.gltape"
