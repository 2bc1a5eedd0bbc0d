// libgltape-exr.so: the depth EXR writer/reader of image_io.cpp, kept in a
// module so that only commands that write or read EXR load OpenImageIO.
#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace {

void set_error(char* out, size_t size, const std::string& msg) {
  if (out && size) std::snprintf(out, size, "%s", msg.c_str());
}

}  // namespace

// Writes one float channel "Z", rows given bottom-up, stored top row first.
extern "C" __attribute__((visibility("default"))) bool gltape_exr_write_depth(const char* path, uint32_t w, uint32_t h,
                                                                              const float* depth, char* err,
                                                                              size_t err_size) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) {
    set_error(err, err_size, std::string(path) + ": OpenImageIO cannot write EXR: " + OIIO::geterror());
    return false;
  }
  OIIO::ImageSpec spec(static_cast<int>(w), static_cast<int>(h), 1, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"Z"};
  spec.attribute("compression", "zip");
  if (!out->open(path, spec)) {
    set_error(err, err_size, std::string(path) + ": " + out->geterror());
    return false;
  }
  const float* last_row = depth + static_cast<size_t>(h ? h - 1 : 0) * w;
  bool ok = h == 0 || out->write_image(OIIO::TypeDesc::FLOAT, last_row, sizeof(float),
                                       -static_cast<OIIO::stride_t>(w * sizeof(float)));
  if (!ok) set_error(err, err_size, std::string(path) + ": " + out->geterror());
  out->close();
  return ok;
}

// Reads the first channel, rows bottom-up; depth nullptr: only the size.
extern "C" __attribute__((visibility("default"))) bool gltape_exr_read_depth(const char* path, uint32_t* w, uint32_t* h,
                                                                             float* depth, size_t count, char* err,
                                                                             size_t err_size) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    set_error(err, err_size, std::string(path) + ": " + OIIO::geterror());
    return false;
  }
  const OIIO::ImageSpec& spec = in->spec();
  *w = static_cast<uint32_t>(spec.width);
  *h = static_cast<uint32_t>(spec.height);
  if (!depth) return true;
  size_t n = static_cast<size_t>(spec.width) * spec.height;
  if (count < n) {
    set_error(err, err_size, std::string(path) + ": buffer too small");
    return false;
  }
  std::vector<float> all(n * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, all.data())) {
    set_error(err, err_size, std::string(path) + ": " + in->geterror());
    return false;
  }
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x)
      depth[static_cast<size_t>(spec.height - 1 - y) * spec.width + x] =
          all[(static_cast<size_t>(y) * spec.width + x) * spec.nchannels];
  in->close();
  return true;
}
