// The receiver over a DMA ring: overruns keep windows aligned and flagged,
// and the ring path gives the same measurements as a plain buffer.
#include "vlp/receiver/receiver.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "support/demod_test_util.h"
#include "support/test_signal.h"
#include "vlp/demod/goertzel_bank.h"
#include "vlp/demod/iq_demodulator_bank.h"

namespace vlp {
namespace {

constexpr size_t kBlock = 500;
using Ring = SampleRing<kBlock, 2>;

ReceiverConfig MakeConfig() {
  ReceiverConfig cfg;
  cfg.bank = test_support::MakeBankConfig({50000, 70000}, 1e6, 2000);
  cfg.bank.clip_low = -2048;
  cfg.bank.clip_high = 2047;
  return cfg;
}

std::vector<AdcFrame> Signal(size_t n) {
  test_support::SignalSpec s;
  test_support::Tone a, b;
  a.frequency_hz = 50000;
  b.frequency_hz = 70000;
  const double wa[4] = {400, 100, 200, 200}, wb[4] = {200, 200, 100, 400};
  std::memcpy(a.amplitude, wa, sizeof wa);
  std::memcpy(b.amplitude, wb, sizeof wb);
  s.tones = {a, b};
  s.noise_rms = 2;
  return test_support::MakeSignal(s, n);
}

bool SameMeasurement(const Measurement& a, const Measurement& b) {
  if (a.window_index != b.window_index || a.num_emitters != b.num_emitters) return false;
  for (size_t k = 0; k < a.num_emitters; ++k) {
    const auto &x = a.emitter[k], &y = b.emitter[k];
    if (x.x_nm != y.x_nm || x.y_nm != y.y_nm || x.amplitude_q8 != y.amplitude_q8 ||
        x.snr_cb != y.snr_cb || x.flags != y.flags)
      return false;
  }
  return true;
}

template <class Bank>
class ReceiverTest : public ::testing::Test {};
using Banks = ::testing::Types<demod::IqDemodulatorBank, demod::GoertzelBank>;
TYPED_TEST_SUITE(ReceiverTest, Banks);

TYPED_TEST(ReceiverTest, RingPathEqualsBufferPath) {
  const auto frames = Signal(20 * kBlock);
  std::vector<Measurement> direct, via_ring;
  auto plain = std::make_unique<Receiver<TypeParam>>(MakeConfig());
  plain->Process(frames.data(), frames.size(), [&](const Measurement& m) { direct.push_back(m); });
  auto rx = std::make_unique<Receiver<TypeParam>>(MakeConfig());
  auto ring = std::make_unique<Ring>();
  for (size_t b = 0; b < 20; ++b) {
    std::memcpy(ring->ProducerBlock(), frames.data() + b * kBlock, kBlock * sizeof(AdcFrame));
    ring->OnBlockComplete();
    rx->Drain(*ring, [&](const Measurement& m) { via_ring.push_back(m); });
  }
  ASSERT_EQ(direct.size(), 5u);
  ASSERT_EQ(via_ring.size(), direct.size());
  for (size_t i = 0; i < direct.size(); ++i) {
    EXPECT_TRUE(SameMeasurement(direct[i], via_ring[i]))
        << i << ": " << direct[i].emitter[0].x_nm << " vs " << via_ring[i].emitter[0].x_nm << ", flags "
        << direct[i].emitter[0].flags << " vs " << via_ring[i].emitter[0].flags;
  }
  // Spot positions: emitter 1 leans to X1 (-,-), emitter 2 to Y2 (-,+).
  EXPECT_LT(direct[0].emitter[0].x_nm, 0);
  EXPECT_LT(direct[0].emitter[0].y_nm, 0);
  EXPECT_LT(direct[0].emitter[1].x_nm, 0);
  EXPECT_GT(direct[0].emitter[1].y_nm, 0);
  EXPECT_EQ(direct[0].emitter[0].flags, 0);
}

TYPED_TEST(ReceiverTest, OverrunIsCountedFlaggedAndTimeStaysAligned) {
  const auto frames = Signal(40 * kBlock);
  auto rx = std::make_unique<Receiver<TypeParam>>(MakeConfig());
  auto ring = std::make_unique<Ring>();
  std::vector<Measurement> out;
  auto sink = [&](const Measurement& m) { out.push_back(m); };
  for (size_t b = 0; b < 40; ++b) {
    std::memcpy(ring->ProducerBlock(), frames.data() + b * kBlock, kBlock * sizeof(AdcFrame));
    ring->OnBlockComplete();
    // The main loop stalls while blocks 10..14 arrive; when it drains after
    // block 15, blocks 10..14 have been overwritten.
    if (b < 10 || b > 14) rx->Drain(*ring, sink);
  }
  EXPECT_EQ(ring->overruns(), 5u);
  EXPECT_EQ(rx->overruns_total(), 5u);
  ASSERT_EQ(out.size(), 10u);  // 40 blocks = 10 windows of 2000, none lost
  for (size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i].window_index, i);
    // Window 2 = blocks 8..11 (10, 11 lost), window 3 = blocks 12..15 (12..14 lost).
    const uint32_t missing = i == 2 ? 2 * kBlock : (i == 3 ? 3 * kBlock : 0);
    EXPECT_EQ((out[i].emitter[0].flags & kFlagOverrun) != 0, missing > 0) << i;
    EXPECT_EQ(out[i].missing_samples, missing) << i;
  }
  // Processing went on: the windows after the stall are clean and good.
  EXPECT_EQ(out[9].emitter[0].flags, 0);
  EXPECT_EQ(out[9].overruns_total, 5u);
}

