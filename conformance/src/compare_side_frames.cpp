// A comparison side that reads stored frames (compare_side_frames.h): one
// frame at a time from the file, in constant memory, checked against the
// trace it is compared on (the trace's CRC-32C and size saved with it).
#include "compare_side_frames.h"

#include "gltape/frames_file.h"

namespace gltape::conformance {

namespace {

constexpr char kPrefix[] = "frames:";

class FramesSide : public CompareSide {
 public:
  explicit FramesSide(const SideOptions& options) : options_(options), path_(options.spec.substr(sizeof kPrefix - 1)) {}

  bool open(const std::string& trace_path, std::string* err) override {
    if (path_.empty()) {
      *err = "side " + options_.label + ": frames: wants a file (frames:FILE)";
      return false;
    }
    if (!reader_.open(path_, err)) return false;
    // The frames must have been saved from this very trace.
    frames::Fields identity;
    if (!frames::trace_identity(trace_path, {}, &identity, err)) return false;
    std::string crc, size;
    for (const auto& [k, v] : identity) {
      if (k == "trace.crc32c") crc = v;
      if (k == "trace.size") size = v;
    }
    const std::string saved_crc = reader_.field("trace.crc32c"), saved_size = reader_.field("trace.size");
    if (!saved_crc.empty() && (saved_crc != crc || saved_size != size)) {
      *err = path_ + ": saved from " + reader_.field("trace.file") + " (" + saved_size + " bytes, CRC-32C " +
             saved_crc + "), not from " + trace_path + " (" + size + " bytes, CRC-32C " + crc + ")";
      return false;
    }
    return true;
  }

  bool next_frame() override {
    if (!reader_.next(&frame_)) {
      if (!reader_.ok()) error_ = reader_.error();
      return false;
    }
    have_frame_ = true;
    return true;
  }

  bool can_bisect() const override { return false; }
  bool to_call(uint64_t) override { return false; }
  uint64_t frame_count() const override { return have_frame_ ? frame_.frame + 1 : 0; }
  uint64_t last_call() const override { return have_frame_ ? frame_.last_call : kNoCall; }
  std::string last_call_text() const override { return ""; }

  bool read(FrameView* out, std::string* err) override {
    if (!have_frame_) {
      *err = path_ + ": no frame read yet";
      return false;
    }
    *out = FrameView{frame_.width, frame_.height, frame_.color.empty() ? nullptr : frame_.color.data(),
                     frame_.depth.empty() ? nullptr : frame_.depth.data(),
                     frame_.stencil.empty() ? nullptr : frame_.stencil.data()};
    return true;
  }

  bool query_state(StateValues*) override { return false; }
  std::string error() const override { return error_; }
  std::vector<std::string> unfaithful() const override { return {}; }

  std::string description() const override {
    std::string d = "stored frames " + path_;
    const std::string backend = reader_.field("backend"), renderer = reader_.field("renderer");
    if (!backend.empty()) d += " from " + backend;
    if (!renderer.empty() && renderer != backend) d += " (" + renderer + ")";
    return d;
  }

  const SideDeath& death() const override { return death_; }

 private:
  SideOptions options_;
  std::string path_;
  frames::FramesReader reader_;
  frames::StoredFrame frame_;
  bool have_frame_ = false;
  std::string error_;
  SideDeath death_;
};

}  // namespace

bool is_frames_spec(const std::string& spec) { return spec.rfind(kPrefix, 0) == 0; }

std::unique_ptr<CompareSide> make_frames_side(const SideOptions& options) {
  return std::make_unique<FramesSide>(options);
}

}  // namespace gltape::conformance
