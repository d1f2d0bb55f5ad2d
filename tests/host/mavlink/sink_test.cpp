// The sink never blocks the pipeline: over a serial port no one reads (a
// pseudo-terminal whose master end is left alone), every fix is either sent,
// counted as a failed send or counted as dropped, and a window without a
// position is counted, never sent.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include "vlp/mavlink/mavlink_sink.h"

namespace vlp::mavlink {
namespace {

TEST(MavlinkSink, StuckLinkCountsEveryFix) {
  int master = -1, slave = -1;
  char name[256];
  ASSERT_EQ(openpty(&master, &slave, name, nullptr, nullptr), 0);
  SinkOptions options;
  options.url = ParseLinkUrl(std::string("serial:") + name + ":115200");
  locate::WindowFix window{0, 0.0, {}, {}};
  window.fix.ok = true;
  window.verdict = locate::Verdict::kOk;
  window.fix.pose = {100, 200, 300, 0.1, 0, 0};
  window.fix.covariance(0, 0) = window.fix.covariance(1, 1) = 1.0;
  live::CaptureStamp stamp;
  stamp.kind = live::CaptureStamp::Kind::kArrival;
  stamp.start_ns = 1700000000000000000;
  stamp.end_ns = stamp.start_ns + 10000000;
  const std::string line = "csv\n";
  constexpr uint64_t kFixes = 3000;  // 3000 * 245 bytes: more than a pty holds
  SinkCounts counts;
  {
    MavlinkSink sink(options);
    for (uint64_t i = 0; i < kFixes; ++i) sink.TakeFix({window, stamp, line});
    locate::WindowFix none = window;
    none.fix.ok = false;
    none.verdict = locate::Verdict::kNoFix;
    sink.TakeFix({none, stamp, line});
    sink.Finish();
    counts = sink.counts();
  }
  EXPECT_EQ(counts.positions_sent + counts.failed_sends + counts.queue_dropped, kFixes);
  EXPECT_GT(counts.failed_sends + counts.queue_dropped, 0u);
  EXPECT_EQ(counts.no_fix_windows, 1u);
  EXPECT_GE(counts.heartbeats_sent + counts.failed_sends, 1u);  // the first heartbeat went out or failed
  if (counts.failed_sends > 0) {
    EXPECT_NE(counts.first_failure.find("link too slow"), std::string::npos) << counts.first_failure;
  }
  close(slave);
  close(master);
}

}  // namespace
}  // namespace vlp::mavlink
