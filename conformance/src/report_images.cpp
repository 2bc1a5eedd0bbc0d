// PNG output (libpng) and the pictures of the report.
#include "gltape/conformance/report_images.h"

#include <png.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace gltape::conformance {

bool make_dirs(const std::string& path, std::string* error) {
  std::string cur;
  size_t i = 0;
  while (i <= path.size()) {
    size_t slash = path.find('/', i);
    if (slash == std::string::npos) slash = path.size();
    cur = path.substr(0, slash);
    if (!cur.empty() && ::mkdir(cur.c_str(), 0755) != 0 && errno != EEXIST) {
      *error = "cannot create " + cur + ": " + std::strerror(errno);
      return false;
    }
    i = slash + 1;
  }
  struct stat st;
  if (::stat(path.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    *error = path + " is not a folder";
    return false;
  }
  return true;
}

// libpng reports errors by longjmp: keep C++ objects out of this function.
static bool write_png_rows(std::FILE* f, uint32_t w, uint32_t h, png_bytep* rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, f);
  png_set_compression_level(png, 3);
  png_set_IHDR(png, info, w, h, 8, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

bool write_png(const std::string& path, const Rgba& image, std::string* error) {
  if (image.width == 0 || image.height == 0 || image.pixels.size() < size_t(image.width) * image.height * 4) {
    *error = path + ": empty image";
    return false;
  }
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    *error = "cannot write " + path + ": " + std::strerror(errno);
    return false;
  }
  std::vector<png_bytep> rows(image.height);
  for (uint32_t y = 0; y < image.height; ++y)  // top row first: GL's last row
    rows[y] = const_cast<png_bytep>(&image.pixels[size_t(image.height - 1 - y) * image.width * 4]);
  bool ok = write_png_rows(f, image.width, image.height, rows.data());
  if (std::fclose(f) != 0 || !ok) {
    *error = "cannot write " + path + (ok ? std::string(": ") + std::strerror(errno) : ": libpng failed");
    return false;
  }
  return true;
}

bool read_png(const std::string& path, Rgba* image, std::string* error) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) {
    *error = path + ": " + img.message;
    return false;
  }
  img.format = PNG_FORMAT_RGBA;
  image->width = img.width;
  image->height = img.height;
  image->pixels.assign(PNG_IMAGE_SIZE(img), 0);
  // Negative stride: libpng stores the top row last, giving GL's bottom-up order.
  if (!png_image_finish_read(&img, nullptr, image->pixels.data(), -static_cast<png_int_32>(img.width * 4), nullptr)) {
    *error = path + ": " + img.message;
    png_image_free(&img);
    return false;
  }
  return true;
}

Rgba thumbnail(const Rgba& image, uint32_t max_side) {
  uint32_t w = image.width, h = image.height;
  if (w <= max_side && h <= max_side) return image;
  double scale = static_cast<double>(max_side) / std::max(w, h);
  Rgba t;
  t.width = std::max<uint32_t>(1, static_cast<uint32_t>(std::lround(w * scale)));
  t.height = std::max<uint32_t>(1, static_cast<uint32_t>(std::lround(h * scale)));
  t.pixels.resize(size_t(t.width) * t.height * 4);
  for (uint32_t ty = 0; ty < t.height; ++ty) {
    uint32_t y0 = static_cast<uint32_t>(uint64_t(ty) * h / t.height);
    uint32_t y1 = std::max(y0 + 1, static_cast<uint32_t>(uint64_t(ty + 1) * h / t.height));
    for (uint32_t tx = 0; tx < t.width; ++tx) {
      uint32_t x0 = static_cast<uint32_t>(uint64_t(tx) * w / t.width);
      uint32_t x1 = std::max(x0 + 1, static_cast<uint32_t>(uint64_t(tx + 1) * w / t.width));
      uint32_t sum[4] = {0, 0, 0, 0}, n = 0;
      for (uint32_t y = y0; y < y1 && y < h; ++y)
        for (uint32_t x = x0; x < x1 && x < w; ++x, ++n)
          for (int c = 0; c < 4; ++c) sum[c] += image.pixels[(size_t(y) * w + x) * 4 + c];
      for (int c = 0; c < 4; ++c)
        t.pixels[(size_t(ty) * t.width + tx) * 4 + c] = static_cast<uint8_t>(n ? (sum[c] + n / 2) / n : 0);
    }
  }
  return t;
}

