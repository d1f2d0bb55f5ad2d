#include "vlp/live/live_pipeline.h"

#include <gtest/gtest.h>

#include <atomic>

#include <sstream>

#include "live_test_data.h"
#include "vlp/common/csv_table.h"
#include "vlp/common/error.h"
#include "vlp/live/candump_file_source.h"
#include "vlp/live/live_run.h"
#include "vlp/live/uart_file_source.h"

namespace vlp::live {
namespace {

using test_support::Site;

struct LiveRun {
  std::string out, warn;
  std::string stamped;  // with the capture-stamp columns
  LiveStats stats;
  StopReason reason;
};

LiveRun RunPipeline(FrameSource& source, const calib::Calibration& site, const LiveOptions& options) {
  std::ostringstream out, warn;
  LivePipeline pipeline(source.name(), site, options, out, warn);
  pipeline.Header();
  LiveRun r;
  r.reason = RunLive(source, pipeline, RunLimits{});
  pipeline.WriteSummary(warn);
  r.out = test_support::StripCaptureStamp(out.str());
  r.stamped = out.str();
  r.warn = warn.str();
  r.stats = pipeline.stats();
  return r;
}

size_t Lines(const std::string& s) {
  size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(LivePipeline, UartFileGivesTheFixesOfDecodeThenLocate) {
  for (int emitters : {2, 3}) {
    const calib::Calibration site = Site(emitters);
    const auto windows = test_support::Windows(site, 6);
    const std::string path = test_support::WriteTemp("uart.bin", test_support::UartStream(test_support::Config(emitters), windows));
    LiveOptions options;
    options.locate.height_mm = site.plane_z_mm;
    options.locate.level = true;  // 3 emitters: x, y, yaw by least squares
    const std::string expected = test_support::DecodeThenLocate(path, false, site, options.locate);
    UartFileSource source(path);
    const LiveRun r = RunPipeline(source, site, options);
    EXPECT_EQ(r.out, expected) << emitters << " emitters";
    EXPECT_EQ(r.reason, StopReason::kEndOfInput);
    EXPECT_EQ(r.stats.fixes, 6u);
    EXPECT_EQ(r.stats.frames.rejected, 0u);
    EXPECT_EQ(r.stats.frames.missing_frames, 0u);
    // And the fixes are the poses the impact points were made from.
    const std::string fixes_path = test_support::WriteTemp("fixes.csv", r.out);
    const CsvTable t = CsvTable::Read(fixes_path);
    const auto truth = test_support::Truth(6);
    ASSERT_EQ(t.num_rows(), 6u);
    for (size_t i = 0; i < 6; ++i) {
      EXPECT_EQ(t.Text(i, t.Column("status")), "ok");
      EXPECT_NEAR(t.Number(i, t.Column("x_mm")), truth[i].x_mm, 2e-3);
      EXPECT_NEAR(t.Number(i, t.Column("y_mm")), truth[i].y_mm, 2e-3);
      EXPECT_NEAR(t.Number(i, t.Column("yaw_deg")), truth[i].yaw_rad * 57.29577951308232, 1e-3);
      EXPECT_EQ(t.Number(i, t.Column("emitters_used")), emitters);
    }
  }
}

TEST(LivePipeline, CandumpClassicAndFdGiveTheFixesOfDecodeThenLocate) {
  const calib::Calibration site = Site(2);
  const auto windows = test_support::Windows(site, 5);
  for (bool fd : {false, true}) {
    const std::string path = test_support::WriteTemp("can.log", test_support::CandumpLog(test_support::Config(2), windows, fd));
    LiveOptions options;
    options.locate.height_mode = locate::HeightMode::kComputed;  // 2 emitters, x y z yaw
    const std::string expected = test_support::DecodeThenLocate(path, true, site, options.locate);
    CandumpFileSource source(path);
    const LiveRun r = RunPipeline(source, site, options);
    EXPECT_EQ(r.out, expected) << (fd ? "FD" : "classic");
    EXPECT_EQ(r.stats.fixes, 5u);
    EXPECT_EQ(r.stats.frames.rejected, 0u) << r.warn;
  }
}

TEST(LivePipeline, BrokenUartFramesAreSkippedCountedAndGoodOnesKept) {
  const calib::Calibration site = Site(2);
  const auto windows = test_support::Windows(site, 5);
  std::string bytes = test_support::UartPacket(test_support::Config(2));
  bytes += test_support::UartPacket(windows[0]);
  bytes += test_support::UartPacketWithBadCrc(windows[1]);
  const std::string cut = test_support::UartPacket(windows[2]);
  bytes += cut.substr(0, cut.size() / 2) + std::string(1, '\0');  // truncated, then the delimiter
  bytes += test_support::UartPacket(windows[3]) + test_support::UartPacket(windows[4]);
  const std::string path = test_support::WriteTemp("broken.bin", bytes);
  LiveOptions options;
  options.locate.height_mm = site.plane_z_mm;
  UartFileSource source(path);
  const LiveRun r = RunPipeline(source, site, options);
  EXPECT_EQ(r.out, test_support::DecodeThenLocate(path, false, site, options.locate));
  EXPECT_EQ(Lines(r.out), 1u + 3u);  // header + windows 0, 3, 4
  EXPECT_NE(r.out.find("\n0,"), std::string::npos);
  EXPECT_NE(r.out.find("\n3,"), std::string::npos);
  EXPECT_EQ(r.out.find("\n1,"), std::string::npos);
  EXPECT_EQ(r.stats.fixes, 3u);
  EXPECT_EQ(r.stats.frames.rejected, 2u);
  EXPECT_GE(r.stats.frames.by_status[static_cast<size_t>(protocol::DecodeStatus::kBadCrc)], 1u);
  EXPECT_EQ(r.stats.frames.missing_frames, 2u);  // sequences 2 and 3
  EXPECT_NE(r.warn.find("frame rejected: CRC mismatch"), std::string::npos) << r.warn;
  EXPECT_NE(r.warn.find("sequence gap, 2 frames missing"), std::string::npos) << r.warn;
  EXPECT_NE(r.warn.find("3 windows (3 located, 0 without a fix)"), std::string::npos) << r.warn;
  EXPECT_NE(r.warn.find("2 frames rejected ("), std::string::npos) << r.warn;
}

TEST(LivePipeline, MalformedCandumpLineAndTruncatedCanWindowAreCounted) {
  const calib::Calibration site = Site(2);
  const auto windows = test_support::Windows(site, 4);
  std::string log;
  auto add = [&](const protocol::CanFrame& f) { log += test_support::CandumpLine(f); };
  protocol::EncodeCanConfig(test_support::Config(2), false, protocol::kDefaultCanBase, add);
  protocol::EncodeCanWindow(windows[0], false, protocol::kDefaultCanBase, add);
  log += "can0 12G#00\n";  // not a frame
  std::string second;
  protocol::EncodeCanWindow(windows[1], false, protocol::kDefaultCanBase,
                            [&](const protocol::CanFrame& f) { second += test_support::CandumpLine(f); });
  log += second.substr(0, second.rfind("(1700"));  // its last Quality frame lost
  protocol::EncodeCanWindow(windows[2], false, protocol::kDefaultCanBase, add);
  protocol::EncodeCanWindow(windows[3], false, protocol::kDefaultCanBase, add);
  const std::string path = test_support::WriteTemp("broken.log", log);
  LiveOptions options;
  options.locate.height_mm = site.plane_z_mm;
  CandumpFileSource source(path);
  const LiveRun r = RunPipeline(source, site, options);
  EXPECT_EQ(r.out, test_support::DecodeThenLocate(path, true, site, options.locate));
  EXPECT_EQ(r.stats.fixes, 3u);
  EXPECT_EQ(r.stats.malformed_input, 1u);
  EXPECT_EQ(r.stats.frames.rejected, 2u);  // the bad line + the truncated window
  EXPECT_EQ(r.stats.frames.by_status[static_cast<size_t>(protocol::DecodeStatus::kTruncated)], 1u);
  EXPECT_NE(r.warn.find(path + ": line 11: not a CAN frame"), std::string::npos) << r.warn;
}

TEST(LivePipeline, MaxWindowsStopsInsideOneChunk) {
  const calib::Calibration site = Site(2);
  const std::string path =
      test_support::WriteTemp("many.bin", test_support::UartStream(test_support::Config(2), test_support::Windows(site, 8)));
  LiveOptions options;
  options.locate.height_mm = site.plane_z_mm;
  options.max_windows = 3;
  UartFileSource source(path);
  const LiveRun r = RunPipeline(source, site, options);
  EXPECT_EQ(r.reason, StopReason::kMaxWindows);
  EXPECT_EQ(Lines(r.out), 4u);
  EXPECT_EQ(r.stats.fixes, 3u);
}

TEST(LivePipeline, OverrunsDroppedFramesAndUnknownEmittersAreWarned) {
  const calib::Calibration site = Site(2);
  auto windows = test_support::Windows(site, 4);
  windows[1].missing_samples = 512;
  windows[1].overruns_total = 2;
  windows[1].emitter[0].flags = kFlagOverrun;
  windows[2].dropped_frames = 3;
  windows[3].dropped_frames = 3;
  windows[3].emitter[1].id = 9;  // not in the stream config
  const std::string path = test_support::WriteTemp("overrun.bin", test_support::UartStream(test_support::Config(2), windows));
  LiveOptions options;
  options.locate.height_mm = site.plane_z_mm;
  UartFileSource source(path);
  const LiveRun r = RunPipeline(source, site, options);
  EXPECT_EQ(r.stats.overrun_windows, 1u);
  EXPECT_EQ(r.stats.flagged_rows, 1u);
  EXPECT_EQ(r.stats.dropped_frames, 3u);
  EXPECT_EQ(r.stats.bad_windows, 1u);
  EXPECT_EQ(r.stats.fixes, 2u);   // windows 0 and 2
  EXPECT_EQ(r.stats.no_fix, 1u);  // window 1: one valid emitter, no known yaw
  EXPECT_NE(r.warn.find("window 1: 512 samples lost to overrun"), std::string::npos) << r.warn;
  EXPECT_NE(r.warn.find("window 2: the firmware dropped 3 frames"), std::string::npos) << r.warn;
  EXPECT_NE(r.warn.find("reports emitter 9 that the stream config does not list, window skipped"),
            std::string::npos) << r.warn;
}

TEST(LivePipeline, ARepeatedWindowOrEmitterGivesNoSecondFix) {
  const calib::Calibration site = Site(2);
  auto windows = test_support::Windows(site, 4);
  // Frame 3 reports window 1 again (a new sequence number: not the decoder's
  // duplicate frame); frame 4 names emitter 2 twice in window 3.
  windows[2] = windows[1];
  windows[2].sequence = 3;
  windows[3].emitter[1] = windows[3].emitter[0];
  const std::string path =
      test_support::WriteTemp("repeated.bin", test_support::UartStream(test_support::Config(2), windows));
  LiveOptions options;
  options.locate.height_mm = site.plane_z_mm;
  UartFileSource source(path);
  const LiveRun r = RunPipeline(source, site, options);
  EXPECT_EQ(r.stats.frames.duplicates, 0u);
  EXPECT_EQ(r.stats.repeated_windows, 1u);
  EXPECT_EQ(r.stats.bad_windows, 1u);
  EXPECT_EQ(r.stats.fixes, 2u);  // windows 0 and 1, once each
  EXPECT_EQ(r.stats.no_fix, 0u);
  EXPECT_NE(r.warn.find("window 1 was already located, skipped"), std::string::npos) << r.warn;
  EXPECT_NE(r.warn.find("window 3 reports emitter " + std::to_string(windows[3].emitter[0].id) +
                        " twice, window skipped"),
            std::string::npos) << r.warn;
}

TEST(LivePipeline, JoinedMidStreamDropsOnlyACutFirstPacket) {
  const calib::Calibration site = Site(2);
  const auto windows = test_support::Windows(site, 3);
  const std::string config = test_support::UartPacket(test_support::Config(2));
  LiveOptions options;
  options.locate.height_mm = site.plane_z_mm;
  options.joined_mid_stream = true;
  {
    std::ostringstream out, warn;
    LivePipeline pipeline("tty", site, options, out, warn);
    const std::string bytes = config.substr(5) + config + test_support::UartPacket(windows[0]);
    pipeline.TakeBytes(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    EXPECT_EQ(pipeline.stats().frames.rejected, 0u) << warn.str();
    EXPECT_EQ(pipeline.stats().skipped_bytes, config.size() - 6);
    EXPECT_EQ(pipeline.stats().fixes, 1u);
  }
  {  // joined exactly at a packet boundary: the first packet is good and kept
    std::ostringstream out, warn;
    LivePipeline pipeline("tty", site, options, out, warn);
    const std::string bytes = config + test_support::UartPacketWithBadCrc(windows[0]) + test_support::UartPacket(windows[1]);
    pipeline.TakeBytes(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    EXPECT_EQ(pipeline.stats().frames.configs, 1u);
    EXPECT_EQ(pipeline.stats().frames.rejected, 1u);  // a later bad packet is a rejected frame
    EXPECT_EQ(pipeline.stats().skipped_bytes, 0u);
    EXPECT_EQ(pipeline.stats().fixes, 1u);
  }
}

TEST(FileSources, MissingFileNamesIt) {
  EXPECT_THROW(UartFileSource("/no/such/uart.bin"), Error);
  try {
    CandumpFileSource source("/no/such/can.log");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "/no/such/can.log: cannot open: No such file or directory");
  }
}

}  // namespace
}  // namespace vlp::live

namespace vlp::live {
namespace {

// A link that delivers a log's frames, reports host-side losses, then fails
// (the interface went down): issue 13 bug 5.
class FailingSource : public FrameSource {
 public:
  FailingSource(const std::string& log, size_t frames_before_failure)
      : file_(log), left_(frames_before_failure) {}
  const std::string& name() const override { return name_; }
  SourceEvent Next(std::chrono::milliseconds timeout, SourceData& data) override {
    if (left_ == 0) throw Error(name_, "interface went down");
    --left_;
    return file_.Next(timeout, data);
  }
  uint64_t lost_frames() override { return 7; }

