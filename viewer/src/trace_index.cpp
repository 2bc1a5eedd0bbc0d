#include "trace_index.h"

#include <algorithm>
#include <cctype>

#include "gltape/call_format.h"
#include "gltape/trace_reader.h"

namespace gltape::viewer {

bool TraceIndex::build(const std::string& path, const std::function<void(double)>& progress, std::string* err) {
  trace::TraceReader reader;
  if (!reader.open(path)) {
    *err = reader.error();
    return false;
  }
  header_ = reader.header().fields;
  offsets_.assign(1, 0);
  trace::Record rec;
  bool in_begin = false;
  FrameSpan frame;
  uint64_t records = 0;
  while (reader.next(rec)) {
    if (rec.type == trace::RecordType::Call) {
      const trace::Call& c = rec.call;
      text_ += trace::format_call(c);
      offsets_.push_back(text_.size());
      uint32_t id = c.fn ? c.fn->local_id : 0;
      if (c.fn && id >= function_names_.size()) function_names_.resize(id + 1);
      if (c.fn && function_names_[id].empty()) function_names_[id] = c.fn->name;
      function_.push_back(id);
      static const std::string kUnknown;
      const std::string& name = c.fn ? c.fn->name : kUnknown;
      if (name == "glBegin") in_begin = true;
      if (name == "glEnd") in_begin = false;
      inside_.push_back(in_begin ? 1 : 0);
    } else if (rec.type == trace::RecordType::FrameEnd) {
      frame.end_call = call_count();
      frame.width = rec.width;
      frame.height = rec.height;
      frames_.push_back(frame);
      frame = FrameSpan{};
      frame.first_call = call_count();
    } else if (rec.type == trace::RecordType::MakeCurrent) {
      frame.width = rec.width;
      frame.height = rec.height;
    }
    if (progress && (++records & 0x3fff) == 0 && reader.file_size())
      progress(double(rec.offset) / double(reader.file_size()));
  }
  if (call_count() > frame.first_call) {
    frame.end_call = call_count();
    frame.ended = false;
    frames_.push_back(frame);
  }
  if (!reader.ok()) *err = reader.error();
  if (progress) progress(1.0);
  return true;
}

std::string TraceIndex::call_text(uint64_t call) const {
  return text_.substr(offsets_[call], offsets_[call + 1] - offsets_[call]);
}

uint64_t TraceIndex::ended_frame_count() const {
  return static_cast<uint64_t>(
      std::count_if(frames_.begin(), frames_.end(), [](const FrameSpan& f) { return f.ended; }));
}

size_t TraceIndex::frame_of(uint64_t call) const {
  auto it = std::upper_bound(frames_.begin(), frames_.end(), call,
                             [](uint64_t c, const FrameSpan& f) { return c < f.end_call; });
  return static_cast<size_t>(it - frames_.begin());
}

std::vector<uint64_t> TraceIndex::find(size_t frame, const std::string& needle) const {
  auto lower = [](std::string s) {
    for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return s;
  };
  std::string n = lower(needle);
  std::vector<bool> matches(function_names_.size());
  for (size_t i = 0; i < function_names_.size(); ++i)
    matches[i] = lower(function_names_[i]).find(n) != std::string::npos;
  std::vector<uint64_t> out;
  const FrameSpan& f = frames_[frame];
  for (uint64_t c = f.first_call; c < f.end_call; ++c)
    if (function_[c] < matches.size() && matches[function_[c]]) out.push_back(c);
  return out;
}

}  // namespace gltape::viewer
