// host/map/web/live.html, compiled in (host/map/embed_file.cmake writes its
// definition into the build tree).
#pragma once

#include <cstddef>

namespace vlp::map {
extern const char* const kLiveHtml;
extern const size_t kLiveHtmlSize;
}  // namespace vlp::map
