// Capture-time stamps of live fixes (issue 13): epoch edges matched with
// frame arrivals, the arrival fallback, and the listener's clock change.
#include <gtest/gtest.h>

#include <time.h>

#include <chrono>
#include <deque>
#include <optional>
#include <sstream>

#include "live_test_data.h"
#include "vlp/live/candump_file_source.h"
#include "vlp/live/capture_stamp.h"
#include "vlp/live/epoch_listener.h"
#include "vlp/live/live_pipeline.h"
#include "vlp/live/live_run.h"
#include "vlp/live/uart_file_source.h"

namespace vlp::live {
namespace {

constexpr int64_t kMs = 1000000;

TEST(CaptureStamp, EpochEdgeBeforeTheFrameIsTheCaptureEnd) {
  EpochEdges edges;
  edges.Add(1000 * kMs);
  edges.Add(1010 * kMs);
  edges.Add(1020 * kMs);  // the next window's edge, after the frame: not this window's
  const CaptureStamp s = StampWindow(&edges, 1013 * kMs, 10 * kMs);
  EXPECT_EQ(s.kind, CaptureStamp::Kind::kEpoch);
  EXPECT_EQ(s.end_ns, 1010 * kMs);
  EXPECT_EQ(s.start_ns, 1000 * kMs);  // the previous edge
  EXPECT_EQ(s.latency_ns, 3 * kMs);
  EXPECT_EQ(FormatCaptureStamp(s), ",1000000000,1010000000,3.000,epoch");
}

TEST(CaptureStamp, WithoutAFreshEdgeTheArrivalIsUsed) {
  EpochEdges edges;
  edges.Add(1000 * kMs);
  const CaptureStamp s = StampWindow(&edges, 1030 * kMs, 10 * kMs);  // the edge is 3 windows old
  EXPECT_EQ(s.kind, CaptureStamp::Kind::kArrival);
  EXPECT_EQ(s.end_ns, 1030 * kMs - kAssumedLinkLatencyNs);
  EXPECT_EQ(s.start_ns, s.end_ns - 10 * kMs);
  const CaptureStamp lone = StampWindow(nullptr, 1030 * kMs, 10 * kMs);
  EXPECT_EQ(lone.kind, CaptureStamp::Kind::kArrival);
  EXPECT_EQ(FormatCaptureStamp(StampWindow(&edges, 0, 10 * kMs)), ",,,,none");
}

TEST(CaptureStamp, EdgeAfterAGapStartsOneWindowEarlier) {
  EpochEdges edges;
  edges.Add(900 * kMs);  // a lost edge between: not this window's start
  edges.Add(1010 * kMs);
  const CaptureStamp s = StampWindow(&edges, 1012 * kMs, 10 * kMs);
  EXPECT_EQ(s.start_ns, 1000 * kMs);
}

TEST(CaptureStamper, ALateFrameDoesNotTakeTheNextWindowsEdge) {
  EpochEdges edges;
  CaptureStamper stamper;
  for (int64_t w = 0; w < 3; ++w) edges.Add((1000 + 10 * w) * kMs);  // windows 0, 1, 2 end at 1000, 1010, 1020
  // Window 0 on time; window 1's frame 4 ms late, after window 2's edge: the
  // latest edge before it (1020, 2 ms old) is window 2's, not window 1's.
  EXPECT_EQ(stamper.Stamp(&edges, 1001 * kMs, 10 * kMs, 0).end_ns, 1000 * kMs);
  EXPECT_EQ(StampWindow(&edges, 1022 * kMs, 10 * kMs).end_ns, 1020 * kMs);  // alone, it would
  const CaptureStamp late = stamper.Stamp(&edges, 1022 * kMs, 10 * kMs, 1);
  EXPECT_EQ(late.kind, CaptureStamp::Kind::kArrival);
  // Window 2's own frame: its edge, as expected from window 0's.
  const CaptureStamp next = stamper.Stamp(&edges, 1023 * kMs, 10 * kMs, 2);
  EXPECT_EQ(next.kind, CaptureStamp::Kind::kEpoch);
  EXPECT_EQ(next.end_ns, 1020 * kMs);
  // Long without an epoch stamp, the expectation goes (the clocks drift):
  // a window far later pairs afresh.
  for (uint64_t w = 3; w < 30; ++w) stamper.Stamp(nullptr, (1000 + 10 * static_cast<int64_t>(w)) * kMs, 10 * kMs, w);
  edges.Add(1307 * kMs);  // 7 ms from where window 2 would put it: kept, the expectation would refuse it
  const CaptureStamp fresh = stamper.Stamp(&edges, 1308 * kMs, 10 * kMs, 30);
  EXPECT_EQ(fresh.kind, CaptureStamp::Kind::kEpoch);
  EXPECT_EQ(fresh.end_ns, 1307 * kMs);
}

class FakeEdges : public RisingEdgeInput {
 public:
  explicit FakeEdges(std::deque<std::chrono::nanoseconds> edges) : edges_(std::move(edges)) {}
  std::optional<std::chrono::nanoseconds> WaitRisingEdge(std::chrono::milliseconds timeout) override {
    EXPECT_EQ(timeout.count(), 0);  // Drain never waits
    if (edges_.empty()) return std::nullopt;
    const auto e = edges_.front();
    edges_.pop_front();
    return e;
  }