static Rgba blank(uint32_t w, uint32_t h) {
  Rgba r;
  r.width = w;
  r.height = h;
  r.pixels.assign(size_t(w) * h * 4, 0);
  for (size_t i = 0; i < size_t(w) * h; ++i) r.pixels[i * 4 + 3] = 255;
  return r;
}

Rgba color_image(const FrameView& f) {
  Rgba r = blank(f.width, f.height);
  if (!f.color) return r;
  // Opaque: a trace's alpha is often 0, which a browser would show as nothing.
  for (size_t i = 0; i < size_t(f.width) * f.height; ++i) {
    std::memcpy(&r.pixels[i * 4], &f.color[i * 4], 3);
  }
  return r;
}

Rgba depth_image(const FrameView& f, float lo, float hi) {
  Rgba r = blank(f.width, f.height);
  if (!f.depth) return r;
  float range = hi - lo;
  for (size_t i = 0; i < size_t(f.width) * f.height; ++i) {
    float z = f.depth[i];
    float t = range > 0 ? (z - lo) / range : (z < 1.0f ? 0.0f : 1.0f);
    t = std::isfinite(t) ? std::clamp(t, 0.0f, 1.0f) : 1.0f;
    uint8_t g = static_cast<uint8_t>(std::lround((1.0f - t) * 255.0f));
    r.pixels[i * 4 + 0] = r.pixels[i * 4 + 1] = r.pixels[i * 4 + 2] = g;
  }
  return r;
}

static void stencil_colour(uint8_t v, uint8_t* out) {
  if (v == 0) {
    out[0] = out[1] = out[2] = 0;
    return;
  }
  // Hues spread by the golden ratio so neighbouring values look different.
  double h = std::fmod(v * 0.6180339887, 1.0) * 6.0;
  int sector = static_cast<int>(h);
  double frac = h - sector;
  double c[3];
  double q = 1 - frac, t = frac;
  switch (sector) {
    case 0:
      c[0] = 1;
      c[1] = t;
      c[2] = 0;
      break;
    case 1:
      c[0] = q;
      c[1] = 1;
      c[2] = 0;
      break;
    case 2:
      c[0] = 0;
      c[1] = 1;
      c[2] = t;
      break;
    case 3:
      c[0] = 0;
      c[1] = q;
      c[2] = 1;
      break;
    case 4:
      c[0] = t;
      c[1] = 0;
      c[2] = 1;
      break;
    default:
      c[0] = 1;
      c[1] = 0;
      c[2] = q;
      break;
  }
  for (int i = 0; i < 3; ++i) out[i] = static_cast<uint8_t>(std::lround(55 + 200 * c[i]));
}

Rgba stencil_image(const FrameView& f) {
  Rgba r = blank(f.width, f.height);
  if (!f.stencil) return r;
  for (size_t i = 0; i < size_t(f.width) * f.height; ++i) stencil_colour(f.stencil[i], &r.pixels[i * 4]);
  return r;
}

