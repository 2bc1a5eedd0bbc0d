#include "image_compare.h"

#include <png.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

template <typename Match>
CompareResult compare_generic(int w, int h, Match match) {
  CompareResult r;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (match(x, y, x, y)) continue;
      ++r.raw_mismatches;
      // a's pixel against b's neighbours, and b's pixel against a's neighbours
      bool ok_ab = false, ok_ba = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          if (match(x, y, nx, ny)) ok_ab = true;
          if (match(nx, ny, x, y)) ok_ba = true;
        }
      if (!(ok_ab && ok_ba)) {
        ++r.mismatches;
        if (r.failures.size() < 12) r.failures.push_back({x, y});
      }
    }
  return r;
}

}  // namespace

CompareResult compare_color(const Image& a, const Image& b) {
  return compare_generic(a.w, a.h, [&](int ax, int ay, int bx, int by) {
    const uint8_t* p = &a.rgba[(size_t(ay) * a.w + ax) * 4];
    const uint8_t* q = &b.rgba[(size_t(by) * b.w + bx) * 4];
    for (int k = 0; k < 4; ++k)
      if (std::abs(int(p[k]) - int(q[k])) > kColorTolerance) return false;
    return true;
  });
}

CompareResult compare_depth(const Image& a, const Image& b) {
  return compare_generic(a.w, a.h, [&](int ax, int ay, int bx, int by) {
    float p = a.depth[size_t(ay) * a.w + ax], q = b.depth[size_t(by) * b.w + bx];
    return std::abs(p - q) <= kDepthTolerance;
  });
}

CompareResult compare_stencil(const Image& a, const Image& b) {
  return compare_generic(a.w, a.h, [&](int ax, int ay, int bx, int by) {
    return a.stencil[size_t(ay) * a.w + ax] == b.stencil[size_t(by) * b.w + bx];
  });
}

bool write_png(const std::string& path, const Image& img) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    std::fclose(f);
    return false;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, img.w, img.h, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = img.h - 1; y >= 0; --y) png_write_row(png, &img.rgba[size_t(y) * img.w * 4]);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
  return true;
}

bool read_png(const std::string& path, Image* img) {
  png_image pi;
  std::memset(&pi, 0, sizeof pi);
  pi.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&pi, path.c_str())) return false;
  pi.format = PNG_FORMAT_RGBA;
  img->w = int(pi.width);
  img->h = int(pi.height);
  img->rgba.resize(PNG_IMAGE_SIZE(pi));
  // negative row stride: the file's first row (top) goes to the last row
  if (!png_image_finish_read(&pi, nullptr, img->rgba.data(), -int(pi.width) * 4, nullptr)) return false;
  return true;
}

std::string check_golden(const std::string& name, const Image& img) {
  std::string path = std::string(SOFTGL_GOLDEN_DIR) + "/" + name + ".png";
  const char* upd = std::getenv("SOFTGL_UPDATE_GOLDEN");
  if (upd && std::strcmp(upd, "1") == 0) {
    if (!write_png(path, img)) return "cannot write " + path;
    return "";
  }
  Image g;
  if (!read_png(path, &g)) return "missing golden " + path + " (run with SOFTGL_UPDATE_GOLDEN=1)";
  if (g.w != img.w || g.h != img.h) return "golden size differs";
  size_t diff = 0;
  for (size_t i = 0; i < g.rgba.size(); i += 4)
    if (std::memcmp(&g.rgba[i], &img.rgba[i], 4) != 0) ++diff;
  if (diff) {
    write_png(std::string(SOFTGL_ACTUAL_DIR) + "/" + name + ".actual.png", img);
    return std::to_string(diff) + " pixels differ from golden " + path;
  }
  return "";
}

std::string failing_pixels(const Image& ours, const Image& theirs, const CompareResult& r) {
  std::string out;
  for (auto [x, y] : r.failures) {
    const uint8_t* a = pixel(ours, x, y);
    const uint8_t* b = pixel(theirs, x, y);
    char line[96];
    std::snprintf(line, sizeof line, "(%d,%d) soft %d,%d,%d,%d mesa %d,%d,%d,%d\n", x, y, a[0], a[1], a[2], a[3], b[0],
                  b[1], b[2], b[3]);
    out += line;
  }
  return out;
}
