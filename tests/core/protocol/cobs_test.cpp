#include "vlp/protocol/cobs.h"

#include <gtest/gtest.h>

#include <vector>

namespace vlp::protocol {
namespace {

std::vector<uint8_t> Encode(const std::vector<uint8_t>& in) {
  std::vector<uint8_t> out(CobsMaxEncodedSize(in.size()));
  const size_t n = CobsEncode(in.data(), in.size(), out.data(), out.size());
  EXPECT_GT(n, 0u);
  out.resize(n);
  return out;
}

std::vector<uint8_t> Decode(const std::vector<uint8_t>& in, CobsStatus expect = CobsStatus::kOk) {
  std::vector<uint8_t> out(in.size() + 1);
  const CobsResult r = CobsDecode(in.data(), in.size(), out.data(), out.size());
  EXPECT_EQ(r.status, expect);
  out.resize(r.size);
  return out;
}

// The examples of the COBS paper / Wikipedia.
TEST(Cobs, KnownEncodings) {
  EXPECT_EQ(Encode({}), (std::vector<uint8_t>{0x01}));
  EXPECT_EQ(Encode({0x00}), (std::vector<uint8_t>{0x01, 0x01}));
  EXPECT_EQ(Encode({0x00, 0x00}), (std::vector<uint8_t>{0x01, 0x01, 0x01}));
  EXPECT_EQ(Encode({0x11, 0x22, 0x00, 0x33}), (std::vector<uint8_t>{0x03, 0x11, 0x22, 0x02, 0x33}));
  EXPECT_EQ(Encode({0x11, 0x00, 0x00, 0x00}), (std::vector<uint8_t>{0x02, 0x11, 0x01, 0x01, 0x01}));
}

TEST(Cobs, BlockBoundaries) {
  for (size_t n : {253u, 254u, 255u, 508u, 509u}) {
    std::vector<uint8_t> in(n);
    for (size_t i = 0; i < n; ++i) in[i] = static_cast<uint8_t>(1 + i % 255);
    const auto enc = Encode(in);
    EXPECT_LE(enc.size(), CobsMaxEncodedSize(n));
    for (uint8_t b : enc) EXPECT_NE(b, 0);
    EXPECT_EQ(Decode(enc), in) << n;
  }
  // 254 non-zero bytes: one full block, no trailing code byte.
  std::vector<uint8_t> full(254, 0x42);
  EXPECT_EQ(Encode(full).size(), 255u);
  EXPECT_EQ(Encode(full)[0], 0xFF);
}

TEST(Cobs, RoundTripWithZerosEverywhere) {
  uint32_t seed = 12345;
  for (size_t n = 0; n < 600; n += 7) {
    std::vector<uint8_t> in(n);
    for (auto& b : in) {
      seed = seed * 1664525u + 1013904223u;
      b = (seed >> 24) < 40 ? 0 : static_cast<uint8_t>(seed >> 16);
    }
    EXPECT_EQ(Decode(Encode(in)), in) << n;
  }
}

TEST(Cobs, RejectsMalformed) {
  Decode({}, CobsStatus::kEmpty);
  Decode({0x03, 0x11, 0x00}, CobsStatus::kZeroInFrame);
  Decode({0x00}, CobsStatus::kZeroInFrame);
  Decode({0x05, 0x11, 0x22}, CobsStatus::kCodeOverrun);
  uint8_t out[2];
  const uint8_t in[] = {0x04, 0x11, 0x22, 0x33};
  EXPECT_EQ(CobsDecode(in, sizeof(in), out, sizeof(out)).status, CobsStatus::kOutputTooSmall);
}

TEST(Cobs, EncodeReportsSmallOutput) {
  const uint8_t in[] = {1, 2, 3, 0, 4};
  uint8_t out[4];
  EXPECT_EQ(CobsEncode(in, sizeof(in), out, sizeof(out)), 0u);
}

}  // namespace
}  // namespace vlp::protocol
