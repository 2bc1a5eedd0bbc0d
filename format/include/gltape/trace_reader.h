// Streaming trace reader (format/SPEC.md).
//
//   gltape::trace::TraceReader r;
//   if (!r.open("in.gltape")) { fprintf(stderr, "%s\n", r.error().c_str()); ... }
//   gltape::trace::Record rec;
//   while (r.next(rec)) {
//     if (rec.type == gltape::trace::RecordType::Call) use(rec.call);
//   }
//   if (!r.ok()) fprintf(stderr, "%s\n", r.error().c_str());   // damage: where it stopped
//
// Memory stays bounded whatever the trace length: one decompressed chunk (and
// the one before it), the function table, and a blob cache with a byte budget
// (evicted blobs are re-read from their chunks when named again). A blob
// larger than the budget is held outside it while the record that names it
// is the current one; the last such blob is kept until another replaces it.
#pragma once

#include <cstdint>
#include <cstdio>
#include <deque>
#include <list>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "gltape/api_model.h"
#include "gltape/trace_format.h"
#include "gltape/trace_writer.h"

namespace gltape::trace {

struct ParamDef {
  api::Kind kind;
  api::Kind elem;
  std::string name;
  std::string group;
};

// A function as the trace describes it, bound to this build's model if known.
struct TraceFunction {
  uint32_t local_id = 0;  // its trace-local id (index in functions())
  std::string name;
  api::Api api = api::Api::GL;
  api::Kind ret = api::Kind::Void;
  std::vector<ParamDef> params;
  const api::Function* model = nullptr;  // nullptr: this build does not know it
  // Decoding fast path: all parameters and the return value are scalars, so a
  // call needs at most max_bytes bytes and no bounds check per value.
  bool scalar_only = false;
  size_t max_bytes = 0;
};

struct Value {
  enum class Tag : uint8_t { Scalar, Null, Data, Address, String };
  Tag tag = Tag::Scalar;
  api::Kind kind = api::Kind::Void;
  union {
    uint64_t u;
    int64_t i;
    double d;  // F64, and F32 widened
  };
  float f = 0;                    // F32 as stored
  const uint8_t* data = nullptr;  // Data / String: valid until the next next()
  size_t size = 0;
  uint64_t blob = 0;  // blob id when Data came from a blob, else 0
  Value() : u(0) {}
};

struct Call {
  uint64_t number = 0;  // 0-based call number in the trace
  uint32_t thread = 0;
  const TraceFunction* fn = nullptr;
  uint32_t nargs = 0;
  Value args[kMaxParams];
  Value ret;
};

enum class RecordType : uint8_t {
  Call,
  Thread,
  FrameEnd,
  Context,
  ContextDestroy,
  MakeCurrent,
  Snapshot,
  Untraced,
  Output,
  ClientArray,
  Note
};

struct Record {
  RecordType type = RecordType::Call;
  uint64_t offset = 0;             // file offset of the chunk holding the record
  uint64_t bytes = 0;              // encoded bytes of the record, with the blobs and definitions it brought
  Call call;                       // Call
  uint64_t ctx = 0;                // FrameEnd, Context, ContextDestroy, MakeCurrent
  uint64_t share = 0;              // Context
  uint64_t drawable = 0;           // MakeCurrent
  uint32_t width = 0, height = 0;  // FrameEnd, MakeCurrent, Snapshot
  uint64_t frame = 0;              // FrameEnd: number of the frame that ended (0-based)
  FramebufferConfig config;        // Context
  uint32_t thread = 0;             // Thread
  uint32_t param_index = 0;        // Output
  Value data;                      // Output / ClientArray data; Snapshot colour
  Value depth, stencil;            // Snapshot
  uint32_t slot = 0, size = 0, type_ = 0, stride = 0, first = 0;  // ClientArray
  std::string text;                                               // Untraced name, Note
};

struct ReaderOptions {
  size_t blob_cache_bytes = 32u << 20;
  size_t max_chunk_bytes = kMaxChunkRaw;  // chunks with a larger raw or stored size are damage
};

class TraceReader {
 public:
  TraceReader();
  ~TraceReader();
  TraceReader(const TraceReader&) = delete;
  TraceReader& operator=(const TraceReader&) = delete;

  bool open(const std::string& path, const ReaderOptions& options = {});
  // Reads a trace held in memory (tests, fuzzing); `data` must outlive the reader.
  bool open_memory(const void* data, size_t size, const std::string& name, const ReaderOptions& options = {});
  const Header& header() const { return header_; }
  uint16_t version_major() const { return major_; }
  uint16_t version_minor() const { return minor_; }

  // The next record; false at the end of the trace or at damage (see ok()).
  bool next(Record& rec);
  // False when reading stopped at damage rather than at a clean end.
  bool ok() const { return error_.empty(); }
  const std::string& path() const { return path_; }  // as given to open (or the name of open_memory)
  // One line: file, what is wrong, chunk, byte offset, last call and frame.
  const std::string& error() const { return error_; }
  // True when the trailer was found (the writer closed the file).
  bool complete() const { return complete_; }