Rgba difference_image(const FrameView& a, const FrameView& b, const FrameCompare& cmp, BufferKind kind) {
  const uint32_t w = a.width, h = a.height;
  Rgba r = blank(w, h);
  const BufferCompare& bc = cmp.buffers[static_cast<int>(kind)];
  if (!bc.compared || bc.classes.size() != size_t(w) * h) return r;
  float lo = 1, hi = 0;
  if (kind == BufferKind::Depth)
    for (size_t i = 0; i < size_t(w) * h; ++i)
      if (a.depth[i] < 1.0f) {
        lo = std::min(lo, a.depth[i]);
        hi = std::max(hi, a.depth[i]);
      }
  const double max_diff = bc.max_diff > 0 ? bc.max_diff : 1;
  for (size_t i = 0; i < size_t(w) * h; ++i) {
    uint8_t* p = &r.pixels[i * 4];
    double d = 0;
    uint8_t grey = 0;
    switch (kind) {
      case BufferKind::Color: {
        const uint8_t* ca = &a.color[i * 4];
        const uint8_t* cb = &b.color[i * 4];
        for (int c = 0; c < 4; ++c) d = std::max(d, std::fabs(double(ca[c]) - double(cb[c])));
        grey = static_cast<uint8_t>((ca[0] * 77 + ca[1] * 150 + ca[2] * 29) >> 8);
        break;
      }
      case BufferKind::Depth: {
        d = std::fabs(double(a.depth[i]) - double(b.depth[i]));
        float t = hi > lo ? (a.depth[i] - lo) / (hi - lo) : (a.depth[i] < 1.0f ? 0.0f : 1.0f);
        grey = static_cast<uint8_t>(std::lround((1.0f - std::clamp(t, 0.0f, 1.0f)) * 255.0f));
        break;
      }
      case BufferKind::Stencil:
        d = std::fabs(double(a.stencil[i]) - double(b.stencil[i]));
        grey = a.stencil[i] ? 160 : 0;
        break;
    }
    switch (bc.classes[i]) {
      case kPixelOk: p[0] = p[1] = p[2] = static_cast<uint8_t>(grey / 4); break;
      case kPixelDeviating:
        p[0] = 0;
        p[1] = 110;
        p[2] = 255;
        break;
      default: {
        double t = std::isfinite(d) ? std::clamp(d / max_diff, 0.0, 1.0) : 1.0;
        p[0] = 255;
        p[1] = static_cast<uint8_t>(std::lround(230 * (1.0 - t)));
        p[2] = 0;
      }
    }
  }
  return r;
}

bool write_frame_images(const std::string& report_dir, const std::string& subdir, const FrameView& a,
                        const FrameView& b, const FrameCompare& cmp, bool details, FrameResult* out,
                        std::string* error) {
  if (!make_dirs(report_dir + "/" + subdir, error)) return false;
  char stem[64];
  std::snprintf(stem, sizeof stem, "frame-%06llu-", static_cast<unsigned long long>(out->frame));
  auto put = [&](const std::string& role, const Rgba& img) {
    std::string rel = subdir + "/" + stem + role + ".png";
    if (!write_png(report_dir + "/" + rel, img, error)) return false;
    out->images[role] = rel;
    return true;
  };
  Rgba ca = color_image(a), cb = color_image(b);
  if (a.color && (!put("a", ca) || !put("thumb_a", thumbnail(ca, 160)))) return false;
  if (b.color && (!put("b", cb) || !put("thumb_b", thumbnail(cb, 160)))) return false;
  if (!details || cmp.size_differs) return true;
  if (cmp.color().compared && !put("diff", difference_image(a, b, cmp, BufferKind::Color))) return false;
  if (cmp.depth().compared) {
    // One range for both so equal depths look equal; the clear value 1.0 is left out of it.
    float lo = 1, hi = 0;
    for (const FrameView* f : {&a, &b})
      for (size_t i = 0; i < size_t(f->width) * f->height; ++i)
        if (f->depth[i] < 1.0f) {
          lo = std::min(lo, f->depth[i]);
          hi = std::max(hi, f->depth[i]);
        }
    if (hi < lo) lo = hi = 0;
    if (!put("depth_a", depth_image(a, lo, hi)) || !put("depth_b", depth_image(b, lo, hi)) ||
        !put("depth_diff", difference_image(a, b, cmp, BufferKind::Depth)))
      return false;
  }
  if (cmp.stencil().compared) {
    if (!put("stencil_a", stencil_image(a)) || !put("stencil_b", stencil_image(b)) ||
        !put("stencil_diff", difference_image(a, b, cmp, BufferKind::Stencil)))
      return false;
  }
  return true;
}

}  // namespace gltape::conformance
