// gltape import: apitrace traces built here byte by byte (the event stream of
// apitrace's docs/FORMAT.markdown, snappy-compressed), converted, read back.
// Damaged input of every kind ends in one line naming where, never a crash.
#include <gtest/gtest.h>
#include <snappy.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <deque>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "gltape/apitrace_import.h"
#include "gltape/apitrace_reader.h"
#include "gltape/trace_reader.h"

namespace {

using gltape::apitrace::ImportResult;

// Writes an apitrace event stream.
class Stream {
 public:
  Stream() {
    uint(6);  // version
    uint(6);  // semantic version
    str("process.name");
    str("/usr/bin/test-program");
    str("");
  }
  void uint(uint64_t v) {
    while (v >= 0x80) {
      s_ += static_cast<char>((v & 0x7f) | 0x80);
      v >>= 7;
    }
    s_ += static_cast<char>(v);
  }
  void byte(uint8_t b) { s_ += static_cast<char>(b); }
  void str(const std::string& v) {
    uint(v.size());
    s_ += v;
  }
  // Values
  void v_uint(uint64_t v) { byte(4), uint(v); }
  void v_sint(int64_t v) {
    v < 0 ? (byte(3), uint(static_cast<uint64_t>(-v))) : (byte(4), uint(static_cast<uint64_t>(v)));
  }
  void v_float(float f) {
    byte(5);
    s_.append(reinterpret_cast<const char*>(&f), 4);
  }
  void v_opaque(uint64_t a) { byte(13), uint(a); }
  void v_blob(const std::string& b) { byte(8), str(b); }
  void v_true() { byte(2); }
  void v_enum(uint64_t value) {
    byte(9);
    uint(0);  // enum signature 0
    if (!enum_defined_) {
      enum_defined_ = true;
      uint(1);
      str("GL_SOMETHING");
      v_sint(1);
    }
    v_sint(static_cast<int64_t>(value));
  }
  // Calls: enter with the arguments (written by `args`), leave with the return value.
  uint64_t call(const std::string& name, const std::vector<std::string>& arg_names, const std::function<void()>& args,
                const std::function<void()>& ret = {}, bool fake = false) {
    byte(0);
    uint(0);  // thread
    auto it = ids_.find(name);
    if (it == ids_.end()) {
      uint64_t id = ids_.size();
      ids_[name] = id;
      uint(id);
      str(name);
      uint(arg_names.size());
      for (auto& a : arg_names) str(a);
    } else {
      uint(it->second);
    }
    args();
    if (fake) byte(5), uint(1);
    byte(0);
    byte(1);
    uint(next_);
    if (ret) byte(2), ret();
    byte(0);
    return next_++;
  }
  void arg(uint64_t i) { byte(1), uint(i); }
  const std::string& bytes() const { return s_; }

