#include "wav_header.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace vlp::firmware {
namespace {

std::vector<uint8_t> Header(uint16_t format, uint16_t channels, uint16_t bits, bool extra_chunk) {
  std::vector<uint8_t> h;
  auto put = [&](const void* p, size_t n) { h.insert(h.end(), (const uint8_t*)p, (const uint8_t*)p + n); };
  auto u16 = [&](uint16_t v) { put(&v, 2); };
  auto u32 = [&](uint32_t v) { put(&v, 4); };
  put("RIFF", 4), u32(0), put("WAVE", 4);
  put("fmt ", 4), u32(16), u16(format), u16(channels), u32(48000), u32(0), u16(8), u16(bits);
  if (extra_chunk) put("LIST", 4), u32(3), put("abc\0", 4);  // odd size, padded
  put("data", 4), u32(800);
  return h;
}

TEST(WavHeader, FindsDataAfterOtherChunks) {
  for (bool extra : {false, true}) {
    const auto h = Header(1, 4, 16, extra);
    WavLayout w;
    ASSERT_EQ(ParseWavHeader(h.data(), h.size(), w), nullptr);
    EXPECT_EQ(w.sample_rate_hz, 48000u);
    EXPECT_EQ(w.data_offset, h.size());
    EXPECT_EQ(w.data_bytes, 800u);
  }
}

TEST(WavHeader, RejectsWrongFormats) {
  WavLayout w;
  auto h = Header(3, 4, 16, false);
  EXPECT_STREQ(ParseWavHeader(h.data(), h.size(), w), "capture: not integer PCM (format 1)");
  h = Header(1, 2, 16, false);
  EXPECT_STREQ(ParseWavHeader(h.data(), h.size(), w), "capture: needs 4 channels (X1 X2 Y1 Y2)");
  h = Header(1, 4, 24, false);
  EXPECT_STREQ(ParseWavHeader(h.data(), h.size(), w), "capture: needs 16-bit samples");
  h = Header(1, 4, 16, false);
  EXPECT_NE(ParseWavHeader(h.data(), 20, w), nullptr);
  h[0] = 'X';
  EXPECT_STREQ(ParseWavHeader(h.data(), h.size(), w), "capture: not a RIFF/WAVE file");
}

}  // namespace
}  // namespace vlp::firmware
