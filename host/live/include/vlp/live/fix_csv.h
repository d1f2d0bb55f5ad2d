// `vlp locate`'s output CSV one line at a time (a live stream has no end to
// wait for): the same header and the same columns, so `vlp accuracy` reads it.
#pragma once

#include <string>

#include "vlp/locate/locate_file.h"

namespace vlp::live {

std::string FixCsvHeader();                          // with its newline
std::string FixCsvLine(const locate::WindowFix& fix);  // with its newline

}  // namespace vlp::live
