// The page's files (viewer/web/), compiled in by viewer/web/embed_web.py.
#pragma once

#include <cstddef>
#include <vector>

namespace gltape::viewer {

struct WebAsset {
  const char* name;  // "index.html"
  const char* mime;  // "text/html; charset=utf-8"
  const unsigned char* data;
  size_t size;
};

const std::vector<WebAsset>& web_assets();

}  // namespace gltape::viewer
