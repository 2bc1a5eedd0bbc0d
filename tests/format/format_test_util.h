// Random call streams for the format's property tests.
#pragma once

#include <unistd.h>

#include <bit>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "gltape/trace_reader.h"
#include "gltape/trace_writer.h"

namespace gltape::test {

inline std::string temp_path(const std::string& name) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir ? dir : "/tmp") + "/gltape-test-" + std::to_string(::getpid()) + "-" + name;
}

// What a generated record should read back as.
struct Expected {
  enum Kind { Call, Frame, Thread } kind = Call;
  const api::Function* fn = nullptr;
  std::vector<std::vector<uint8_t>> arg_bytes;  // per arg: canonical bytes of the value
  std::vector<int> arg_null;
  uint32_t thread = 0, w = 0, h = 0;
};

// Canonical bytes of a scalar so written and read values compare exactly.
inline std::vector<uint8_t> bytes_of(const void* p, size_t n) {
  const auto* b = static_cast<const uint8_t*>(p);
  return {b, b + n};
}

// Writes `count` random records covering every value kind, blobs (some
// repeated, to exercise content addressing), many threads and frame ends.
inline std::vector<Expected> write_random_stream(trace::TraceWriter& w, uint32_t seed, size_t count) {
  std::mt19937_64 rng(seed);
  auto fns = api::functions();
  std::vector<Expected> out;
  std::vector<std::vector<uint8_t>> blob_pool;
  uint32_t thread = 0;
  for (size_t n = 0; n < count; ++n) {
    uint64_t r = rng() % 100;
    if (r < 3) {
      Expected e;
      e.kind = Expected::Frame;
      e.w = static_cast<uint32_t>(rng() % 4096);
      e.h = static_cast<uint32_t>(rng() % 4096);
      w.frame_end(1, e.w, e.h);
      out.push_back(e);
      continue;
    }
    if (r < 6) {
      thread = static_cast<uint32_t>(rng() % 12);
      w.thread(thread);
      Expected e;
      e.kind = Expected::Thread;
      e.thread = thread;
      out.push_back(e);
      continue;
    }
    const api::Function& fn = fns[rng() % fns.size()];
    Expected e;
    e.kind = Expected::Call;
    e.fn = &fn;
    e.thread = thread;
    w.begin_call(fn);
    for (const auto& p : fn.param_span()) {
      std::vector<uint8_t> b;
      int is_null = 0;
      switch (p.kind) {
        case api::Kind::F32: {
          float f = std::bit_cast<float>(static_cast<uint32_t>(rng()));
          w.arg_f32(f);
          b = bytes_of(&f, 4);
          break;
        }
        case api::Kind::F64: {
          double d = std::bit_cast<double>(rng());
          w.arg_f64(d);
          b = bytes_of(&d, 8);
          break;
        }
        case api::Kind::I8:
        case api::Kind::I16:
        case api::Kind::I32:
        case api::Kind::I64: {
          int64_t v = static_cast<int64_t>(rng()) >> (rng() % 64);
          w.arg_sint(v);
          b = bytes_of(&v, 8);
          break;
        }
        case api::Kind::String: {
          if (rng() % 8 == 0) {
            w.arg_null();
            is_null = 1;
            break;
          }
          std::string s(rng() % 40, 'a');
          for (auto& c : s) c = static_cast<char>('a' + rng() % 26);
          w.arg_string(s.c_str());
          b.assign(s.begin(), s.end());
          break;
        }
        case api::Kind::Array: {
          uint64_t a = rng() % 10;
          if (a == 0) {
            w.arg_null();
            is_null = 1;
            break;
          }
          if (a == 1) {
            uint64_t addr = rng();
            w.arg_address(addr);
            b = bytes_of(&addr, 8);
            is_null = 2;
            break;
          }
          if (a < 5 && !blob_pool.empty()) {
            b = blob_pool[rng() % blob_pool.size()];
            w.arg_blob(b.data(), b.size());
            break;
          }
          b.resize(rng() % (a < 7 ? 64 : 5000));
          for (auto& x : b) x = static_cast<uint8_t>(rng() % 7);
          if (b.size() > 64) {
            blob_pool.push_back(b);
            w.arg_blob(b.data(), b.size());
          } else w.arg_inline(b.data(), b.size());
          break;
        }
        default: {
          uint64_t v = rng() >> (rng() % 64);
          w.arg_uint(v);
          b = bytes_of(&v, 8);
          break;
        }
      }
      e.arg_bytes.push_back(b);
      e.arg_null.push_back(is_null);
    }
    // Return values are encoded after the arguments by the same rules.
    switch (fn.ret) {
      case api::Kind::Void: break;
      case api::Kind::F32: w.arg_f32(1.5f); break;
      case api::Kind::F64: w.arg_f64(2.5); break;
      case api::Kind::I8:
      case api::Kind::I16:
      case api::Kind::I32:
      case api::Kind::I64: w.arg_sint(-7); break;
      case api::Kind::String: w.arg_string("ret"); break;
      default: w.arg_uint(42); break;
    }
    w.end_call();
    out.push_back(std::move(e));
  }
  return out;
}

// Reads the file back and checks it against `expected`; returns the number of
// expected records matched before the first mismatch or the end.
inline size_t check_stream(trace::TraceReader& r, const std::vector<Expected>& expected, std::string* why) {
  trace::Record rec;
  size_t i = 0;
  while (i < expected.size() && r.next(rec)) {
    const Expected& e = expected[i];
    if (e.kind == Expected::Frame) {
      if (rec.type != trace::RecordType::FrameEnd || rec.width != e.w || rec.height != e.h) {
        *why = "frame";
        return i;
      }
    } else if (e.kind == Expected::Thread) {
      if (rec.type != trace::RecordType::Thread || rec.thread != e.thread) {
        *why = "thread";
        return i;
      }
    } else {
      if (rec.type != trace::RecordType::Call || rec.call.fn->model != e.fn || rec.call.thread != e.thread) {
        *why = "call identity at " + std::to_string(i);
        return i;
      }
      for (uint32_t a = 0; a < rec.call.nargs; ++a) {
        const trace::Value& v = rec.call.args[a];
        std::vector<uint8_t> got;
        switch (e.fn->params[a].kind) {
          case api::Kind::F32: got = bytes_of(&v.f, 4); break;
          case api::Kind::F64: got = bytes_of(&v.d, 8); break;
          case api::Kind::I8:
          case api::Kind::I16:
          case api::Kind::I32:
          case api::Kind::I64: got = bytes_of(&v.i, 8); break;
          case api::Kind::String:
          case api::Kind::Array:
            if (e.arg_null[a] == 1) {
              if (v.tag != trace::Value::Tag::Null) {
                *why = "null";
                return i;
              }
              continue;
            }
            if (e.arg_null[a] == 2) {
              got = bytes_of(&v.u, 8);
              break;
            }
            got.assign(v.data, v.data + v.size);
            break;
          default: got = bytes_of(&v.u, 8); break;
        }
        if (got != e.arg_bytes[a]) {
          *why = std::string("argument ") + std::to_string(a) + " of " + e.fn->name;
          return i;
        }
      }
    }
    ++i;
  }
  return i;
}

}  // namespace gltape::test
