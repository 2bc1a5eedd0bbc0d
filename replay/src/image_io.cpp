#include "gltape/image_io.h"

#include <png.h>

#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>

namespace gltape::replay {

namespace {

bool write_png(const std::string& path, uint32_t w, uint32_t h, int color_type, int channels, const uint8_t* data,
               std::string* err) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    if (err) *err = path + ": cannot create";
    return false;
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    if (err) *err = path + ": libpng failed to write";
    return false;
  }
  png_init_io(png, f);
  png_set_compression_level(png, 3);
  png_set_IHDR(png, info, w, h, 8, color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  size_t stride = static_cast<size_t>(w) * channels;
  for (uint32_t y = 0; y < h; ++y) png_write_row(png, const_cast<png_bytep>(data + (h - 1 - y) * stride));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(f) != 0) {
    if (err) *err = path + ": write failed";
    return false;
  }
  return true;
}

}  // namespace

bool write_png_rgba8(const std::string& path, uint32_t w, uint32_t h, const uint8_t* rgba, std::string* err) {
  return write_png(path, w, h, PNG_COLOR_TYPE_RGBA, 4, rgba, err);
}

bool write_png_gray8(const std::string& path, uint32_t w, uint32_t h, const uint8_t* gray, std::string* err) {
  return write_png(path, w, h, PNG_COLOR_TYPE_GRAY, 1, gray, err);
}

bool read_png(const std::string& path, uint32_t* w, uint32_t* h, int* channels, std::vector<uint8_t>* px,
              std::string* err) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) {
    if (err) *err = path + ": " + img.message;
    return false;
  }
  bool gray = (img.format & PNG_FORMAT_FLAG_COLOR) == 0 && (img.format & PNG_FORMAT_FLAG_ALPHA) == 0;
  img.format = gray ? PNG_FORMAT_GRAY : PNG_FORMAT_RGBA;
  *channels = gray ? 1 : 4;
  *w = img.width;
  *h = img.height;
  px->assign(PNG_IMAGE_SIZE(img), 0);
  // Negative row stride: libpng stores the top row last, giving bottom-up rows.
  if (!png_image_finish_read(&img, nullptr, px->data(), -static_cast<png_int_32>(PNG_IMAGE_ROW_STRIDE(img)), nullptr)) {
    if (err) *err = path + ": " + img.message;
    png_image_free(&img);
    return false;
  }
  return true;
}

// OpenImageIO drags in some 250 shared libraries (over 100 MB resident at
// start-up): it lives in a module (exr_module.cpp) loaded on first use.
namespace {

struct ExrModule {
  bool (*write)(const char*, uint32_t, uint32_t, const float*, char*, size_t) = nullptr;
  bool (*read)(const char*, uint32_t*, uint32_t*, float*, size_t, char*, size_t) = nullptr;
  std::string error;
};

const ExrModule& exr_module() {
  static ExrModule m = [] {
    ExrModule x;
    const char* env = std::getenv("GLTAPE_EXR_MODULE");
    std::string path = env && *env ? env : GLTAPE_EXR_MODULE_PATH;
    void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      x.error = std::string("cannot load the EXR module (OpenImageIO): ") + dlerror();
      return x;
    }
    x.write = reinterpret_cast<decltype(x.write)>(dlsym(h, "gltape_exr_write_depth"));
    x.read = reinterpret_cast<decltype(x.read)>(dlsym(h, "gltape_exr_read_depth"));
    if (!x.write || !x.read) x.error = path + ": not the gltape EXR module";
    return x;
  }();
  return m;
}

}  // namespace

bool write_exr_depth(const std::string& path, uint32_t w, uint32_t h, const float* depth, std::string* err) {
  const ExrModule& m = exr_module();
  if (!m.write) {
    if (err) *err = path + ": " + m.error;
    return false;
  }
  char msg[512] = "";
  if (!m.write(path.c_str(), w, h, depth, msg, sizeof msg)) {
    if (err) *err = msg;
    return false;
  }
  return true;
}

bool read_exr_depth(const std::string& path, uint32_t* w, uint32_t* h, std::vector<float>* depth, std::string* err) {
  const ExrModule& m = exr_module();
  if (!m.read) {
    if (err) *err = path + ": " + m.error;
    return false;
  }
  char msg[512] = "";
  // First call for the size, second for the values.
  if (!m.read(path.c_str(), w, h, nullptr, 0, msg, sizeof msg)) {
    if (err) *err = msg;
    return false;
  }
  depth->assign(static_cast<size_t>(*w) * *h, 0.0f);
  if (!m.read(path.c_str(), w, h, depth->data(), depth->size(), msg, sizeof msg)) {
    if (err) *err = msg;
    return false;
  }
  return true;
}

}  // namespace gltape::replay
