// The warning cap (vlp/common/warning_cap.h): whole lines up to the limit, then a count.
#include "vlp/common/warning_cap.h"

#include <gtest/gtest.h>

#include <sstream>

namespace vlp {
namespace {

TEST(WarningCap, ShowsTheFirstLinesAndCountsTheRest) {
  std::ostringstream target;
  WarningCap cap(target, "vlp decode: x.bin", 3);
  for (int i = 0; i < 10; ++i) cap << "warning " << i << ": bad frame\n";
  EXPECT_EQ(cap.shown(), 3u);
  EXPECT_EQ(cap.suppressed(), 7u);
  cap.Summary();
  EXPECT_EQ(target.str(),
            "warning 0: bad frame\nwarning 1: bad frame\nwarning 2: bad frame\n"
            "vlp decode: x.bin: ... and 7 more warnings (10 in all)\n");
}

TEST(WarningCap, NoSummaryBelowTheLimit) {
  std::ostringstream target;
  WarningCap cap(target, "vlp live", 3);
  cap << "one\n" << "two\n";
  cap.Summary();
  EXPECT_EQ(target.str(), "one\ntwo\n");
}

}  // namespace
}  // namespace vlp
