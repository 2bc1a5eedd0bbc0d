// Reports of a compare run: a self-contained HTML page (no network fetches,
// no script), results.json (read back by `gltape report merge`) and a JUnit
// XML file for CI systems.
//
// Everything that comes from a trace (paths, header fields such as the
// program name, call text with its strings) is untrusted: it goes through
// html_escape / xml_text, which also replace bytes that are not valid UTF-8.
#pragma once

#include <string>
#include <string_view>

#include "gltape/conformance/results.h"

namespace gltape::conformance {

// Valid UTF-8 (bad sequences become U+FFFD); control characters other than
// tab, newline and carriage return become U+FFFD too (XML 1.0 forbids them).
std::string sanitize_utf8(std::string_view s);
// & < > " ' as entities, after sanitize_utf8.
std::string html_escape(std::string_view s);

// dir/index.html (the images must already be under dir).
bool write_html_report(const std::string& dir, const RunResults& results, std::string* error);
// dir/results.json
bool write_results_json(const std::string& dir, const RunResults& results, std::string* error);
// One testsuite; a testcase per trace and one per differing frame.
bool write_junit(const std::string& path, const RunResults& results, std::string* error);

// Reads a results.json.
bool read_results_json(const std::string& path, RunResults* out, std::string* error);

}  // namespace gltape::conformance
