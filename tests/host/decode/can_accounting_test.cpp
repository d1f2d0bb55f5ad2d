// Regression tests of the CAN decoder's loss accounting (issue 13, bugs 1, 2
// and 4) on streams in the firmware's frame order.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "firmware_stream.h"
#include "vlp/decode/stream_decode.h"

namespace vlp::decode {
namespace {

using test_support::CandumpLog;
using test_support::FirmwareFrames;
using test_support::WireFrame;

struct Decoded {
  DecodeStats stats;
  std::string csv, warnings;
};

Decoded Decode(const std::string& log) {
  std::istringstream in(log);
  std::ostringstream out, warn;
  Decoded d;
  d.stats = DecodeCandumpLog(in, "c.log", out, warn);
  d.csv = out.str();
  d.warnings = warn.str();
  return d;
}

size_t Lines(const std::string& s) {
  size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

class CanAccounting : public ::testing::TestWithParam<bool> {};

// Bug 1: classic configs (no sequence number) were checked as sequence 0:
// "65519 frames missing" at each repetition.
TEST_P(CanAccounting, CompleteLogHasNoGaps) {
  const Decoded d = Decode(CandumpLog(FirmwareFrames(GetParam(), 119)));
  EXPECT_EQ(d.stats.missing_frames, 0u) << d.warnings;
  EXPECT_EQ(d.stats.configs, 8u);
  EXPECT_EQ(d.stats.windows, 119u);
  EXPECT_EQ(d.stats.rejected, 0u);
  EXPECT_EQ(d.stats.duplicates, 0u);
  EXPECT_EQ(d.warnings, "");
  EXPECT_EQ(Lines(d.csv), 1u + 3u * 119u);
}

// A whole window lost around a classic config still counts exactly its frames.
TEST_P(CanAccounting, LostWindowNextToAConfigIsOneFrame) {
  std::vector<WireFrame> wire = FirmwareFrames(GetParam(), 40);
  std::vector<WireFrame> kept;
  for (const WireFrame& w : wire)
    if (w.window != 15 && w.window != 33) kept.push_back(w);  // before config 16, after config 32
  const Decoded d = Decode(CandumpLog(kept));
  EXPECT_EQ(d.stats.missing_frames, 2u) << d.warnings;
  EXPECT_EQ(d.stats.windows, 38u);
  EXPECT_EQ(d.stats.rejected, 0u);
}

// Bug 4: a window sent twice was printed twice ("65535 frames missing").
TEST_P(CanAccounting, WindowSentTwiceIsPrintedOnce) {
  std::vector<WireFrame> wire = FirmwareFrames(GetParam(), 20);
  std::vector<WireFrame> doubled;
  for (size_t i = 0; i < wire.size(); ++i) {
    doubled.push_back(wire[i]);
    const bool last_of_5 = wire[i].window == 5 && (i + 1 == wire.size() || wire[i + 1].window != 5);
    if (last_of_5)
      for (const WireFrame& w : wire)
        if (w.window == 5) doubled.push_back(w);
  }
  const Decoded once = Decode(CandumpLog(wire));
  const Decoded d = Decode(CandumpLog(doubled));
  EXPECT_EQ(d.csv, once.csv);
  EXPECT_EQ(d.stats.duplicates, 1u);
  EXPECT_EQ(d.stats.missing_frames, 0u);
  EXPECT_EQ(d.stats.windows, 20u);
  EXPECT_NE(d.warnings.find("window report with sequence 6 received twice, skipped"), std::string::npos)
      << d.warnings;
}

INSTANTIATE_TEST_SUITE_P(ClassicAndFd, CanAccounting, ::testing::Values(false, true));

// Bug 2: losing one classic ConfigEmitter frame cleared the config the next
// 16 windows took their emitter ids from.
TEST(CanAccountingClassic, LostConfigEmitterKeepsThePreviousConfig) {
  std::vector<WireFrame> wire = FirmwareFrames(false, 40);
  std::vector<WireFrame> kept;
  int config_emitters = 0;
  for (const WireFrame& w : wire) {
    const bool config_emitter = w.frame.id == protocol::kDefaultCanBase + protocol::kCanConfigEmitter;
    if (config_emitter && ++config_emitters == 5) continue;  // slot 1 of the second config (before window 16)
    kept.push_back(w);
  }
  const Decoded full = Decode(CandumpLog(wire));
  const Decoded d = Decode(CandumpLog(kept));
  EXPECT_EQ(d.csv, full.csv) << d.warnings;
  EXPECT_EQ(d.stats.windows, 40u);
  EXPECT_EQ(d.stats.configs, 2u);
  EXPECT_EQ(d.stats.rejected, 1u);  // the cut description, once
  EXPECT_EQ(d.stats.by_status[static_cast<size_t>(protocol::DecodeStatus::kTruncated)], 1u);
  EXPECT_EQ(d.stats.missing_frames, 1u);  // its sequence number
  EXPECT_EQ(d.warnings.find("does not list"), std::string::npos) << d.warnings;
}

// A lost classic Config frame: its ConfigEmitter frames are one rejected
// description, not one per slot; windows keep the previous description.
TEST(CanAccountingClassic, LostConfigFrameIsOneRejection) {
  std::vector<WireFrame> wire = FirmwareFrames(false, 40);
  std::vector<WireFrame> kept;
  int configs = 0;
  for (const WireFrame& w : wire) {
    if (w.frame.id == protocol::kDefaultCanBase + protocol::kCanConfig && ++configs == 2) continue;
    kept.push_back(w);
  }
  const Decoded full = Decode(CandumpLog(wire));
  const Decoded d = Decode(CandumpLog(kept));
  EXPECT_EQ(d.csv, full.csv) << d.warnings;
  EXPECT_EQ(d.stats.rejected, 1u);
  EXPECT_EQ(d.stats.missing_frames, 1u);
}

// Joining mid-stream: ConfigEmitter frames of a description whose Config
// frame came before the log started are not a loss.
TEST(CanAccountingClassic, JoinedInsideAConfigIsNotALoss) {
  std::vector<WireFrame> wire = FirmwareFrames(false, 20);
  wire.erase(wire.begin());  // the first Config frame
  const Decoded d = Decode(CandumpLog(wire));
  EXPECT_EQ(d.stats.rejected, 0u) << d.warnings;
  EXPECT_EQ(d.stats.before_config, 16u);  // windows 0..15, before the config of window 16
  EXPECT_EQ(d.stats.windows, 4u);
  EXPECT_EQ(d.stats.missing_frames, 0u);
}

// A sequence stepping back (the firmware restarted) is no gap of ~65000 frames.
TEST(CanAccountingFd, RestartIsNotAGap) {
  std::vector<WireFrame> wire = FirmwareFrames(true, 30);
  const std::vector<WireFrame> again = FirmwareFrames(true, 10);
  wire.insert(wire.end(), again.begin(), again.end());
  const Decoded d = Decode(CandumpLog(wire));
  EXPECT_EQ(d.stats.missing_frames, 0u);
  EXPECT_EQ(d.stats.restarts, 1u);
  EXPECT_EQ(d.stats.windows, 40u);
  EXPECT_NE(d.warnings.find("sequence went back from 31 to 0"), std::string::npos) << d.warnings;
}

}  // namespace
}  // namespace vlp::decode