 private:
  std::deque<std::chrono::nanoseconds> edges_;
};

int64_t Ns(clockid_t c) {
  timespec t{};
  clock_gettime(c, &t);
  return int64_t{t.tv_sec} * 1000000000 + t.tv_nsec;
}

TEST(EpochListener, DrainMovesQueuedMonotonicEdgesToRealtime) {
  const int64_t mono = Ns(CLOCK_MONOTONIC);
  const int64_t offset = Ns(CLOCK_REALTIME) - mono;
  EpochListener listener(std::make_unique<FakeEdges>(std::deque<std::chrono::nanoseconds>{
      std::chrono::nanoseconds(mono - 20 * kMs), std::chrono::nanoseconds(mono - 10 * kMs)}));
  listener.Drain();
  EXPECT_EQ(listener.edges_seen(), 2u);
  int64_t edge = 0, previous = 0;
  ASSERT_TRUE(listener.edges().Before(mono + offset + kMs, 100 * kMs, &edge, &previous));
  EXPECT_NEAR(static_cast<double>(edge - (mono - 10 * kMs + offset)), 0.0, 1e6);  // the clocks' offset, to 1 ms
  EXPECT_NEAR(static_cast<double>(edge - previous), 10.0 * kMs, 0.1 * kMs);      // the offset is read per edge
}

std::string RunStamped(FrameSource& source, const calib::Calibration& site) {
  LiveOptions options;
  options.locate.height_mm = site.plane_z_mm;
  std::ostringstream out, warn;
  LivePipeline pipeline(source.name(), site, options, out, warn);
  pipeline.Header();
  RunLive(source, pipeline, RunLimits{});
  return out.str();
}

// A candump log's timestamps are its frames' arrival: each fix ends 1 ms
// (the assumed latency) before its window's last frame was logged.
TEST(CaptureStamp, CandumpLogTimesAreArrivals) {
  const calib::Calibration site = test_support::Site(2);
  const std::string path = test_support::WriteTemp(
      "stamp.log", test_support::CandumpLog(test_support::Config(2), test_support::Windows(site, 2), true));
  CandumpFileSource source(path);
  const std::string out = RunStamped(source, site);
  std::istringstream lines(out);
  std::string header, row;
  std::getline(lines, header);
  EXPECT_NE(header.find(",t_host_ns,t_host_end_ns,latency_ms,stamp"), std::string::npos) << header;
  int rows = 0;
  while (std::getline(lines, row)) {
    ++rows;
    EXPECT_NE(row.find(",1699999999989000000,1699999999999000000,1.000,arrival"), std::string::npos) << row;
  }
  EXPECT_EQ(rows, 2);
}

TEST(CaptureStamp, UartFileHasNoArrivalTime) {
  const calib::Calibration site = test_support::Site(2);
  const std::string path = test_support::WriteTemp("stamp.bin", test_support::UartStream(test_support::Config(2), test_support::Windows(site, 1)));
  UartFileSource source(path);
  const std::string out = RunStamped(source, site);
  EXPECT_NE(out.find(",,,,none\n"), std::string::npos) << out;
}

}  // namespace
}  // namespace vlp::live