 private:
  std::string name_ = "vcan9";
  CandumpFileSource file_;
  size_t left_;
};

TEST(LiveRun, SourceFailureFinishesThePipelineForItsSummary) {
  const calib::Calibration site = Site(2);
  const std::string path =
      test_support::WriteTemp("fail.log", test_support::CandumpLog(test_support::Config(2), test_support::Windows(site, 5), false));
  FailingSource source(path, 3 + 7 * 3 + 2);  // config, 3 windows of 7 frames, 2 frames of the 4th
  LiveOptions options;
  options.locate.height_mm = site.plane_z_mm;
  std::ostringstream out, warn;
  LivePipeline pipeline(source.name(), site, options, out, warn);
  std::string failure;
  EXPECT_EQ(RunLive(source, pipeline, RunLimits{}, &failure), StopReason::kSourceFailed);
  EXPECT_EQ(failure, "vcan9: interface went down");
  EXPECT_EQ(pipeline.windows_written(), 3u);
  EXPECT_EQ(pipeline.stats().frames.by_status[static_cast<size_t>(protocol::DecodeStatus::kTruncated)], 1u);
  EXPECT_EQ(pipeline.stats().host_lost_frames, 7u);
  std::ostringstream summary;
  pipeline.WriteSummary(summary);
  EXPECT_NE(summary.str().find("vlp live: vcan9: 3 windows"), std::string::npos) << summary.str();
  EXPECT_NE(summary.str().find("7 frames lost unread by the host"), std::string::npos) << summary.str();
  FailingSource again(path, 1);
  LivePipeline second(again.name(), site, options, out, warn);
  EXPECT_THROW(RunLive(again, second, RunLimits{}), Error);  // without a failure string: rethrown
}

// Records what a further output (MAVLink, the map) is given.
class RecordingSink : public FixSink {
 public:
  void TakeFix(const LiveFix& f) override {
    windows.push_back(f.fix.window);
    ok.push_back(f.fix.fix.ok);
    lines += f.csv_line;
    EXPECT_EQ(finished, 0) << "a fix after Finish()";
  }
  void Finish() override { ++finished; }
  std::vector<uint32_t> windows;
  std::vector<bool> ok;
  std::string lines;
  int finished = 0;
};

TEST(LivePipeline, EverySinkGetsEveryWrittenWindowInOrderThenOneFinish) {
  const calib::Calibration site = Site(2);
  auto windows = test_support::Windows(site, 5);
  windows[3] = windows[2];  // window 2 again: skipped, not given twice
  windows[3].sequence = 4;
  const std::string path =
      test_support::WriteTemp("sinks.bin", test_support::UartStream(test_support::Config(2), windows));
  RecordingSink a, b;
  LiveOptions options;
  options.locate.height_mm = site.plane_z_mm;
  options.sinks = {&a, &b};
  UartFileSource source(path);
  std::ostringstream out, warn;
  LivePipeline pipeline(source.name(), site, options, out, warn);
  pipeline.Header();
  RunLive(source, pipeline, RunLimits{});
  for (const RecordingSink* s : {&a, &b}) {
    EXPECT_EQ(s->windows, (std::vector<uint32_t>{0, 1, 2, 4}));
    EXPECT_EQ(s->finished, 1);
    // The same lines as the CSV, header aside.
    EXPECT_EQ(s->lines, out.str().substr(out.str().find('\n') + 1));
  }
}

// A source that asks the run to stop (as SIGINT does) after n frames.
class StoppingSource : public FrameSource {
 public:
  StoppingSource(const std::string& log, size_t frames_before_stop, std::atomic<bool>* stop)
      : file_(log), left_(frames_before_stop), stop_(stop) {}
  const std::string& name() const override { return file_.name(); }
  SourceEvent Next(std::chrono::milliseconds timeout, SourceData& data) override {
    if (left_ == 0) {
      stop_->store(true);
      return SourceEvent::kTimeout;
    }
    --left_;
    return file_.Next(timeout, data);
  }

