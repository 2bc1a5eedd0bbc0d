#include "gltape/image_io.h"

#include <png.h>

#include <OpenImageIO/imageio.h>
#include <cstdio>
#include <memory>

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

bool write_exr_depth(const std::string& path, uint32_t w, uint32_t h, const float* depth, std::string* err) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) {
    if (err) *err = path + ": OpenImageIO cannot write EXR: " + OIIO::geterror();
    return false;
  }
  OIIO::ImageSpec spec(static_cast<int>(w), static_cast<int>(h), 1, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"Z"};
  spec.attribute("compression", "zip");
  if (!out->open(path, spec)) {
    if (err) *err = path + ": " + out->geterror();
    return false;
  }
  // Bottom-up rows: start at the last row and step backwards.
  const float* last_row = depth + static_cast<size_t>(h - 1) * w;
  bool ok = h == 0 || out->write_image(OIIO::TypeDesc::FLOAT, last_row, sizeof(float),
                                       -static_cast<OIIO::stride_t>(w * sizeof(float)));
  if (!ok && err) *err = path + ": " + out->geterror();
  out->close();
  return ok;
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
  if (!png_image_finish_read(&img, nullptr, px->data(), -static_cast<png_int_32>(PNG_IMAGE_ROW_STRIDE(img)),
                             nullptr)) {
    if (err) *err = path + ": " + img.message;
    png_image_free(&img);
    return false;
  }
  return true;
}

bool read_exr_depth(const std::string& path, uint32_t* w, uint32_t* h, std::vector<float>* depth, std::string* err) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    if (err) *err = path + ": " + OIIO::geterror();
    return false;
  }
  const OIIO::ImageSpec& spec = in->spec();
  *w = static_cast<uint32_t>(spec.width);
  *h = static_cast<uint32_t>(spec.height);
  std::vector<float> all(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data())) {
    if (err) *err = path + ": " + in->geterror();
    return false;
  }
  depth->assign(static_cast<size_t>(spec.width) * spec.height, 0.0f);
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x)
      (*depth)[static_cast<size_t>(spec.height - 1 - y) * spec.width + x] =
          all[(static_cast<size_t>(y) * spec.width + x) * spec.nchannels];
  in->close();
  return true;
}

}  // namespace gltape::replay
