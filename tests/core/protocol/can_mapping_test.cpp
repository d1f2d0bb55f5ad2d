#include "vlp/protocol/can_mapping.h"

#include <gtest/gtest.h>

#include <vector>

namespace vlp::protocol {
namespace {

WindowReport Window(uint8_t k, uint16_t seq) {
  WindowReport r;
  r.sequence = seq;
  r.window_index = 42 + seq;
  r.overruns_total = 2;
  r.clipped_samples = 17;
  r.missing_samples = 256;
  r.dropped_frames = 1;
  r.num_emitters = k;
  for (uint8_t i = 0; i < k; ++i)
    r.emitter[i] = {static_cast<uint16_t>(i + 1), -1000000 * i - 7, 333333 * i, 5000u * (i + 1),
                    static_cast<int16_t>(6000 - i), static_cast<uint16_t>(i % 4)};
  return r;
}

StreamConfig Config(uint8_t k) {
  StreamConfig c;
  c.sample_rate_hz = 1000000;
  c.window_samples = 1000;
  c.num_emitters = k;
  for (uint8_t i = 0; i < k; ++i) c.emitter[i] = {static_cast<uint16_t>(i + 1), 50000000u + 10000000u * i};
  return c;
}

std::vector<DecodedFrame> RoundTrip(bool fd, uint8_t k, std::vector<CanFrame>* wire = nullptr) {
  std::vector<CanFrame> frames;
  auto push = [&](const CanFrame& f) { frames.push_back(f); };
  EncodeCanConfig(Config(k), fd, kDefaultCanBase, push);
  EncodeCanWindow(Window(k, 5), fd, kDefaultCanBase, push);
  EncodeCanWindow(Window(k, 6), fd, kDefaultCanBase, push);
  if (wire) *wire = frames;
  for (const CanFrame& f : frames) EXPECT_LE(f.size, fd ? 64 : 8);
  CanAssembler a;
  std::vector<DecodedFrame> out;
  for (const CanFrame& f : frames) a.Feed(f, [&](const DecodedFrame& d) { out.push_back(d); });
  a.Finish([&](const DecodedFrame& d) { out.push_back(d); });
  return out;
}

class CanRoundTrip : public ::testing::TestWithParam<bool> {};

TEST_P(CanRoundTrip, EveryEmitterCount) {
  for (uint8_t k = 1; k <= kMaxEmitters; ++k) {
    const auto out = RoundTrip(GetParam(), k);
    ASSERT_EQ(out.size(), 3u) << int(k);
    ASSERT_EQ(out[0].status, DecodeStatus::kOk);
    EXPECT_EQ(out[0].config.window_samples, 1000u);
    EXPECT_EQ(out[0].config.emitter[k - 1].frequency_mhz, 50000000u + 10000000u * (k - 1));
    for (int w = 0; w < 2; ++w) {
      const DecodedFrame& d = out[1 + w];
      ASSERT_EQ(d.status, DecodeStatus::kOk);
      const WindowReport want = Window(k, static_cast<uint16_t>(5 + w));
      EXPECT_EQ(d.window.window_index, want.window_index);
      EXPECT_EQ(d.window.overruns_total, 2u);
      EXPECT_EQ(d.window.missing_samples, 256u);
      EXPECT_EQ(d.window.dropped_frames, 1u);
      ASSERT_EQ(d.window.num_emitters, k);
      for (uint8_t i = 0; i < k; ++i) {
        EXPECT_EQ(d.window.emitter[i].id, want.emitter[i].id);
        EXPECT_EQ(d.window.emitter[i].x_nm, want.emitter[i].x_nm);
        EXPECT_EQ(d.window.emitter[i].y_nm, want.emitter[i].y_nm);
        EXPECT_EQ(d.window.emitter[i].amplitude_q8, want.emitter[i].amplitude_q8);
        EXPECT_EQ(d.window.emitter[i].snr_cb, want.emitter[i].snr_cb);
        EXPECT_EQ(d.window.emitter[i].flags, want.emitter[i].flags);
      }
    }
  }
}

TEST_P(CanRoundTrip, LostFrameMakesTheWindowTruncated) {
  std::vector<CanFrame> wire;
  RoundTrip(GetParam(), 4, &wire);
  // Drop the last frame of the first window (just before the second window's header).
  const uint32_t header = kDefaultCanBase + (GetParam() ? kCanFdWindow : kCanWindow);
  size_t second = 0;
  for (size_t i = 0, seen = 0; i < wire.size(); ++i)
    if (wire[i].id == header && ++seen == 2) second = i;
  ASSERT_GT(second, 0u);
  wire.erase(wire.begin() + static_cast<long>(second) - 1);
  CanAssembler a;
  std::vector<DecodeStatus> statuses;
  for (const CanFrame& f : wire) a.Feed(f, [&](const DecodedFrame& d) { statuses.push_back(d.status); });
  ASSERT_EQ(statuses.size(), 3u);
  EXPECT_EQ(statuses[0], DecodeStatus::kOk);
  EXPECT_EQ(statuses[1], DecodeStatus::kTruncated);
  EXPECT_EQ(statuses[2], DecodeStatus::kOk);
}

INSTANTIATE_TEST_SUITE_P(ClassicAndFd, CanRoundTrip, ::testing::Values(false, true));

TEST(CanMapping, ClassicFramesPerWindow) {
  std::vector<CanFrame> frames;
  EncodeCanWindow(Window(8, 1), false, kDefaultCanBase, [&](const CanFrame& f) { frames.push_back(f); });
  EXPECT_EQ(frames.size(), 3u + 2u * 8u);
  frames.clear();
  EncodeCanWindow(Window(8, 1), true, kDefaultCanBase, [&](const CanFrame& f) { frames.push_back(f); });
  EXPECT_EQ(frames.size(), 4u);  // header + 3 + 3 + 2 emitters
}

// Every FD frame has the length firmware/can/vlp.dbc declares (issue 13, bug
// 6: a config with K < 8 and a last FdEmitters frame with < 3 records were
// sent shorter, which DBC clients reject).
TEST(CanMapping, FdFramesHaveTheDbcLengths) {
  for (uint8_t k = 0; k <= kMaxEmitters; ++k) {
    std::vector<CanFrame> frames;
    auto push = [&](const CanFrame& f) { frames.push_back(f); };
    EncodeCanConfig(Config(k), true, kDefaultCanBase, push);
    EncodeCanWindow(Window(k, 1), true, kDefaultCanBase, push);
    for (const CanFrame& f : frames) {
      const uint32_t off = f.id - kDefaultCanBase;
      EXPECT_EQ(f.size, off == kCanFdWindow ? 24 : 64) << int(k) << " id " << f.id;
    }
  }
}

}  // namespace
}  // namespace vlp::protocol
