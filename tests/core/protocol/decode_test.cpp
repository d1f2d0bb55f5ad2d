#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "vlp/common/error.h"
#include "vlp/decode/candump.h"
#include "vlp/decode/stream_decode.h"
#include "vlp/protocol/can_mapping.h"
#include "vlp/protocol/uart_link.h"

namespace vlp::decode {
namespace {

using namespace vlp::protocol;

StreamConfig Config() {
  StreamConfig c;
  c.sequence = 0;
  c.sample_rate_hz = 1000000;
  c.window_samples = 1000;
  c.num_emitters = 2;
  c.emitter[0] = {1, 50000000};
  c.emitter[1] = {7, 70000500};
  return c;
}

WindowReport Window(uint16_t seq) {
  WindowReport r;
  r.sequence = seq;
  r.window_index = 3;
  r.overruns_total = 4;
  r.num_emitters = 2;
  r.emitter[0] = {1, 1234567, -89, 256 * 1000 + 1, 4567, 0};
  r.emitter[1] = {7, -4500000, 4500000, 3, -5, kFlagLowSignal | kFlagOverrun};
  return r;
}

void AppendPacket(std::string& s, const uint8_t* frame, size_t n) {
  uint8_t packet[kMaxUartPacketBytes];
  const size_t m = EncodeUartPacket(frame, n, packet, sizeof(packet));
  s.append(reinterpret_cast<const char*>(packet), m);
}

const char* kExpected =
    "window,t_s,emitter,frequency_hz,x_mm,y_mm,amplitude,snr_db,flags,first_sample,clipped_samples,"
    "missing_samples,overruns_total\n"
    "3,0.003000000,1,50000.000,1.234567,-0.000089,1000.00390625,45.67,0,3000,0,0,4\n"
    "3,0.003000000,7,70000.500,-4.500000,4.500000,0.01171875,-0.05,6,3000,0,0,4\n";

TEST(DecodeUart, StreamToReplayCsv) {
  std::string bytes;
  uint8_t frame[kMaxFrameBytes];
  AppendPacket(bytes, frame, EncodeStreamConfig(Config(), frame, sizeof(frame)));
  AppendPacket(bytes, frame, EncodeWindowReport(Window(1), frame, sizeof(frame)));
  std::istringstream in(bytes);
  std::ostringstream out, warn;
  const DecodeStats s = DecodeUartStream(in, "s.bin", out, warn);
  EXPECT_EQ(out.str(), kExpected);
  EXPECT_EQ(s.windows, 1u);
  EXPECT_EQ(s.rejected, 0u);
  EXPECT_EQ(warn.str(), "");
}

TEST(DecodeUart, CorruptFrameIsReportedAndGoodOnesKept) {
  std::string bytes;
  uint8_t frame[kMaxFrameBytes];
  AppendPacket(bytes, frame, EncodeStreamConfig(Config(), frame, sizeof(frame)));
  size_t n = EncodeWindowReport(Window(1), frame, sizeof(frame));
  frame[10] ^= 0x40;
  AppendPacket(bytes, frame, n);
  n = EncodeWindowReport(Window(3), frame, sizeof(frame));
  AppendPacket(bytes, frame, n);
  std::istringstream in(bytes);
  std::ostringstream out, warn;
  const DecodeStats s = DecodeUartStream(in, "s.bin", out, warn);
  EXPECT_EQ(out.str(), kExpected);
  EXPECT_EQ(s.rejected, 1u);
  EXPECT_EQ(s.by_status[static_cast<size_t>(DecodeStatus::kBadCrc)], 1u);
  EXPECT_EQ(s.missing_frames, 2u);  // sequence 0 -> 3 (1 rejected, 2 never sent)
  EXPECT_NE(warn.str().find("s.bin: frame ending at byte"), std::string::npos);
  EXPECT_NE(warn.str().find("CRC mismatch"), std::string::npos);
}

TEST(DecodeUart, UnknownEmitterIsAnError) {
  std::string bytes;
  uint8_t frame[kMaxFrameBytes];
  AppendPacket(bytes, frame, EncodeStreamConfig(Config(), frame, sizeof(frame)));
  WindowReport w = Window(1);
  w.emitter[1].id = 99;
  AppendPacket(bytes, frame, EncodeWindowReport(w, frame, sizeof(frame)));
  std::istringstream in(bytes);
  std::ostringstream out, warn;
  EXPECT_THROW(DecodeUartStream(in, "s.bin", out, warn), vlp::Error);
}

TEST(Candump, ParsesLogAndListingFormats) {
  CanFrame f;
  ASSERT_EQ(ParseCandumpLine("(1700000000.000100) can0 110#0102030405060708", f), CandumpLine::kFrame);
  EXPECT_EQ(f.id, 0x110u);
  EXPECT_EQ(f.size, 8);
  EXPECT_FALSE(f.fd);
  EXPECT_EQ(f.data[7], 0x08);
  ASSERT_EQ(ParseCandumpLine("can1 141##1AABB", f), CandumpLine::kFrame);
  EXPECT_TRUE(f.fd);
  EXPECT_EQ(f.size, 2);
  EXPECT_EQ(f.data[1], 0xBB);
  ASSERT_EQ(ParseCandumpLine("  can0  120   [3]  DE AD 01", f), CandumpLine::kFrame);
  EXPECT_EQ(f.id, 0x120u);
  EXPECT_EQ(f.size, 3);
  EXPECT_EQ(ParseCandumpLine("", f), CandumpLine::kSkip);
  EXPECT_EQ(ParseCandumpLine("can0 123#R", f), CandumpLine::kSkip);
  EXPECT_EQ(ParseCandumpLine("can0 12G#00", f), CandumpLine::kMalformed);
  EXPECT_EQ(ParseCandumpLine("can0 123#123", f), CandumpLine::kMalformed);
  EXPECT_EQ(ParseCandumpLine("can0 123#000102030405060708", f), CandumpLine::kMalformed);
  EXPECT_EQ(ParseCandumpLine("can0 120 [4] DE AD", f), CandumpLine::kMalformed);
}

std::string ToCandump(const CanFrame& f) {
  char id[16];
  std::snprintf(id, sizeof(id), "%03X", f.id);
  std::string line = std::string("(0.000000) can0 ") + id + (f.fd ? "##0" : "#");
  for (size_t i = 0; i < f.size; ++i) {
    char b[4];
    std::snprintf(b, sizeof(b), "%02X", f.data[i]);
    line += b;
  }
  return line + "\n";
}

TEST(DecodeCandump, ClassicAndFdGiveTheUartCsv) {
  for (bool fd : {false, true}) {
    std::string log;
    auto add = [&](const CanFrame& f) { log += ToCandump(f); };
    EncodeCanConfig(Config(), fd, kDefaultCanBase, add);
    EncodeCanWindow(Window(1), fd, kDefaultCanBase, add);
    std::istringstream in(log);
    std::ostringstream out, warn;
    const DecodeStats s = DecodeCandumpLog(in, "c.log", out, warn);
    EXPECT_EQ(out.str(), kExpected) << fd;
    EXPECT_EQ(s.rejected, 0u);
  }
}

}  // namespace
}  // namespace vlp::decode
