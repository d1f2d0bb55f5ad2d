#include "vlp/live/fix_csv.h"

#include <sstream>

namespace vlp::live {

// Both come from locate::WriteFixesCsv itself, so the format has one owner.
std::string FixCsvHeader() {
  std::ostringstream out;
  locate::WriteFixesCsv(out, {});
  return out.str();
}

std::string FixCsvLine(const locate::WindowFix& fix) {
  static const std::string header = FixCsvHeader();
  std::ostringstream out;
  locate::WriteFixesCsv(out, {fix});
  return out.str().substr(header.size());
}

}  // namespace vlp::live
