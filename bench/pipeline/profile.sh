#!/bin/sh
# bench/pipeline/profile.sh BUILD_DIR [TRACE...]: where the soft backend's
# replay time goes, per trace, by pipeline stage (perf samples of $LOOPS
# replays, every thread). Stages, by the sampled function:
#   vertex     transform, lighting, texgen, vertex arrays, primitive assembly
#   setup      clipping, window transform, triangle setup, job filling
#   raster     span loops (fast path), edge walking, lines, points
#   fragment   the general path's per-fragment operations, fog, blending
#   texture    texture sampling and environment; the textured span loops
#              (interpolation, sampling, environment and fragment operations)
#   framebuf   clears, glAccum, pixel reads and copies
#   queue      worker hand-over and waiting (idle workers spin here)
#   replay     trace reading and decoding, gltape's dispatch
#   kernel     system time: page faults, scheduling, futexes
#   startup    the dynamic loader, option parsing (before the timed replay)
#   other      libc (memset, malloc), everything else
# Needs perf (linux-perf).
set -u
BUILD=${1:?usage: profile.sh BUILD_DIR [TRACE...]}
shift
LOOPS=${LOOPS:-20}
GLTAPE=$BUILD/cli/gltape
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
[ $# -gt 0 ] || set -- "$ROOT"/traces/*.gltape
command -v perf >/dev/null || { echo "profile.sh: perf not installed"; exit 1; }
W=$(mktemp -d /tmp/profile-pipeline-XXXXXX)
trap 'rm -rf "$W"' EXIT
printf '%-18s %7s %7s %7s %8s %7s %8s %7s %7s %7s %7s %7s\n' trace vertex setup raster fragment texture framebuf queue replay kernel startup other
for t in "$@"; do
  cat > "$W/loop.sh" <<LOOP
#!/bin/sh
i=0
while [ \$i -lt $LOOPS ]; do "$GLTAPE" replay "$t" --backend soft --benchmark >/dev/null 2>&1; i=\$((i + 1)); done
LOOP
  chmod +x "$W/loop.sh"
  perf record -q -o "$W/perf.data" "$W/loop.sh" >/dev/null 2>&1
  perf report -i "$W/perf.data" --comm gltape,softgl-raster --no-children --sort dso,symbol -F overhead,dso,sym \
    --stdio 2>/dev/null | grep '%' | awk -v name="$(basename "$t" .gltape)" '
    {
      p = $1; sub(/%/, "", p); dso = $2; sym = "";
      for (i = 4; i <= NF; ++i) sym = sym " " $i;
      c = "other";
      if (dso ~ /kernel/) c = "kernel";
      else if (dso ~ /ld-linux/ || sym ~ /_dl_|CLI::/) c = "startup";
      else if (sym ~ /wait_while_equal|RasterQueue|queue_job|queue_submit|queue_flush|raster_flush|_M_run|run_part|run_band|sched_yield|futex/) c = "queue";
      else if (sym ~ /sample|texel|wrap_|texture_function|apply_texturing|texture_lod|combine|fetch_texel|log2f|effective_texture|choose_textures|textured_rows|textured_span8/) c = "texture";
      else if (sym ~ /process_fragment|blend|fog|alpha_test|stencil_op|compare_func|logic_op|interpolate_triangle_extras/) c = "fragment";
      else if (sym ~ /span_avx2|rows_avx512|fast_rows|rasterize_general_rows|rasterize_line|rasterize_point|draw_point|draw_line|row_span|bitmap/) c = "raster";
      else if (sym ~ /run_clear|fill32|accum|clear|read_pixels|copy_pixels|draw_pixels|pack_|unpack_/) c = "framebuf";
      else if (sym ~ /setup_triangle|rasterize_triangle|clip|to_window|draw_polygon|draw_quad|rasterize_fast|fill_general_job|triangle_depth_slope|polygon_offset/) c = "setup";
      else if (sym ~ /process_vertex|light|texgen|mat_|normalize|emit_vertex|prim_vertex|prim_begin|prim_end|array_element|element_|cached_elements|fetch|readable|api_|glVertex|glNormal|glColor|glTexCoord|glBegin|glEnd|call_list|execute_list|update_derived|apply_color_material|current_context|Vertex|pow/) c = "vertex";
      else if (sym ~ /gltape::|TraceReader|Replayer|ZSTD|zstd|crc32|decode|dispatch/ || dso ~ /zstd/) c = "replay";
      tot[c] += p; all += p;
    }
    END {
      if (all == 0) { print name ": no samples"; exit }
      printf "%-18s", name;
      n = split("vertex setup raster fragment texture framebuf queue replay kernel startup other", k, " ");
      for (i = 1; i <= n; ++i) printf " %6.1f%s", 100 * tot[k[i]] / all, (k[i] == "fragment" || k[i] == "framebuf") ? "  " : "";
      printf "\n";
    }'
done