 private:
  CandumpFileSource file_;
  size_t left_;
  std::atomic<bool>* stop_;
};

TEST(LiveRun, AStopCountsTheWindowItCut) {
  const calib::Calibration site = Site(2);
  const std::string path = test_support::WriteTemp(
      "stop.log", test_support::CandumpLog(test_support::Config(2), test_support::Windows(site, 5), false));
  std::atomic<bool> stop{false};
  StoppingSource source(path, 3 + 7 * 3 + 2, &stop);  // config, 3 windows of 7 frames, 2 frames of the 4th
  LiveOptions options;
  options.locate.height_mm = site.plane_z_mm;
  std::ostringstream out, warn;
  LivePipeline pipeline(source.name(), site, options, out, warn);
  RunLimits limits;
  limits.stop = &stop;
  EXPECT_EQ(RunLive(source, pipeline, limits), StopReason::kInterrupted);
  EXPECT_EQ(pipeline.windows_written(), 3u);
  // Every frame received is accounted for: the cut window is a truncated frame.
  EXPECT_EQ(pipeline.stats().frames.by_status[static_cast<size_t>(protocol::DecodeStatus::kTruncated)], 1u);
  EXPECT_EQ(pipeline.stats().can_frames, 3u + 7 * 3 + 2);
  std::ostringstream summary;
  pipeline.WriteSummary(summary);
  EXPECT_NE(summary.str().find("26 CAN frames received"), std::string::npos) << summary.str();
  EXPECT_NE(warn.str().find("at stop"), std::string::npos) << warn.str();
}

TEST(LivePipeline, SinksAreFinishedAtMaxWindowsToo) {
  const calib::Calibration site = Site(2);
  const std::string path = test_support::WriteTemp(
      "sinks_max.bin", test_support::UartStream(test_support::Config(2), test_support::Windows(site, 4)));
  RecordingSink sink;
  LiveOptions options;
  options.locate.height_mm = site.plane_z_mm;
  options.max_windows = 2;
  options.sinks = {&sink};
  UartFileSource source(path);
  std::ostringstream out, warn;
  LivePipeline pipeline(source.name(), site, options, out, warn);
  EXPECT_EQ(RunLive(source, pipeline, RunLimits{}), StopReason::kMaxWindows);
  EXPECT_EQ(sink.windows.size(), 2u);
  EXPECT_EQ(sink.finished, 1);
}

}  // namespace
}  // namespace vlp::live
