// Reader of apitrace's trace files (.trace, as apitrace 11 writes them:
// snappy-compressed, format versions 3 to 6).
//
//   gltape::apitrace::Reader r;
//   std::string err;
//   if (!r.open("app.trace", &err)) { fprintf(stderr, "%s\n", err.c_str()); ... }
//   gltape::apitrace::Call call;
//   while (r.next(call)) use(call);        // calls in the order they returned
//   if (!r.ok()) fprintf(stderr, "%s\n", r.error().c_str());   // where it stopped
//
// The file is a sequence of snappy chunks (u32 length, compressed bytes)
// after the two bytes "at"; their decompressed bytes form one stream of
// events: a call's enter (thread, signature, arguments) and its leave
// (output arguments, return value). Signatures of functions, enums,
// bitmasks, structs and backtrace frames are written once, at first use.
// One chunk is held in memory at a time. Damage (a bad chunk, a cut file,
// an unknown tag) ends reading with a one-line error naming the call number
// and the byte offset of the chunk; a file cut between two events is a
// clean end with the calls before it.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace gltape::apitrace {

// A name from the file as it may go into a one-line message: control and
// non-ASCII bytes as \xNN, cut after 80 bytes.
std::string printable(const std::string& s);

struct Value {
  enum class Type : uint8_t {
    Null,
    False,
    True,
    SInt,
    UInt,
    Float,
    Double,
    String,
    Blob,
    Enum,
    Bitmask,
    Array,
    Struct,
    Opaque,
    WString
  };
  Type type = Type::Null;
  uint64_t u = 0;            // UInt, Bitmask, Opaque (the address); SInt and Enum as two's complement
  double d = 0;              // Float (widened), Double
  float f = 0;               // Float as stored
  std::string bytes;         // String, Blob, WString (as UTF-32 code units, 4 bytes each)
  std::vector<Value> elems;  // Array elements, Struct members

  bool is_null() const { return type == Type::Null; }
  bool is_scalar() const {
    return type != Type::String && type != Type::Blob && type != Type::Array && type != Type::Struct &&
           type != Type::WString;
  }
  int64_t as_int() const;    // integers, bools, enums, floats (truncated), a one-element array's element
  uint64_t as_uint() const;  // the same, unsigned; Opaque: its address
  double as_double() const;
};

struct FunctionSig {
  std::string name;
  std::vector<std::string> arg_names;
};

struct Call {
  uint64_t number = 0;  // apitrace's call number (0-based, in enter order)
  uint32_t thread = 0;  // apitrace's thread number
  const FunctionSig* sig = nullptr;
  bool fake = false;        // apitrace made the call up (state a replay needs: user arrays, drawable sizes)
  std::vector<Value> args;  // by argument index; an argument apitrace did not write is Null
  bool has_ret = false;
  Value ret;
};

class Reader {
 public:
  Reader();
  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  bool open(const std::string& path, std::string* error);
  // A trace held in memory (tests).
  bool open_memory(std::string data, const std::string& name, std::string* error);

  // The next call to return (its leave event read); false at the end or at damage.
  bool next(Call& call);
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

  uint64_t version() const { return version_; }
  const std::map<std::string, std::string>& properties() const { return properties_; }
  uint64_t calls_entered() const { return next_call_; }
  // Calls entered but never left (the program ended inside them), counted at the end.
  uint64_t unfinished_calls() const { return unfinished_; }

 private:
  struct Damage {
    std::string what;
  };
  bool start(std::string* error);
  bool load_chunk();
  int get_byte();
  uint8_t byte();
  uint64_t uint();
  void read_bytes(void* dst, size_t n);
  void read_string(std::string* out);
  void skip_string();
  int64_t sint_value();
  Value value(int depth);
  void details(Call& call, bool in_leave);
  const FunctionSig* function_sig();
  void enum_sig();
  void bitmask_sig();
  size_t struct_sig();
  void backtrace();
  [[noreturn]] void damage(const std::string& what);
  std::string where() const;

  std::string name_;
  std::FILE* file_ = nullptr;
  std::string memory_;  // open_memory: the whole file
  size_t memory_pos_ = 0;
  uint64_t file_size_ = 0;
  uint64_t chunk_offset_ = 0;  // file offset of the chunk being read
  std::string compressed_;
  std::string chunk_;  // decompressed bytes of the current chunk
  size_t pos_ = 0;
  bool eof_ = false;  // no chunk after the current one
  uint64_t version_ = 0;
  std::map<std::string, std::string> properties_;
  std::vector<std::unique_ptr<FunctionSig>> functions_;
  std::vector<bool> enums_, bitmasks_, frames_;
  std::vector<size_t> structs_;                 // member count + 1 (0: undefined)
  std::unordered_map<uint64_t, Call> pending_;  // entered, not yet left
  uint64_t next_call_ = 0;
  uint64_t current_call_ = 0;  // for messages
  uint64_t unfinished_ = 0;
  std::string error_;
};

}  // namespace gltape::apitrace