TYPED_TEST(ReceiverTest, ClippedSamplesAreCountedAndFlagged) {
  auto frames = Signal(4000);
  frames[2500].ch[kY1] = 2047;  // one sample at the 12-bit rail in window 1
  std::vector<Measurement> out;
  auto rx = std::make_unique<Receiver<TypeParam>>(MakeConfig());
  rx->Process(frames.data(), frames.size(), [&](const Measurement& m) { out.push_back(m); });
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].clipped_samples, 0u);
  EXPECT_EQ(out[1].clipped_samples, 1u);
  EXPECT_EQ(out[0].emitter[1].flags & kFlagClipped, 0);
  EXPECT_NE(out[1].emitter[1].flags & kFlagClipped, 0);
}

// Two spots through the whole chain on the default 9 mm PSD: emitter 1 at
// x = 6 mm (off the PSD: two anodes see the tone in antiphase, eqs. (1)-(2)
// beyond 1), emitter 2 at x = 4.4 mm (inside). Anode weights are the
// pin-cushion split (1 +- 2x/L)/4 at y = 0, times 1200 LSB.
TYPED_TEST(ReceiverTest, SpotOffThePsdIsFlagged) {
  test_support::SignalSpec s;
  test_support::Tone a, b;
  a.frequency_hz = 50000;
  b.frequency_hz = 70000;
  const double u_off = 2 * 6.0 / 9.0, u_in = 2 * 4.4 / 9.0;
  const double w_off[4] = {300 * (1 - u_off), 300 * (1 + u_off), 300 * (1 + u_off), 300 * (1 - u_off)};
  const double w_in[4] = {300 * (1 - u_in), 300 * (1 + u_in), 300 * (1 + u_in), 300 * (1 - u_in)};
  std::memcpy(a.amplitude, w_off, sizeof w_off);
  std::memcpy(b.amplitude, w_in, sizeof w_in);
  s.tones = {a, b};
  s.noise_rms = 2;
  const auto frames = test_support::MakeSignal(s, 4000);
  std::vector<Measurement> out;
  auto rx = std::make_unique<Receiver<TypeParam>>(MakeConfig());
  rx->Process(frames.data(), frames.size(), [&](const Measurement& m) { out.push_back(m); });
  ASSERT_EQ(out.size(), 2u);
  for (const Measurement& m : out) {
    EXPECT_EQ(m.emitter[0].flags, kFlagOffPsd);
    EXPECT_NEAR(m.emitter[0].x_nm, 6000000, 20000);
    EXPECT_EQ(m.emitter[1].flags, 0);
    EXPECT_NEAR(m.emitter[1].x_nm, 4400000, 20000);
  }
}

}  // namespace
}  // namespace vlp
