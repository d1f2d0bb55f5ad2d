#include "vlp/protocol/crc16.h"

#include <gtest/gtest.h>

namespace vlp::protocol {
namespace {

TEST(Crc16, CcittFalseCheckValue) {
  const uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(Crc16(check, sizeof(check)), 0x29B1);
  EXPECT_EQ(Crc16(check, 0), 0xFFFF);
}

TEST(Crc16, UpdateInPiecesEqualsWhole) {
  uint8_t data[100];
  for (int i = 0; i < 100; ++i) data[i] = static_cast<uint8_t>(i * 37 + 11);
  EXPECT_EQ(Crc16Update(Crc16(data, 40), data + 40, 60), Crc16(data, 100));
}

TEST(Crc16, DetectsEverySingleBitFlip) {
  uint8_t data[64];
  for (int i = 0; i < 64; ++i) data[i] = static_cast<uint8_t>(i);
  const uint16_t good = Crc16(data, sizeof(data));
  for (int bit = 0; bit < 64 * 8; ++bit) {
    data[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    EXPECT_NE(Crc16(data, sizeof(data)), good) << bit;
    data[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
  }
}

}  // namespace
}  // namespace vlp::protocol
