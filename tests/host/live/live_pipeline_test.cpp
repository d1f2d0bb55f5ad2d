#include "vlp/live/live_pipeline.h"

#include <gtest/gtest.h>

#include <sstream>

#include "live_test_data.h"
#include "vlp/common/csv_table.h"
#include "vlp/common/error.h"
#include "vlp/live/candump_file_source.h"
#include "vlp/live/live_run.h"
#include "vlp/live/uart_file_source.h"

namespace vlp::live {
namespace {

using testing::Site;

struct LiveRun {
  std::string out, warn;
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
  r.out = out.str();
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
    const auto windows = testing::Windows(site, 6);
    const std::string path = testing::WriteTemp("uart.bin", testing::UartStream(testing::Config(emitters), windows));
    LiveOptions options;
    options.locate.height_mm = site.plane_z_mm;
    options.locate.level = true;  // 3 emitters: x, y, yaw by least squares
    const std::string expected = testing::DecodeThenLocate(path, false, site, options.locate);
    UartFileSource source(path);
    const LiveRun r = RunPipeline(source, site, options);
    EXPECT_EQ(r.out, expected) << emitters << " emitters";
    EXPECT_EQ(r.reason, StopReason::kEndOfInput);
    EXPECT_EQ(r.stats.fixes, 6u);
    EXPECT_EQ(r.stats.frames.rejected, 0u);
    EXPECT_EQ(r.stats.frames.missing_frames, 0u);
    // And the fixes are the poses the impact points were made from.
    const std::string fixes_path = testing::WriteTemp("fixes.csv", r.out);
    const CsvTable t = CsvTable::Read(fixes_path);
    const auto truth = testing::Truth(6);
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
  const auto windows = testing::Windows(site, 5);
  for (bool fd : {false, true}) {
    const std::string path = testing::WriteTemp("can.log", testing::CandumpLog(testing::Config(2), windows, fd));
    LiveOptions options;
    options.locate.height_mode = locate::HeightMode::kComputed;  // 2 emitters, x y z yaw
    const std::string expected = testing::DecodeThenLocate(path, true, site, options.locate);
    CandumpFileSource source(path);
    const LiveRun r = RunPipeline(source, site, options);
    EXPECT_EQ(r.out, expected) << (fd ? "FD" : "classic");
    EXPECT_EQ(r.stats.fixes, 5u);
    EXPECT_EQ(r.stats.frames.rejected, 0u) << r.warn;
  }
}

TEST(LivePipeline, BrokenUartFramesAreSkippedCountedAndGoodOnesKept) {
  const calib::Calibration site = Site(2);
  const auto windows = testing::Windows(site, 5);
  std::string bytes = testing::UartPacket(testing::Config(2));
  bytes += testing::UartPacket(windows[0]);
  bytes += testing::UartPacketWithBadCrc(windows[1]);
  const std::string cut = testing::UartPacket(windows[2]);
  bytes += cut.substr(0, cut.size() / 2) + std::string(1, '\0');  // truncated, then the delimiter
  bytes += testing::UartPacket(windows[3]) + testing::UartPacket(windows[4]);
  const std::string path = testing::WriteTemp("broken.bin", bytes);
  LiveOptions options;
  options.locate.height_mm = site.plane_z_mm;
  UartFileSource source(path);
  const LiveRun r = RunPipeline(source, site, options);
  EXPECT_EQ(r.out, testing::DecodeThenLocate(path, false, site, options.locate));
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
  const auto windows = testing::Windows(site, 4);
  std::string log;
  auto add = [&](const protocol::CanFrame& f) { log += testing::CandumpLine(f); };
  protocol::EncodeCanConfig(testing::Config(2), false, protocol::kDefaultCanBase, add);
  protocol::EncodeCanWindow(windows[0], false, protocol::kDefaultCanBase, add);
  log += "can0 12G#00\n";  // not a frame
  std::string second;
  protocol::EncodeCanWindow(windows[1], false, protocol::kDefaultCanBase,
                            [&](const protocol::CanFrame& f) { second += testing::CandumpLine(f); });
  log += second.substr(0, second.rfind("(1700"));  // its last Quality frame lost
  protocol::EncodeCanWindow(windows[2], false, protocol::kDefaultCanBase, add);
  protocol::EncodeCanWindow(windows[3], false, protocol::kDefaultCanBase, add);
  const std::string path = testing::WriteTemp("broken.log", log);
  LiveOptions options;
  options.locate.height_mm = site.plane_z_mm;
  CandumpFileSource source(path);
  const LiveRun r = RunPipeline(source, site, options);
  EXPECT_EQ(r.out, testing::DecodeThenLocate(path, true, site, options.locate));
  EXPECT_EQ(r.stats.fixes, 3u);
  EXPECT_EQ(r.stats.malformed_input, 1u);
  EXPECT_EQ(r.stats.frames.rejected, 2u);  // the bad line + the truncated window
  EXPECT_EQ(r.stats.frames.by_status[static_cast<size_t>(protocol::DecodeStatus::kTruncated)], 1u);
  EXPECT_NE(r.warn.find(path + ": line 11: not a CAN frame"), std::string::npos) << r.warn;
}

TEST(LivePipeline, MaxWindowsStopsInsideOneChunk) {
  const calib::Calibration site = Site(2);
  const std::string path =
      testing::WriteTemp("many.bin", testing::UartStream(testing::Config(2), testing::Windows(site, 8)));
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
  auto windows = testing::Windows(site, 4);
  windows[1].missing_samples = 512;
  windows[1].overruns_total = 2;
  windows[1].emitter[0].flags = kFlagOverrun;
  windows[2].dropped_frames = 3;
  windows[3].dropped_frames = 3;
  windows[3].emitter[1].id = 9;  // not in the stream config
  const std::string path = testing::WriteTemp("overrun.bin", testing::UartStream(testing::Config(2), windows));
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

TEST(LivePipeline, JoinedMidStreamDropsOnlyACutFirstPacket) {
  const calib::Calibration site = Site(2);
  const auto windows = testing::Windows(site, 3);
  const std::string config = testing::UartPacket(testing::Config(2));
  LiveOptions options;
  options.locate.height_mm = site.plane_z_mm;
  options.joined_mid_stream = true;
  {
    std::ostringstream out, warn;
    LivePipeline pipeline("tty", site, options, out, warn);
    const std::string bytes = config.substr(5) + config + testing::UartPacket(windows[0]);
    pipeline.TakeBytes(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    EXPECT_EQ(pipeline.stats().frames.rejected, 0u) << warn.str();
    EXPECT_EQ(pipeline.stats().skipped_bytes, config.size() - 6);
    EXPECT_EQ(pipeline.stats().fixes, 1u);
  }
  {  // joined exactly at a packet boundary: the first packet is good and kept
    std::ostringstream out, warn;
    LivePipeline pipeline("tty", site, options, out, warn);
    const std::string bytes = config + testing::UartPacketWithBadCrc(windows[0]) + testing::UartPacket(windows[1]);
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
    EXPECT_STREQ(e.what(), "/no/such/can.log: cannot open");
  }
}

}  // namespace
}  // namespace vlp::live
