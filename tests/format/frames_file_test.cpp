// Stored frames files (format/FRAMES.md): round trip of every plane under
// every filter, the index, and damaged files (truncated, corrupt) read up to
// the damage with a one-line error naming the frame and the byte offset.
#include "gltape/frames_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <random>

#include "format_test_util.h"

using namespace gltape;

namespace {

struct Frame {
  uint32_t w = 0, h = 0;
  std::vector<uint8_t> color, stencil;
  std::vector<float> depth;
};

// A frame with smooth gradients, a moving square and noise: every filter has
// something to win on somewhere.
Frame make_frame(uint32_t w, uint32_t h, int t, bool depth = true, bool stencil = true) {
  Frame f;
  f.w = w;
  f.h = h;
  std::mt19937 rng(static_cast<uint32_t>(t));
  f.color.resize(size_t(w) * h * 4);
  if (depth) f.depth.resize(size_t(w) * h);
  if (stencil) f.stencil.resize(size_t(w) * h);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      size_t i = size_t(y) * w + x;
      bool square = x >= uint32_t(t) * 3 && x < uint32_t(t) * 3 + 10 && y >= 10 && y < 20;
      f.color[i * 4 + 0] = static_cast<uint8_t>(x * 255 / w);
      f.color[i * 4 + 1] = static_cast<uint8_t>(square ? 255 : y * 255 / h);
      f.color[i * 4 + 2] = static_cast<uint8_t>(x % 7 == 0 ? rng() : 80);
      f.color[i * 4 + 3] = 255;
      if (depth) f.depth[i] = square ? 0.25f : 0.5f + 0.001f * x + 0.0003f * y;
      if (stencil) f.stencil[i] = square ? 1 : 0;
    }
  return f;
}

frames::FrameData data_of(const Frame& f, uint64_t number, uint64_t call) {
  frames::FrameData d;
  d.frame = number;
  d.last_call = call;
  d.width = f.w;
  d.height = f.h;
  d.color = f.color.empty() ? nullptr : f.color.data();
  d.depth = f.depth.empty() ? nullptr : f.depth.data();
  d.stencil = f.stencil.empty() ? nullptr : f.stencil.data();
  return d;
}

std::vector<uint8_t> slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void spit(const std::string& path, const std::vector<uint8_t>& bytes, size_t n) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(n));
}

// 40 frames (more than a keyframe interval), a size change at frame 20 and a
// frame without depth and stencil at 30.
std::vector<Frame> write_sample(const std::string& path, std::vector<uint64_t>* offsets = nullptr) {
  std::vector<Frame> frames;
  for (int t = 0; t < 40; ++t) {
    uint32_t w = t >= 20 ? 48 : 64;
    frames.push_back(make_frame(w, 40, t % 10, t != 30, t != 30));
  }
  frames::FramesWriter w;
  std::string err;
  EXPECT_TRUE(w.open(path, {{"backend", "soft"}, {"renderer", "softgl\nline two"}, {"trace.file", "x.gltape"}}, &err))
      << err;
  for (size_t i = 0; i < frames.size(); ++i) {
    if (offsets) offsets->push_back(w.bytes_written());
    EXPECT_TRUE(w.write(data_of(frames[i], i, 100 + i * 10), &err)) << err;
  }
  EXPECT_TRUE(w.finish(&err)) << err;
  return frames;
}

void expect_same(const Frame& want, const frames::StoredFrame& got, size_t i) {
  EXPECT_EQ(got.width, want.w) << i;
  EXPECT_EQ(got.height, want.h) << i;
  EXPECT_EQ(got.color, want.color) << i;
  EXPECT_EQ(got.stencil, want.stencil) << i;
  ASSERT_EQ(got.depth.size(), want.depth.size()) << i;
  for (size_t k = 0; k < want.depth.size(); ++k)
    ASSERT_EQ(std::memcmp(&got.depth[k], &want.depth[k], 4), 0) << "frame " << i << " depth " << k;
}

TEST(FramesFile, RoundTripEveryPlaneAndField) {
  std::string path = test::temp_path("roundtrip.frames");
  std::vector<Frame> want = write_sample(path);
  frames::FramesReader r;
  std::string err;
  ASSERT_TRUE(r.open(path, &err)) << err;
  EXPECT_EQ(r.field("backend"), "soft");
  EXPECT_EQ(r.field("renderer"), "softgl\nline two");
  EXPECT_EQ(r.field("missing"), "");
  frames::StoredFrame f;
  size_t i = 0;
  while (r.next(&f)) {
    ASSERT_LT(i, want.size());
    EXPECT_EQ(f.frame, i);
    EXPECT_EQ(f.last_call, 100 + i * 10);
    expect_same(want[i], f, i);
    ++i;
  }
  EXPECT_TRUE(r.ok()) << r.error();
  EXPECT_TRUE(r.complete());
  EXPECT_EQ(i, want.size());
  std::vector<frames::IndexEntry> index;
  ASSERT_TRUE(r.read_index(&index, &err)) << err;
  ASSERT_EQ(index.size(), want.size());
  EXPECT_EQ(index[20].width, 48u);
  EXPECT_EQ(index[30].planes, frames::kPlaneColor);
  // A frame coded against its predecessor is never more than a keyframe interval from one that is not.
  size_t run = 0;
  bool temporal = false, other_filter = false;
  for (const auto& e : index) {
    run = e.filter == frames::Filter::Temporal ? run + 1 : 0;
    EXPECT_LT(run, frames::kKeyframeInterval);
    temporal |= e.filter == frames::Filter::Temporal;
    other_filter |= e.filter != frames::Filter::Temporal;
  }
  EXPECT_TRUE(temporal);
  EXPECT_TRUE(other_filter);
  // Compressed well below the raw planes.
  EXPECT_LT(slurp(path).size(), want.size() * 64 * 40 * 9 / 2);
}

