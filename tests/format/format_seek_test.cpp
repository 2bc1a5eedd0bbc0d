// TraceReader::seek: a record read again from its position
// (last_record_position) reads as it did the first time, and so do the
// records after it, through chunk boundaries, threads, frame ends, blobs
// met again and a blob written in parts.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "format_test_util.h"

using namespace gltape;

namespace {

// What identifies a record as read: its kind, numbers and bytes.
std::string digest(const trace::Record& r) {
  std::string s = std::to_string(int(r.type));
  if (r.type == trace::RecordType::Thread) s += " thread " + std::to_string(r.thread);
  if (r.type == trace::RecordType::FrameEnd)
    s += " frame " + std::to_string(r.frame) + " " + std::to_string(r.width) + "x" + std::to_string(r.height);
  if (r.type == trace::RecordType::Call) {
    s += " " + std::to_string(r.call.number) + " " + r.call.fn->name + " thread " + std::to_string(r.call.thread);
    for (uint32_t i = 0; i < r.call.nargs; ++i) {
      const trace::Value& v = r.call.args[i];
      s += "|" + std::to_string(int(v.tag)) + ":";
      if ((v.tag == trace::Value::Tag::Data || v.tag == trace::Value::Tag::String) && v.data)
        s.append(reinterpret_cast<const char*>(v.data), v.size);
      else if (v.tag == trace::Value::Tag::Scalar || v.tag == trace::Value::Tag::Address) s += std::to_string(v.u);
    }
  }
  return s;
}

void buffer_data(trace::TraceWriter& w, const std::vector<uint8_t>& d) {
  w.begin_call(api::function(api::Fn::glBufferData));
  w.arg_uint(0x8892);
  w.arg_sint(static_cast<int64_t>(d.size()));
  w.arg_blob(d.data(), d.size());
  w.arg_uint(0x88e4);
  w.end_call();
}

}  // namespace

TEST(Seek, RecordsReadAgainFromTheirPositionsReadAsBefore) {
  std::string path = test::temp_path("seek");
  trace::TraceWriter w;
  trace::Header h;
  h.set("program", "seek");
  trace::WriterOptions o;
  o.background = false;
  o.chunk_bytes = 4096;  // many chunks
  o.max_chunk_raw = 64u << 10;
  o.blob_part_bytes = 4096;
  std::string err;
  ASSERT_TRUE(w.open(path, h, o, &err)) << err;
  test::write_random_stream(w, 7, 600);
  std::vector<uint8_t> big(200000);  // over the chunk limit: written in parts
  for (size_t i = 0; i < big.size(); ++i) big[i] = uint8_t(i * 7 + i / 251);
  buffer_data(w, big);
  test::write_random_stream(w, 8, 600);
  buffer_data(w, big);  // the same blob again
  test::write_random_stream(w, 9, 300);
  ASSERT_TRUE(w.close(&err)) << err;

  trace::ReaderOptions ro;
  ro.max_chunk_bytes = 64u << 10;
  trace::TraceReader r;
  ASSERT_TRUE(r.open(path, ro)) << r.error();
  std::vector<std::string> records;
  std::vector<std::pair<size_t, trace::TraceReader::Position>> positions;
  trace::Record rec;
  while (r.next(rec)) {
    trace::TraceReader::Position p;
    if (r.last_record_position(&p)) positions.emplace_back(records.size(), p);
    records.push_back(digest(rec));
  }
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_GT(records.size(), 1500u);
  EXPECT_GE(positions.size(), records.size() - 2) << "every record but those ending a blob in parts";
  // backwards, then forwards again: each seek reads the next records as the first pass did
  std::vector<size_t> order;
  for (size_t k = positions.size(); k-- > 0;)
    if (k % 5 == 0) order.push_back(k);
  for (size_t k = 0; k < positions.size(); k += 17) order.push_back(k);
  for (size_t k : order) {
    const auto& [index, p] = positions[k];
    ASSERT_TRUE(r.seek(p)) << r.error();
    for (size_t j = index; j < std::min(records.size(), index + 12); ++j) {
      ASSERT_TRUE(r.next(rec)) << "record " << j << " after a seek to " << index << ": " << r.error();
      ASSERT_EQ(digest(rec), records[j]) << "record " << j << " after a seek to " << index;
    }
  }
  // to the end after the last seek
  ASSERT_TRUE(r.seek(positions[0].second));
  size_t n = 0;
  while (r.next(rec)) ++n;
  EXPECT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(n, records.size() - positions[0].first);
  std::remove(path.c_str());
}
