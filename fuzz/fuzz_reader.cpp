// libFuzzer target: the trace reader and the dump's text form on arbitrary bytes.
// Every input must end in records or a one-line error, never a crash, hang
// or unbounded allocation.
#include <cstddef>
#include <cstdint>

#include "gltape/call_format.h"
#include "gltape/trace_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  gltape::trace::ReaderOptions options;
  options.max_chunk_bytes = 16u << 20;
  options.blob_cache_bytes = 4u << 20;
  gltape::trace::TraceReader reader;
  if (!reader.open_memory(data, size, "fuzz", options)) return 0;
  gltape::trace::Record rec;
  size_t n = 0;
  while (reader.next(rec) && n++ < 1000000) {
    std::string line = rec.type == gltape::trace::RecordType::Call ? gltape::trace::format_call(rec.call)
                                                                   : gltape::trace::format_event(rec);
    (void)line;
  }
  return 0;
}