TEST(FramesFile, TruncatedFileGivesTheFramesBeforeTheCut) {
  std::string path = test::temp_path("full.frames");
  std::vector<uint64_t> offsets;
  std::vector<Frame> want = write_sample(path, &offsets);
  std::vector<uint8_t> bytes = slurp(path);
  std::string cut = test::temp_path("cut.frames");
  // Cut in the middle of frame 25's record.
  size_t at = (offsets[25] + offsets[26]) / 2;
  spit(cut, bytes, at);
  frames::FramesReader r;
  std::string err;
  ASSERT_TRUE(r.open(cut, &err)) << err;
  frames::StoredFrame f;
  size_t i = 0;
  while (r.next(&f)) expect_same(want[i], f, i), ++i;
  EXPECT_EQ(i, 25u);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error().find('\n'), std::string::npos);
  EXPECT_NE(r.error().find("frame 25 at byte offset " + std::to_string(offsets[25])), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("truncated"), std::string::npos) << r.error();
  std::vector<frames::IndexEntry> index;
  EXPECT_FALSE(r.read_index(&index, &err));
  EXPECT_NE(err.find("no trailer"), std::string::npos) << err;

  // Cut exactly between two records: the frames before, and the file said to be unfinished, not damaged.
  spit(cut, bytes, offsets[10]);
  frames::FramesReader r2;
  ASSERT_TRUE(r2.open(cut, &err)) << err;
  i = 0;
  while (r2.next(&f)) ++i;
  EXPECT_EQ(i, 10u);
  EXPECT_TRUE(r2.ok()) << r2.error();
  EXPECT_FALSE(r2.complete());

  // Cut inside a record's header.
  spit(cut, bytes, offsets[3] + 20);
  frames::FramesReader r3;
  ASSERT_TRUE(r3.open(cut, &err)) << err;
  i = 0;
  while (r3.next(&f)) ++i;
  EXPECT_EQ(i, 3u);
  EXPECT_NE(r3.error().find("frame 3 at byte offset " + std::to_string(offsets[3]) + ": truncated"), std::string::npos)
      << r3.error();
}

TEST(FramesFile, CorruptPayloadAndHeaderAreNamed) {
  std::string path = test::temp_path("good.frames");
  std::vector<uint64_t> offsets;
  write_sample(path, &offsets);
  std::vector<uint8_t> bytes = slurp(path);
  std::string bad = test::temp_path("bad.frames");
  // A flipped byte in frame 7's payload.
  std::vector<uint8_t> b = bytes;
  b[offsets[7] + frames::kFrameRecordHeaderSize + 5] ^= 0x40;
  spit(bad, b, b.size());
  frames::FramesReader r;
  std::string err;
  ASSERT_TRUE(r.open(bad, &err)) << err;
  frames::StoredFrame f;
  size_t i = 0;
  while (r.next(&f)) ++i;
  EXPECT_EQ(i, 7u);
  EXPECT_EQ(r.error(),
            bad + ": frame 7 at byte offset " + std::to_string(offsets[7]) + ": payload checksum mismatch (corrupt)");
  // A flipped byte in frame 12's header.
  b = bytes;
  b[offsets[12] + 17] ^= 1;
  spit(bad, b, b.size());
  frames::FramesReader r2;
  ASSERT_TRUE(r2.open(bad, &err)) << err;
  i = 0;
  while (r2.next(&f)) ++i;
  EXPECT_EQ(i, 12u);
  EXPECT_NE(r2.error().find("frame 12 at byte offset " + std::to_string(offsets[12]) + ": frame header checksum"),
            std::string::npos)
      << r2.error();
  // Not a frames file at all; a flipped header byte.
  spit(bad, std::vector<uint8_t>(100, 'x'), 100);
  frames::FramesReader r3;
  EXPECT_FALSE(r3.open(bad, &err));
  EXPECT_NE(err.find("not a gltape frames file"), std::string::npos) << err;
  b = bytes;
  b[20] ^= 1;
  spit(bad, b, b.size());
  frames::FramesReader r4;
  EXPECT_FALSE(r4.open(bad, &err));
  EXPECT_NE(err.find("header at byte offset 0: checksum mismatch"), std::string::npos) << err;
}

TEST(FramesFile, ExactFloatBitsAndIdenticalFramesCompressToAlmostNothing) {
  std::string path = test::temp_path("same.frames");
  Frame f = make_frame(256, 256, 1);
  f.depth[5] = std::nextafter(0.5f, 1.0f);
  f.depth[6] = -0.0f;
  frames::FramesWriter w;
  std::string err;
  ASSERT_TRUE(w.open(path, {}, &err)) << err;
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(w.write(data_of(f, i, i), &err)) << err;
  uint64_t after_first = 0;
  ASSERT_TRUE(w.finish(&err)) << err;
  frames::FramesReader r;
  ASSERT_TRUE(r.open(path, &err)) << err;
  frames::StoredFrame got;
  std::vector<uint64_t> sizes;
  while (r.next(&got)) {
    expect_same(f, got, got.frame);
    sizes.push_back(got.stored_size);
  }
  ASSERT_EQ(sizes.size(), 5u);
  after_first = sizes[1];
  EXPECT_LT(after_first, 200u);  // a repeated frame: a delta of zeros
}

}  // namespace
