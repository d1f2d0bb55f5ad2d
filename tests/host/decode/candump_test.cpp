// The candump parser against can-utils' id rule (issue 13, bug 3): 3 hex
// digits are a standard id, 8 an extended one, which the protocol (and
// SocketCanSource) ignore.
#include <gtest/gtest.h>

#include <sstream>

#include "firmware_stream.h"
#include "vlp/decode/candump.h"
#include "vlp/decode/stream_decode.h"

namespace vlp::decode {
namespace {

TEST(CandumpIds, ExtendedIdIsNotTheStandardOne) {
  protocol::CanFrame f;
  EXPECT_EQ(ParseCandumpLine("(1.000000) vcan0 00000141##01122", f), CandumpLine::kSkip);
  EXPECT_EQ(ParseCandumpLine("(1.000000) vcan0 00000110#0102030405060708", f), CandumpLine::kSkip);
  EXPECT_EQ(ParseCandumpLine("vcan0  00000110   [8]  01 02 03 04 05 06 07 08", f), CandumpLine::kSkip);
  EXPECT_EQ(ParseCandumpLine("(1.000000) vcan0 141##01122", f), CandumpLine::kFrame);
  EXPECT_EQ(f.id, 0x141u);
  EXPECT_EQ(ParseCandumpLine("vcan0  110   [1]  01", f), CandumpLine::kFrame);
  EXPECT_EQ(f.id, 0x110u);
}

TEST(CandumpIds, OtherWidthsAreMalformed) {
  protocol::CanFrame f;
  EXPECT_EQ(ParseCandumpLine("vcan0 0141#00", f), CandumpLine::kMalformed);
  EXPECT_EQ(ParseCandumpLine("vcan0 41#00", f), CandumpLine::kMalformed);
  EXPECT_EQ(ParseCandumpLine("vcan0 800#00", f), CandumpLine::kMalformed);        // > 0x7FF
  EXPECT_EQ(ParseCandumpLine("vcan0 20000000#00", f), CandumpLine::kMalformed);   // > 29 bits
  EXPECT_EQ(ParseCandumpLine("vcan0 0000000G#00", f), CandumpLine::kMalformed);
}

// A log with an extended-id copy of every frame decodes like the log without.
TEST(CandumpIds, ExtendedCopiesChangeNothing) {
  const auto wire = test_support::FirmwareFrames(true, 20);
  std::string with;
  for (const auto& w : wire) with += test_support::CandumpLine(w.frame, true) + test_support::CandumpLine(w.frame);
  std::istringstream a(test_support::CandumpLog(wire)), b(with);
  std::ostringstream out_a, out_b, warn;
  const DecodeStats s = DecodeCandumpLog(b, "x.log", out_b, warn);
  DecodeCandumpLog(a, "c.log", out_a, warn);
  EXPECT_EQ(out_b.str(), out_a.str());
  EXPECT_EQ(s.rejected, 0u);
  EXPECT_EQ(s.missing_frames, 0u);
  EXPECT_EQ(warn.str(), "");
}

}  // namespace
}  // namespace vlp::decode