 private:
  std::string s_;
  std::map<std::string, uint64_t> ids_;
  uint64_t next_ = 0;
  bool enum_defined_ = false;
};

// "at", then the stream in snappy chunks of at most chunk bytes.
std::string file_of(const std::string& stream, size_t chunk = 1 << 20) {
  std::string out = "at";
  for (size_t off = 0; off < stream.size(); off += chunk) {
    std::string z;
    snappy::Compress(stream.data() + off, std::min(chunk, stream.size() - off), &z);
    uint32_t n = static_cast<uint32_t>(z.size());
    for (int i = 0; i < 4; ++i) out += static_cast<char>((n >> (8 * i)) & 0xff);
    out += z;
  }
  return out;
}

std::string temp_path(const std::string& suffix) {
  return ::testing::TempDir() + "gltape-import-" + std::to_string(::getpid()) + suffix;
}

void write_file(const std::string& path, const std::string& data) {
  std::ofstream f(path, std::ios::binary);
  f.write(data.data(), static_cast<std::streamsize>(data.size()));
}

// A small GL 1.x program's trace: context, make-current with apitrace's size
// call, a texture, a user-memory vertex array drawn, a swap, an unknown call.
Stream program_stream() {
  Stream s;
  s.call(
      "glXChooseFBConfig", {"dpy", "screen", "attribList", "nitems"},
      [&] {
        s.arg(0), s.v_opaque(0x1000);
        s.arg(1), s.v_sint(0);
        s.arg(2), s.byte(11),
            s.uint(9);  // {GLX_DOUBLEBUFFER, 1, GLX_DEPTH_SIZE, 1, GLX_ALPHA_SIZE, 1, GLX_STENCIL_SIZE, 1, 0}
        for (int v : {5, 1, 12, 1, 11, 1, 13, 1, 0}) s.v_sint(v);
      },
      [&] { s.byte(11), s.uint(1), s.v_opaque(0x2000); });
  s.call(
      "glXCreateNewContext", {"dpy", "config", "renderType", "shareList", "direct"},
      [&] {
        s.arg(0), s.v_opaque(0x1000);
        s.arg(1), s.v_opaque(0x2000);
        s.arg(2), s.v_enum(0x8014);
        s.arg(3), s.byte(0);
        s.arg(4), s.v_true();
      },
      [&] { s.v_opaque(0x3000); });
  s.call(
      "glXMakeCurrent", {"dpy", "drawable", "ctx"},
      [&] {
        s.arg(0), s.v_opaque(0x1000);
        s.arg(1), s.v_uint(77);
        s.arg(2), s.v_opaque(0x3000);
      },
      [&] { s.v_true(); });
  s.call(
      "glViewport", {"x", "y", "width", "height"},
      [&] { s.arg(0), s.v_sint(0), s.arg(1), s.v_sint(0), s.arg(2), s.v_sint(64), s.arg(3), s.v_sint(32); }, {}, true);
  s.call("glTexImage2D", {"target", "level", "internalformat", "width", "height", "border", "format", "type", "pixels"},
         [&] {
           s.arg(0), s.v_enum(0x0DE1);
           s.arg(1), s.v_sint(0);
           s.arg(2), s.v_enum(0x1908);
           s.arg(3), s.v_sint(2);
           s.arg(4), s.v_sint(2);
           s.arg(5), s.v_sint(0);
           s.arg(6), s.v_enum(0x1908);
           s.arg(7), s.v_enum(0x1401);
           s.arg(8), s.v_blob(std::string(16, '\x7f'));
         });
  s.call("glVertexPointer", {"size", "type", "stride", "pointer"}, [&] {
    s.arg(0), s.v_sint(2), s.arg(1), s.v_enum(0x1406), s.arg(2), s.v_sint(0), s.arg(3), s.v_opaque(0x9000);
  });
  std::string verts(3 * 2 * 4, '\0');
  float xy[6] = {0, 0, 1, 0, 0, 1};
  std::memcpy(verts.data(), xy, sizeof xy);
  s.call(
      "glVertexPointer", {"size", "type", "stride", "pointer"},
      [&] { s.arg(0), s.v_sint(2), s.arg(1), s.v_enum(0x1406), s.arg(2), s.v_sint(0), s.arg(3), s.v_blob(verts); }, {},
      true);
  s.call("glDrawArrays", {"mode", "first", "count"},
         [&] { s.arg(0), s.v_enum(4), s.arg(1), s.v_sint(0), s.arg(2), s.v_sint(3); });
  s.call("glFrobnicateGLTAPE", {"x"}, [&] { s.arg(0), s.v_sint(1); });
  s.call("glXSwapBuffers", {"dpy", "drawable"}, [&] { s.arg(0), s.v_opaque(0x1000), s.arg(1), s.v_uint(77); });
  s.call("glFrobnicateGLTAPE", {"x"}, [&] { s.arg(0), s.v_sint(2); });
  return s;
}

TEST(ApitraceImport, ConvertsCallsContextsArraysAndFrames) {
  std::string in = temp_path(".trace"), out = temp_path(".gltape");
  write_file(in, file_of(program_stream().bytes(), 100));  // many small chunks: values cross chunk boundaries
  ImportResult r;
  ASSERT_TRUE(gltape::apitrace::import_trace(in, out, &r)) << r.error;
  EXPECT_EQ(r.calls_read, 11u);
  EXPECT_EQ(r.frames, 1u);
  EXPECT_EQ(r.contexts, 1u);
  EXPECT_EQ(r.client_arrays, 1u);
  ASSERT_EQ(r.not_imported.size(), 1u);
  EXPECT_NE(r.not_imported[0].find("glFrobnicateGLTAPE: 2 calls"), std::string::npos) << r.not_imported[0];
  EXPECT_NE(r.not_imported[0].find("first at call 8"), std::string::npos) << r.not_imported[0];

  gltape::trace::TraceReader reader;
  ASSERT_TRUE(reader.open(out)) << reader.error();
  EXPECT_EQ(*reader.header().get("program"), "/usr/bin/test-program");
  std::vector<std::string> seen;
  gltape::trace::Record rec;
  while (reader.next(rec)) {
    switch (rec.type) {
      case gltape::trace::RecordType::Call: {
        const auto& c = rec.call;
        seen.push_back(c.fn->name);
        if (c.fn->name == "glTexImage2D") {
          ASSERT_EQ(c.args[8].tag, gltape::trace::Value::Tag::Data);
          EXPECT_EQ(c.args[8].size, 16u);
          EXPECT_EQ(c.args[3].i, 2);
        }
        if (c.fn->name == "glVertexPointer") {
          EXPECT_EQ(c.args[3].tag, gltape::trace::Value::Tag::Address);
        }
        break;
      }
      case gltape::trace::RecordType::Context:
        seen.push_back("context");
        EXPECT_EQ(rec.ctx, 0x3000u);
        EXPECT_EQ(rec.config.alpha, 8u);
        EXPECT_EQ(rec.config.depth, 24u);
        EXPECT_EQ(rec.config.stencil, 8u);
        EXPECT_TRUE(rec.config.double_buffered);
        break;
      case gltape::trace::RecordType::MakeCurrent:
        seen.push_back("make-current " + std::to_string(rec.width) + "x" + std::to_string(rec.height));
        EXPECT_EQ(rec.drawable, 77u);
        break;
      case gltape::trace::RecordType::ClientArray:
        seen.push_back("client-array");
        EXPECT_EQ(rec.slot, 0u);
        EXPECT_EQ(rec.size, 2u);
        EXPECT_EQ(rec.stride, 8u);
        EXPECT_EQ(rec.data.size, 24u);
        break;
      case gltape::trace::RecordType::FrameEnd:
        seen.push_back("frame-end " + std::to_string(rec.width) + "x" + std::to_string(rec.height));
        break;
      case gltape::trace::RecordType::Untraced: seen.push_back("untraced " + rec.text); break;
      default: break;
    }
  }
  EXPECT_TRUE(reader.ok()) << reader.error();
  std::vector<std::string> want = {
      "glXChooseFBConfig", "glXCreateNewContext", "context",      "glXMakeCurrent", "make-current 64x32",
      "glTexImage2D",      "glVertexPointer",     "client-array", "glDrawArrays",   "untraced glFrobnicateGLTAPE",
      "glXSwapBuffers",    "frame-end 64x32"};
  EXPECT_EQ(seen, want);
  std::remove(in.c_str());
  std::remove(out.c_str());
}

// apitrace writes elements 0 to the last index a draw reads; the import keeps
// the elements the draw reads, as the capture shim does (first = lowest index).
TEST(ApitraceImport, ClientArraysKeepTheElementsTheDrawReads) {
  Stream s;
  std::string verts(4 * 8, '\0');
  for (int i = 0; i < 8; ++i) {
    float f = static_cast<float>(i);
    std::memcpy(verts.data() + 4 * i, &f, 4);
  }
  s.call(
      "glVertexPointer", {"size", "type", "stride", "pointer"},
      [&] { s.arg(0), s.v_sint(2), s.arg(1), s.v_enum(0x1406), s.arg(2), s.v_sint(0), s.arg(3), s.v_blob(verts); }, {},
      true);
  std::string indices = {2, 0, 3, 0};  // GL_UNSIGNED_SHORT {2, 3}
  s.call("glDrawElements", {"mode", "count", "type", "indices"}, [&] {
    s.arg(0), s.v_enum(1), s.arg(1), s.v_sint(2), s.arg(2), s.v_enum(0x1403), s.arg(3), s.v_blob(indices);
  });
  std::string in = temp_path(".trace"), out = temp_path(".gltape");
  write_file(in, file_of(s.bytes()));
  ImportResult r;
  ASSERT_TRUE(gltape::apitrace::import_trace(in, out, &r)) << r.error;
  gltape::trace::TraceReader reader;
  ASSERT_TRUE(reader.open(out)) << reader.error();
  gltape::trace::Record rec;
  int arrays = 0;
  while (reader.next(rec)) {
    if (rec.type != gltape::trace::RecordType::ClientArray) continue;
    ++arrays;
    EXPECT_EQ(rec.first, 2u);
    EXPECT_EQ(rec.stride, 8u);
    ASSERT_EQ(rec.data.size, 16u);
    EXPECT_EQ(std::memcmp(rec.data.data, verts.data() + 16, 16), 0);
  }
  EXPECT_EQ(arrays, 1);
  std::remove(in.c_str());
  std::remove(out.c_str());
}

// Imports a stream: its records (their data copied into `bytes`) and the result.
struct Imported {
  ImportResult result;
  std::vector<gltape::trace::Record> records;
  std::vector<std::string> names;  // each record's function name (calls), the reader's own gone with it
  std::deque<std::string> bytes;
};

void import_records(const Stream& s, Imported* imported) {
  std::string in = temp_path(".trace"), out = temp_path(".gltape");
  write_file(in, file_of(s.bytes()));
  ASSERT_TRUE(gltape::apitrace::import_trace(in, out, &imported->result)) << imported->result.error;
  gltape::trace::TraceReader reader;
  ASSERT_TRUE(reader.open(out)) << reader.error();
  gltape::trace::Record rec;
  while (reader.next(rec)) {
    imported->records.push_back(rec);
    imported->names.emplace_back(rec.type == gltape::trace::RecordType::Call ? rec.call.fn->name : "");
    if (rec.data.tag == gltape::trace::Value::Tag::Data) {
      imported->bytes.emplace_back(reinterpret_cast<const char*>(rec.data.data), rec.data.size);
      imported->records.back().data.data = reinterpret_cast<const uint8_t*>(imported->bytes.back().data());
    }
  }
  EXPECT_TRUE(reader.ok()) << reader.error();
  std::remove(in.c_str());
  std::remove(out.c_str());
}

std::string data_of(const gltape::trace::Record& rec) {
  return std::string(reinterpret_cast<const char*>(rec.data.data), rec.data.size);
}

void memcpy_call(Stream& s, uint64_t dest, const std::string& bytes) {
  s.call(
      "memcpy", {"dest", "src", "n"},
      [&] { s.arg(0), s.v_opaque(dest), s.arg(1), s.v_blob(bytes), s.arg(2), s.v_uint(bytes.size()); }, {}, true);
}

// apitrace's memcpy before glUnmapBuffer (the whole range mapped) and before
// glFlushMappedBufferRange (the range flushed): the capture's outputs of those
// calls (index 1 and 3). A memcpy no mapping covers is reported, once.
TEST(ApitraceImport, MappedBufferWritesBecomeTheUnmapAndFlushOutputs) {
  Stream s;
  const uint64_t kArrayBuffer = 0x8892;
  s.call("glBindBuffer", {"target", "buffer"}, [&] { s.arg(0), s.v_enum(kArrayBuffer), s.arg(1), s.v_uint(3); });
  s.call("glBufferData", {"target", "size", "data", "usage"}, [&] {
    s.arg(0), s.v_enum(kArrayBuffer), s.arg(1), s.v_uint(16), s.arg(2), s.byte(0), s.arg(3), s.v_enum(0x88E0);
  });
  s.call(
      "glMapBuffer", {"target", "access"}, [&] { s.arg(0), s.v_enum(kArrayBuffer), s.arg(1), s.v_enum(0x88B9); },
      [&] { s.v_opaque(0x5000); });
  std::string whole = "0123456789abcdef";
  memcpy_call(s, 0x5000, whole);
  s.call(
      "glUnmapBuffer", {"target"}, [&] { s.arg(0), s.v_enum(kArrayBuffer); }, [&] { s.v_true(); });
  s.call(
      "glMapBufferRange", {"target", "offset", "length", "access"},
      [&] { s.arg(0), s.v_enum(kArrayBuffer), s.arg(1), s.v_sint(4), s.arg(2), s.v_sint(8), s.arg(3), s.v_uint(0x12); },
      [&] { s.v_opaque(0x6004); });
  memcpy_call(s, 0x6006, "WXYZ");
  s.call("glFlushMappedBufferRange", {"target", "offset", "length"},
         [&] { s.arg(0), s.v_enum(kArrayBuffer), s.arg(1), s.v_sint(2), s.arg(2), s.v_sint(4); });
  s.call(
      "glUnmapBuffer", {"target"}, [&] { s.arg(0), s.v_enum(kArrayBuffer); }, [&] { s.v_true(); });
  memcpy_call(s, 0x9000, "lost");  // call 9: no mapping
  memcpy_call(s, 0x9004, "lost");
  // a buffer of a size the trace does not say: what the memcpy records
  s.call(
      "glMapBufferARB", {"target", "access"}, [&] { s.arg(0), s.v_enum(0x8893), s.arg(1), s.v_enum(0x88B9); },
      [&] { s.v_opaque(0x7000); });
  memcpy_call(s, 0x7000, "idx");
  s.call(
      "glUnmapBufferARB", {"target"}, [&] { s.arg(0), s.v_enum(0x8893); }, [&] { s.v_true(); });
  // 16 bytes mapped, the first 8 recorded: those kept, the unmap (call 16) reported
  s.call(
      "glMapBuffer", {"target", "access"}, [&] { s.arg(0), s.v_enum(kArrayBuffer), s.arg(1), s.v_enum(0x88B9); },
      [&] { s.v_opaque(0x5000); });
  memcpy_call(s, 0x5000, "half-way");
  s.call(
      "glUnmapBuffer", {"target"}, [&] { s.arg(0), s.v_enum(kArrayBuffer); }, [&] { s.v_true(); });
  Imported imported;
  import_records(s, &imported);
  const ImportResult& r = imported.result;
  std::vector<std::string> seen;
  for (size_t i = 0; i < imported.records.size(); ++i) {
    const auto& rec = imported.records[i];
    if (rec.type == gltape::trace::RecordType::Call) seen.push_back(imported.names[i]);
    if (rec.type == gltape::trace::RecordType::Output)
      seen.push_back("output " + std::to_string(rec.param_index) + " " + data_of(rec));
  }
  std::vector<std::string> want = {"glBindBuffer",
                                   "glBufferData",
                                   "glMapBuffer",
                                   "glUnmapBuffer",
                                   "output 1 " + whole,
                                   "glMapBufferRange",
                                   "glFlushMappedBufferRange",
                                   "output 3 WXYZ",
                                   "glUnmapBuffer",
                                   "glMapBufferARB",
                                   "glUnmapBufferARB",
                                   "output 1 idx",
                                   "glMapBuffer",
                                   "glUnmapBuffer",
                                   "output 1 half-way"};
  EXPECT_EQ(seen, want);
  ASSERT_EQ(r.not_imported.size(), 2u);
  EXPECT_NE(r.not_imported[0].find("no mapping"), std::string::npos) << r.not_imported[0];
  EXPECT_NE(r.not_imported[0].find(": 2, first at call 9"), std::string::npos) << r.not_imported[0];
  EXPECT_NE(r.not_imported[1].find("glUnmapBuffer of a mapping whose bytes"), std::string::npos) << r.not_imported[1];
  EXPECT_NE(r.not_imported[1].find(": 1, first at call 16"), std::string::npos) << r.not_imported[1];
}

// A glInterleavedArrays of client memory as apitrace records it (made-up
// enables, then the draw's arrays as separate pointer calls, each a blob
// from element 0): the enables as calls, the arrays as the one interleaved
// record the capture writes, cut to the elements the draw reads.
TEST(ApitraceImport, InterleavedArraysBecomeOneInterleavedRecord) {
  Stream s;
  std::string data(4 * 24, '\0');  // GL_C3F_V3F, 4 elements
  for (int i = 0; i < 24; ++i) {
    float f = static_cast<float>(i);
    std::memcpy(data.data() + 4 * i, &f, 4);
  }
  auto fake_cap = [&](const char* name, uint64_t cap) {
    s.call(
        name, {"array"}, [&] { s.arg(0), s.v_enum(cap); }, {}, true);
  };
  for (uint64_t cap : {0x845Eu, 0x8457u, 0x8079u, 0x8078u, 0x8077u}) fake_cap("glDisableClientState", cap);
  fake_cap("glEnableClientState", 0x8076);  // colour
  fake_cap("glDisableClientState", 0x8075);
  fake_cap("glEnableClientState", 0x8074);  // vertex
  auto pointer = [&](const char* name, size_t offset) {
    s.call(
        name, {"size", "type", "stride", "pointer"},
        [&] {
          s.arg(0), s.v_sint(3), s.arg(1), s.v_enum(0x1406), s.arg(2), s.v_sint(24), s.arg(3),
              s.v_blob(data.substr(offset, 3 * 24 + 12));
        },
        {}, true);
  };
  pointer("glColorPointer", 0);
  pointer("glVertexPointer", 12);
  s.call("glDrawArrays", {"mode", "first", "count"},
         [&] { s.arg(0), s.v_enum(4), s.arg(1), s.v_sint(1), s.arg(2), s.v_sint(3); });
  // blobs that are not of one memory (they disagree where they would overlap): separate arrays
  pointer("glColorPointer", 0);
  data[20] = 'x';
  pointer("glVertexPointer", 12);
  s.call("glDrawArrays", {"mode", "first", "count"},
         [&] { s.arg(0), s.v_enum(4), s.arg(1), s.v_sint(0), s.arg(2), s.v_sint(4); });
  Imported imported;
  import_records(s, &imported);
  const ImportResult& r = imported.result;
  int enables = 0, arrays = 0;
  for (size_t i = 0; i < imported.records.size(); ++i) {
    const auto& rec = imported.records[i];
    if (imported.names[i].find("ClientState") != std::string::npos) ++enables;
    if (rec.type != gltape::trace::RecordType::ClientArray) continue;
    if (++arrays > 1) {
      EXPECT_EQ(rec.slot, arrays == 2 ? 2u : 0u);  // colour, then vertex
      EXPECT_EQ(rec.size, 3u);
      EXPECT_EQ(rec.stride, 24u);
      continue;
    }
    EXPECT_EQ(rec.slot, 31u);
    EXPECT_EQ(rec.size, 0x2A24u);  // GL_C3F_V3F
    EXPECT_EQ(rec.type_, 0u);
    EXPECT_EQ(rec.stride, 24u);
    EXPECT_EQ(rec.first, 1u);
    EXPECT_EQ(data_of(rec), data.substr(24, 72));
  }
  EXPECT_EQ(enables, 8);
  EXPECT_EQ(arrays, 3);
  EXPECT_TRUE(r.not_imported.empty()) << r.not_imported[0];
}

// The EGL config of a context: what Mesa's eglChooseConfig gives the
// request on that display's platform, then what eglGetConfigAttrib said.
TEST(ApitraceImport, EglConfigIsDerivedFromTheRequest) {
  Stream s;
  s.call(
      "eglGetPlatformDisplayEXT", {"platform", "native_display", "attrib_list"},
      [&] { s.arg(0), s.v_uint(0x31DD), s.arg(1), s.byte(0), s.arg(2), s.byte(11), s.uint(0); },
      [&] { s.v_opaque(0x100); });
  s.call(
      "eglGetDisplay", {"display_id"}, [&] { s.arg(0), s.byte(0); }, [&] { s.v_opaque(0x101); });
  auto choose = [&](uint64_t dpy, std::vector<int> attribs, uint64_t config) {
    s.call(
        "eglChooseConfig", {"dpy", "attrib_list", "configs", "config_size", "num_config"},
        [&] {
          s.arg(0), s.v_opaque(dpy), s.arg(1), s.byte(11), s.uint(attribs.size());
          for (int v : attribs) s.v_sint(v);
          s.arg(3), s.v_sint(1);
        },
        [&] {
          s.v_true();
          s.arg(2), s.byte(11), s.uint(1), s.v_opaque(config);
          s.arg(4), s.byte(11), s.uint(1), s.v_sint(1);
        });
  };
  auto create = [&](uint64_t dpy, uint64_t config, uint64_t ctx) {
    s.call(
        "eglCreateContext", {"dpy", "config", "share_context", "attrib_list"},
        [&] { s.arg(0), s.v_opaque(dpy), s.arg(1), s.v_opaque(config), s.arg(2), s.byte(0), s.arg(3), s.byte(0); },
        [&] { s.v_opaque(ctx); });
  };
  // surfaceless: RGB 8 gets Mesa's 10-bit config; no depth, no stencil
  choose(0x100, {0x3024, 8, 0x3023, 8, 0x3022, 8, 0x3025, 0, 0x3026, 0, 0x3038}, 0x200);
  create(0x100, 0x200, 0x300);
  // X11: stencil alone gets depth 24 (no depth-0 stencil config), alpha as asked
  choose(0x101, {0x3021, 8, 0x3026, 1, 0x3038}, 0x201);
  create(0x101, 0x201, 0x301);
  // depth 16 asked, then eglGetConfigAttrib says what the driver has
  choose(0x101, {0x3025, 16, 0x3038}, 0x202);
  s.call(
      "eglGetConfigAttrib", {"dpy", "config", "attribute", "value"},
      [&] { s.arg(0), s.v_opaque(0x101), s.arg(1), s.v_opaque(0x202), s.arg(2), s.v_sint(0x3025); },
      [&] { s.v_true(), s.arg(3), s.byte(11), s.uint(1), s.v_sint(32); });
  create(0x101, 0x202, 0x302);
  Imported imported;
  import_records(s, &imported);
  std::vector<std::string> seen;
  for (const auto& rec : imported.records) {
    if (rec.type != gltape::trace::RecordType::Context) continue;
    const auto& c = rec.config;
    char line[128];
    std::snprintf(line, sizeof line, "%u%u%u%u z%u s%u ms%u", c.red, c.green, c.blue, c.alpha, c.depth, c.stencil,
                  c.samples);
    seen.push_back(line);
  }
  std::vector<std::string> want = {"1010100 z0 s0 ms0", "8888 z24 s8 ms0", "8880 z32 s0 ms0"};
  EXPECT_EQ(seen, want);
}

// Reads every call of a trace held in memory; the error (empty when it read to a clean end).
std::string read_all(const std::string& data) {
  gltape::apitrace::Reader reader;
  std::string err;
  if (!reader.open_memory(data, "mem.trace", &err)) return err;
  gltape::apitrace::Call call;
  while (reader.next(call)) {}
  return reader.error();
}

void expect_one_line(const std::string& err, const std::string& what) {
  if (err.empty()) return;
  EXPECT_EQ(err.find('\n'), std::string::npos) << what << ": " << err;
  EXPECT_EQ(err.rfind("mem.trace: ", 0), 0u) << what << ": " << err;
}

// The whole import of a damaged file: status 3, one line, no output left behind.
void expect_import_fails_cleanly(const std::string& data, const std::string& what) {
  std::string in = temp_path(".trace"), out = temp_path(".gltape");
  write_file(in, data);
  ImportResult r;
  EXPECT_FALSE(gltape::apitrace::import_trace(in, out, &r)) << what;
  EXPECT_EQ(r.status, 3) << what << ": " << r.error;
  EXPECT_EQ(r.error.find('\n'), std::string::npos) << what << ": " << r.error;
  EXPECT_EQ(r.error.rfind(in + ": ", 0), 0u) << what << ": " << r.error;
  EXPECT_NE(access(out.c_str(), F_OK), 0) << what << ": output left behind";
  std::remove(in.c_str());
  std::remove(out.c_str());
}

TEST(ApitraceImport, EveryTruncationIsAnErrorNamingWhere) {
  std::string file = file_of(program_stream().bytes(), 64);
  size_t clean = 0;
  for (size_t n = 0; n < file.size(); ++n) {
    std::string err = read_all(file.substr(0, n));
    // A cut at a chunk boundary between two events is a shorter, whole trace.
    if (err.empty()) {
      ++clean;
      continue;
    }
    expect_one_line(err, "cut at " + std::to_string(n));
    if (n > 8) {
      EXPECT_NE(err.find("truncated"), std::string::npos) << n << ": " << err;
      EXPECT_NE(err.find("call "), std::string::npos) << n << ": " << err;
      EXPECT_NE(err.find("at byte "), std::string::npos) << n << ": " << err;
    }
  }
  EXPECT_LT(clean, 20u);  // only the chunk boundaries
  expect_import_fails_cleanly(file.substr(0, file.size() / 2), "cut in half");
}

TEST(ApitraceImport, CorruptBytesNeverCrash) {
  std::string stream = program_stream().bytes();
  for (size_t i = 0; i < stream.size(); ++i) {
    for (uint8_t x : {0x01, 0x80, 0xff}) {
      std::string bad = stream;
      bad[i] = static_cast<char>(bad[i] ^ x);
      expect_one_line(read_all(file_of(bad)), "stream byte " + std::to_string(i));
    }
  }
  std::string file = file_of(stream);
  for (size_t i = 2; i < file.size(); ++i) {
    std::string bad = file;
    bad[i] = static_cast<char>(bad[i] ^ 0x55);
    expect_one_line(read_all(bad), "file byte " + std::to_string(i));
  }
  std::string bad = file;
  bad[6] = static_cast<char>(bad[6] ^ 0x55);  // the chunk's uncompressed length (snappy's first varint)
  expect_import_fails_cleanly(bad, "a corrupt snappy chunk");
}

TEST(ApitraceImport, ErrorNamesTheCallNumber) {
  Stream s = program_stream();
  std::string stream = s.bytes() + std::string("\x07", 1);  // an event type that does not exist, after call 10
  std::string in = temp_path(".trace"), out = temp_path(".gltape");
  write_file(in, file_of(stream));
  ImportResult r;
  ASSERT_FALSE(gltape::apitrace::import_trace(in, out, &r));
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.error.find("corrupt event type 7"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("call 10,"), std::string::npos) << r.error;
  std::remove(in.c_str());
}

TEST(ApitraceImport, MissingAndForeignFiles) {
  ImportResult r;
  EXPECT_FALSE(gltape::apitrace::import_trace(temp_path(".absent"), temp_path(".gltape"), &r));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.error.find("no such file"), std::string::npos) << r.error;

  std::string in = temp_path(".trace");
  write_file(in, "\x89GLTAPE\n not apitrace");
  ImportResult r2;
  EXPECT_FALSE(gltape::apitrace::import_trace(in, temp_path(".gltape"), &r2));
  EXPECT_EQ(r2.status, 3);
  EXPECT_NE(r2.error.find("not an apitrace trace"), std::string::npos) << r2.error;

  std::string v7 = "at";
  std::string z, raw = "\x07\x07";
  snappy::Compress(raw.data(), raw.size(), &z);
  for (int i = 0; i < 4; ++i) v7 += static_cast<char>((z.size() >> (8 * i)) & 0xff);
  v7 += z;
  write_file(in, v7);
  ImportResult r3;
  EXPECT_FALSE(gltape::apitrace::import_trace(in, temp_path(".gltape"), &r3));
  EXPECT_NE(r3.error.find("format version 7"), std::string::npos) << r3.error;
  std::remove(in.c_str());
}

}  // namespace
