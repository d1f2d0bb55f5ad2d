#include "vlp/protocol/frame.h"

#include <gtest/gtest.h>

#include <vector>

#include "vlp/protocol/uart_link.h"

namespace vlp::protocol {
namespace {

WindowReport SampleWindow(uint8_t k) {
  WindowReport r;
  r.sequence = 0xBEEF;
  r.window_index = 123456789;
  r.overruns_total = 7;
  r.clipped_samples = 0x01020304;
  r.missing_samples = 512;
  r.dropped_frames = 3;
  r.num_emitters = k;
  for (uint8_t i = 0; i < k; ++i)
    r.emitter[i] = {static_cast<uint16_t>(100 + i), -4499999 + i, 4499999 - 3 * i,
                    0x00FEDCBAu + i, static_cast<int16_t>(-1234 + 500 * i),
                    static_cast<uint16_t>(i & 0xF)};
  return r;
}

StreamConfig SampleConfig(uint8_t k) {
  StreamConfig c;
  c.sequence = 9;
  c.sample_rate_hz = 1000000;
  c.window_samples = 10000;
  c.method = Method::kGoertzel;
  c.num_emitters = k;
  for (uint8_t i = 0; i < k; ++i) c.emitter[i] = {static_cast<uint16_t>(i + 1), 50000000u + 20000000u * i};
  return c;
}

void ExpectEqual(const WindowReport& a, const WindowReport& b) {
  EXPECT_EQ(a.sequence, b.sequence);
  EXPECT_EQ(a.window_index, b.window_index);
  EXPECT_EQ(a.overruns_total, b.overruns_total);
  EXPECT_EQ(a.clipped_samples, b.clipped_samples);
  EXPECT_EQ(a.missing_samples, b.missing_samples);
  EXPECT_EQ(a.dropped_frames, b.dropped_frames);
  ASSERT_EQ(a.num_emitters, b.num_emitters);
  for (size_t i = 0; i < a.num_emitters; ++i) {
    EXPECT_EQ(a.emitter[i].id, b.emitter[i].id);
    EXPECT_EQ(a.emitter[i].x_nm, b.emitter[i].x_nm);
    EXPECT_EQ(a.emitter[i].y_nm, b.emitter[i].y_nm);
    EXPECT_EQ(a.emitter[i].amplitude_q8, b.emitter[i].amplitude_q8);
    EXPECT_EQ(a.emitter[i].snr_cb, b.emitter[i].snr_cb);
    EXPECT_EQ(a.emitter[i].flags, b.emitter[i].flags);
  }
}

TEST(Frame, WindowRoundTripForEveryEmitterCount) {
  for (uint8_t k = 0; k <= kMaxEmitters; ++k) {
    const WindowReport r = SampleWindow(k);
    uint8_t buf[kMaxFrameBytes];
    const size_t n = EncodeWindowReport(r, buf, sizeof(buf));
    ASSERT_EQ(n, WindowFrameBytes(k));
    const DecodedFrame d = DecodeFrame(buf, n);
    ASSERT_EQ(d.status, DecodeStatus::kOk);
    ASSERT_EQ(d.type, MessageType::kWindowReport);
    ExpectEqual(d.window, r);
  }
}

TEST(Frame, ConfigRoundTrip) {
  const StreamConfig c = SampleConfig(8);
  uint8_t buf[kMaxFrameBytes];
  const size_t n = EncodeStreamConfig(c, buf, sizeof(buf));
  ASSERT_EQ(n, ConfigFrameBytes(8));
  const DecodedFrame d = DecodeFrame(buf, n);
  ASSERT_EQ(d.status, DecodeStatus::kOk);
  ASSERT_EQ(d.type, MessageType::kStreamConfig);
  EXPECT_EQ(d.config.sample_rate_hz, 1000000u);
  EXPECT_EQ(d.config.window_samples, 10000u);
  EXPECT_EQ(d.config.method, Method::kGoertzel);
  EXPECT_EQ(d.config.emitter[7].id, 8);
  EXPECT_EQ(d.config.emitter[7].frequency_mhz, 190000000u);
}

TEST(Frame, FixedPointFieldsCoverThePsd) {
  // int32 nm: 1 nm resolution (<= 0.01 um asked), +-2.1 m range.
  WindowReport r = SampleWindow(1);
  r.emitter[0].x_nm = INT32_MIN;
  r.emitter[0].y_nm = INT32_MAX;
  uint8_t buf[kMaxFrameBytes];
  const DecodedFrame d = DecodeFrame(buf, EncodeWindowReport(r, buf, sizeof(buf)));
  EXPECT_EQ(d.window.emitter[0].x_nm, INT32_MIN);
  EXPECT_EQ(d.window.emitter[0].y_nm, INT32_MAX);
}

TEST(Frame, CorruptedCrcIsRejected) {
  uint8_t buf[kMaxFrameBytes];
  const size_t n = EncodeWindowReport(SampleWindow(3), buf, sizeof(buf));
  for (size_t bit = 0; bit < n * 8; ++bit) {
    buf[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    EXPECT_EQ(DecodeFrame(buf, n).status, DecodeStatus::kBadCrc) << bit;
    buf[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
  }
}

TEST(Frame, TruncatedFramesAreRejected) {
  uint8_t buf[kMaxFrameBytes];
  const size_t n = EncodeWindowReport(SampleWindow(2), buf, sizeof(buf));
  for (size_t m = 0; m < n; ++m) {
    const DecodeStatus s = DecodeFrame(buf, m).status;
    EXPECT_NE(s, DecodeStatus::kOk) << m;
    if (m < kHeaderBytes + kCrcBytes) {
      EXPECT_EQ(s, DecodeStatus::kTruncated);
    }
  }
}

// Builds a frame with a valid CRC around arbitrary content.
std::vector<uint8_t> WithCrc(std::vector<uint8_t> body) {
  const uint16_t crc = Crc16(body.data(), body.size());
  body.push_back(static_cast<uint8_t>(crc));
  body.push_back(static_cast<uint8_t>(crc >> 8));
  return body;
}

TEST(Frame, ReasonCodesForWellFramedNonsense) {
  auto status = [](const std::vector<uint8_t>& f) { return DecodeFrame(f.data(), f.size()).status; };
  EXPECT_EQ(status(WithCrc({0x22, 0, 0, 0})), DecodeStatus::kBadVersion);
  EXPECT_EQ(status(WithCrc({0x17, 0, 0, 0})), DecodeStatus::kUnknownType);
  EXPECT_EQ(status(WithCrc({0x12, 9, 0, 0})), DecodeStatus::kTooManyEmitters);
  EXPECT_EQ(status(WithCrc({0x12, 1, 0, 0})), DecodeStatus::kLengthMismatch);
  std::vector<uint8_t> config(kConfigFixedBytes, 0);
  config[0] = 0x11;
  EXPECT_EQ(status(WithCrc(config)), DecodeStatus::kBadField);  // fs = 0
  std::vector<uint8_t> long_frame(kMaxFrameBytes + 1, 0);
  EXPECT_EQ(status(long_frame), DecodeStatus::kFrameTooLong);
}

TEST(UartLink, StreamResynchronisesAfterGarbage) {
  std::vector<uint8_t> stream = {0x55, 0x13, 0x00, 0x00};  // noise, then idle delimiters
  for (uint16_t s = 0; s < 3; ++s) {
    WindowReport r = SampleWindow(static_cast<uint8_t>(s + 1));
    r.sequence = s;
    uint8_t frame[kMaxFrameBytes];
    uint8_t packet[kMaxUartPacketBytes];
    const size_t n = EncodeWindowReport(r, frame, sizeof(frame));
    const size_t m = EncodeUartPacket(frame, n, packet, sizeof(packet));
    ASSERT_GT(m, n);
    stream.insert(stream.end(), packet, packet + m);
  }
  stream.push_back(0x01);  // a truncated tail
  UartDeframer deframer;
  std::vector<DecodedFrame> frames;
  deframer.Feed(stream.data(), stream.size(), [&](const DecodedFrame& d) { frames.push_back(d); });
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_NE(frames[0].status, DecodeStatus::kOk);
  for (uint16_t s = 0; s < 3; ++s) {
    ASSERT_EQ(frames[s + 1].status, DecodeStatus::kOk);
    EXPECT_EQ(frames[s + 1].window.sequence, s);
    EXPECT_EQ(frames[s + 1].window.num_emitters, s + 1);
  }
  EXPECT_EQ(deframer.pending(), 1u);
}

TEST(UartLink, OverlongPacketIsRejectedAndFollowingFrameKept) {
  std::vector<uint8_t> stream(kMaxUartPacketBytes + 10, 0x07);
  stream.push_back(0);
  uint8_t frame[kMaxFrameBytes];
  uint8_t packet[kMaxUartPacketBytes];
  const size_t n = EncodeStreamConfig(SampleConfig(2), frame, sizeof(frame));
  const size_t m = EncodeUartPacket(frame, n, packet, sizeof(packet));
  stream.insert(stream.end(), packet, packet + m);
  UartDeframer deframer;
  std::vector<DecodeStatus> statuses;
  deframer.Feed(stream.data(), stream.size(), [&](const DecodedFrame& d) { statuses.push_back(d.status); });
  ASSERT_EQ(statuses.size(), 2u);
  EXPECT_EQ(statuses[0], DecodeStatus::kFrameTooLong);
  EXPECT_EQ(statuses[1], DecodeStatus::kOk);
}

}  // namespace
}  // namespace vlp::protocol
