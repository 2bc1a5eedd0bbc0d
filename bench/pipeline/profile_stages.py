#!/usr/bin/env python3
"""bench/pipeline/profile_stages.py BUILD_DIR TRACE... : where the soft
backend's replay time goes, per trace, by what the pipeline does (perf
samples of every thread, `gltape replay TRACE --backend soft --benchmark
--frames 0-$FRAMES`). Unlike profile.sh (by function), it splits the
textured span loop, whose sampling, environment and blending are inlined,
by the source line of each sample (perf annotate -l), so the columns are:

  sampling  texel fetches and filters (sample_*, wrap_*, the inlined taps)
  lod       the level of detail (texture_lod, lod_2d, log2f)
  interp    barycentrics, depth, colour and coordinate interpolation, spans
  combine   texture environments (table 3.22, GL_COMBINE), clamps
  fog       the fog stage
  blend     blending and the colour write
  tests     alpha, stencil and depth tests
  setup     clipping, triangle setup, job filling, fragment state
  vertex    transform, lighting, primitive assembly, vertex arrays
  clears    glClear
  uploads   glTexImage/glTexSubImage unpacking and storage
  queue     worker hand-over and waiting
  replay    trace decoding and gltape's dispatch
  kernel    system time
  other     the rest (libc, display lists, ...)

Prints a Markdown table, percentages of all samples. Needs perf.
FRAMES=N (default 14) sets the frames replayed; SPAN_SOURCE=FILE names the
textured_span.h the binary was built from (another commit's, for a
before/after comparison).
"""
import os
import re
import subprocess
import sys
import tempfile

CATS = ["sampling", "lod", "interp", "combine", "fog", "blend", "tests", "setup", "vertex", "clears", "uploads",
        "queue", "replay", "kernel", "other"]
ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
# the textured span loop's source as the binary was built from it
SPAN_SOURCE = os.environ.get("SPAN_SOURCE", os.path.join(ROOT, "pipeline/src/raster/textured_span.h"))


def symbol_stage(sym):
    rules = [
        ("lod", r"log2f|texture_lod"),
        ("sampling", r"sample|\bfetch\b|wrap_"),
        ("combine", r"texture_function|texture_combine|apply_texturing"),
        ("fog", r"fog"),
        ("blend", r"blend"),
        ("tests", r"alpha_test|stencil|compare_func"),
        ("uploads", r"unpack_pixels|quantize|store_texel|color_transfer|tex_image|tex_sub_image|generate_mipmap|"
                    r"read_word|scalbn|round"),
        ("clears", r"run_clear|fill32|clear"),
        ("queue", r"wait_while_equal|RasterQueue|queue_|raster_flush|run_split|run_band|_M_run|sched_yield|futex"),
        ("setup", r"setup_triangle|draw_polygon|clip|to_window|rasterize_fast|rasterize_triangle|fill_general_job|"
                  r"window_position|make_fragment_state|effective_texture|choose_textures"),
        ("vertex", r"process_vertex|light|texgen|prim_|api_|emit_vertex|element|array|current_context|Vertex|"
                   r"glVertex|glNormal|glColor|glTexCoord"),
        ("interp", r"span_avx2|fast_rows|rows_avx512|interpolate|general_rows"),
        ("replay", r"gltape::|Replayer|TraceReader|ZSTD|zstd|decode|dispatch"),
    ]
    for stage, pattern in rules:
        if re.search(pattern, sym):
            return stage
    return "other"


def line_stage(path, line, span_lines):
    f = os.path.basename(path)
    if f.startswith("texture_sample"):
        return "sampling"
    if f.startswith("texture_env") or f.startswith("vecmath"):
        return "combine"
    if f.startswith("fog"):
        return "fog"
    if f.startswith("fragment_ops"):
        return "blend"
    if not f.startswith("textured_span") or line > len(span_lines):
        return "interp"
    fn = ""
    for k in range(line - 1, -1, -1):  # the function the line is in
        m = re.match(r".*inline \w[\w:<>]* (\w+)\(", span_lines[k])
        if m:
            fn = m.group(1)
            break
    text = span_lines[line - 1]
    if fn in ("add_weighted_texel", "sample_2d_level", "sample_2d_mipmapped", "sample_2d"):
        return "sampling"
    if fn == "lod_2d":
        return "lod"
    if fn in ("pixel_terms4", "setup_tex_tri", "for_each_span", "to_floats"):
        return "interp"
    for stage, pattern in (("blend", r"blend|float_to_u8"), ("fog", r"fog"), ("combine", r"env|combine|clamp01"),
                           ("sampling", r"sample"), ("lod", r"lod"),
                           ("tests", r"stencil|depth|alpha_test|compare_func|drow")):
        if re.search(pattern, text):
            return stage
    return "interp"


def profile(gltape, trace, frames, work):
    data = os.path.join(work, "perf.data")
    subprocess.run(["perf", "record", "-q", "-o", data, gltape, "replay", trace, "--backend", "soft", "--benchmark",
                    "--frames", "0-%d" % frames], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    report = subprocess.run(["perf", "report", "-i", data, "--no-children", "--sort", "dso,symbol", "--stdio"],
                            capture_output=True, text=True).stdout
    span_lines = open(SPAN_SOURCE).read().split("\n")
    tot = dict.fromkeys(CATS, 0.0)
    for row in report.split("\n"):
        m = re.match(r"\s+([0-9.]+)%\s+(\S+)\s+\[(.)\]\s+(.*\S)", row)
        if not m:
            continue
        pct, kind, sym = float(m.group(1)), m.group(3), re.sub(r"(\s+-)+\s*$", "", m.group(4))
        if kind == "k":
            tot["kernel"] += pct
            continue
        if "textured_rows" not in sym and "textured_span8" not in sym:
            tot[symbol_stage(sym)] += pct
            continue
        ann = subprocess.run(["perf", "annotate", "-i", data, "--stdio", "-l", sym], capture_output=True,
                             text=True).stdout
        lines = {}
        for a in ann.split("\n"):
            m = re.match(r"\s+([0-9.]+)\s+([\w./-]+):(\d+)\s*$", a)
            if m:
                key = (m.group(2), int(m.group(3)))
                lines[key] = lines.get(key, 0.0) + float(m.group(1))
        total = sum(lines.values())
        if total == 0:
            tot["interp"] += pct
            continue
        for (path, line), v in lines.items():
            tot[line_stage(path, line, span_lines)] += pct * v / total
    return tot


def main():
    if len(sys.argv) < 3:
        sys.exit("usage: profile_stages.py BUILD_DIR TRACE...")
    gltape = os.path.join(sys.argv[1], "cli", "gltape")
    frames = int(os.environ.get("FRAMES", "14"))
    print("| trace | " + " | ".join(CATS) + " |")
    print("|---" * (len(CATS) + 1) + "|")
    with tempfile.TemporaryDirectory(prefix="profile-stages-") as work:
        for trace in sys.argv[2:]:
            tot = profile(gltape, trace, frames, work)
            all_samples = sum(tot.values()) or 1.0
            name = os.path.splitext(os.path.basename(trace))[0]
            print("| %s | %s |" % (name, " | ".join("%.0f" % (100 * tot[c] / all_samples) for c in CATS)))


if __name__ == "__main__":
    main()