  uint64_t calls_read() const { return next_call_; }
  uint64_t frames_read() const { return frames_; }
  uint64_t file_size() const { return file_size_; }
  // Stable addresses: a Call's fn stays valid for the reader's lifetime.
  const std::deque<TraceFunction>& functions() const { return functions_; }
  // Content of a blob by id (empty span if unknown).
  std::span<const uint8_t> blob(uint64_t id);

  // Where a record starts, to read the trace again from there (seek).
  struct Position {
    uint64_t chunk_offset = 0;      // file offset of the chunk holding the record
    uint64_t chunk_first_call = 0;  // call number the chunk starts at
    uint64_t chunk_index = 0;
    uint64_t in_chunk = 0;  // byte offset of the record in the decompressed chunk
    uint64_t next_call = 0, frames = 0;
    uint32_t thread = 0;
  };
  // The start of the record the last next() returned; false when there is
  // none or it cannot be gone back to (it ended a blob written in parts).
  bool last_record_position(Position* out) const;
  // Makes the next next() return the record at `at` (from
  // last_record_position of this reader) and the ones after it again.
  // Function and blob definitions read so far stay known. False and ok()
  // false when the chunk cannot be read again.
  bool seek(const Position& at);

 private:
  bool open_stream();
  bool load_chunk();
  bool decode(Record& rec);
  bool read_value(api::Kind kind, Value& v);
  void decode_scalars_unchecked(const TraceFunction& fn, Call& c);
  bool read_array(Value& v);
  bool read_string(std::string* out, Value* v);
  bool varint(uint64_t* out);
  bool fail(const std::string& what);
  bool fail_at_record(const std::string& what);
  bool load_prev(uint64_t chunk_offset);
  bool read_blob_again(uint64_t id, std::vector<uint8_t>* out);
  std::span<const uint8_t> hold_blob(uint64_t id, std::vector<uint8_t>&& data);
  bool make_room(size_t size);
  bool blob_part(uint64_t id, uint64_t total, uint64_t offset, uint64_t size);
  const char* unpack(Codec codec, const std::vector<uint8_t>& z, uint32_t zsize, uint32_t rsize,
                     std::vector<uint8_t>* out);

  std::string path_;
  std::FILE* file_ = nullptr;
  ReaderOptions options_;
  Header header_;
  uint16_t major_ = 0, minor_ = 0;
  uint64_t file_size_ = 0;
  uint64_t pos_ = 0;           // file offset of the next chunk
  uint64_t chunk_offset_ = 0;  // file offset of the current chunk
  uint64_t chunk_index_ = 0;
  uint64_t chunk_first_call_ = 0;  // call number the current chunk starts at
  Position last_record_;           // last_record_position
  bool last_record_valid_ = false;
  // After a seek, the records up to call high_call_ were read before: their
  // function and blob definitions are known already.
  bool sought_ = false;
  uint64_t high_call_ = 0;
  bool rereading() const { return sought_ && next_call_ <= high_call_; }
  std::vector<uint8_t> zbuf_, raw_;
  static constexpr uint64_t kNoChunk = ~uint64_t(0);
  uint64_t raw_prev_offset_ = kNoChunk;  // the chunk raw_ holds once it is decompressed
  std::vector<uint8_t> prev_raw_;        // an earlier chunk, decompressed
  uint64_t prev_offset_ = kNoChunk;      // its file offset
  const uint8_t* p_ = nullptr;
  const uint8_t* end_ = nullptr;
  const uint8_t* record_start_ = nullptr;
  void* dctx_ = nullptr;
  uint64_t next_call_ = 0;
  uint64_t pending_bytes_ = 0;
  uint64_t frames_ = 0;
  uint32_t thread_ = 0;
  bool done_ = false;
  bool complete_ = false;
  std::string error_;
  std::deque<TraceFunction> functions_;

  struct BlobLoc {
    uint64_t chunk_offset;  // kNoChunk: a blob written in parts (blob_parts_)
    size_t offset;          // within the decompressed chunk
    size_t size;
  };
  std::unordered_map<uint64_t, BlobLoc> blob_locs_;
  std::unordered_map<uint64_t, std::vector<BlobLoc>> blob_parts_;  // where each part of a blob in parts is
  struct CachedBlob {
    std::vector<uint8_t> data;
    std::list<uint64_t>::iterator lru;
    uint64_t used_by = 0;  // the last next() whose record named it
  };
  std::unordered_map<uint64_t, CachedBlob> blob_cache_;
  std::list<uint64_t> lru_;
  size_t cache_bytes_ = 0;
  uint64_t next_seq_ = 0;  // counts next() calls: spans handed out since the last one stay valid
  // Blobs too large for the cache (or for the room the current record leaves
  // in it): the current record's, and the last one of an earlier record.
  std::vector<std::pair<uint64_t, std::vector<uint8_t>>> held_;
  // A blob whose parts are being read (format 1.1).
  uint64_t part_id_ = 0;  // 0: none
  uint64_t part_total_ = 0;
  std::vector<uint8_t> part_data_;
  std::vector<BlobLoc> part_locs_;
};

}  // namespace gltape::trace
