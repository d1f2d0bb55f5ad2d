#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "vlp/capture/open_capture.h"
#include "vlp/capture/wav_reader.h"
#include "vlp/capture/wav_writer.h"
#include "vlp/common/error.h"
#include "support/temp_path.h"
#include "wav_bytes.h"

namespace vlp::capture {
namespace {

using test_support::TempPath;

TEST(WavRoundTrip, WriterOutputReadsBackBitExact) {
  const std::string path = TempPath("round_trip.wav");
  std::vector<int16_t> samples;
  const size_t frames = 5003;
  for (size_t t = 0; t < frames * 4; ++t)
    samples.push_back(static_cast<int16_t>((t * 7919u) % 65536u - 32768));
  {
    WavWriter w(path, 1000000, 4);
    w.Write(samples.data(), 3000);  // two calls: sizes must add up
    w.Write(samples.data() + 3000 * 4, frames - 3000);
    EXPECT_EQ(w.frames_written(), frames);
  }  // destructor closes
  EXPECT_EQ(std::filesystem::file_size(path), 44 + frames * 8);
  auto r = OpenCapture(path);
  EXPECT_EQ(r->sample_rate_hz(), 1000000.0);
  EXPECT_EQ(r->total_frames(), std::optional<uint64_t>(frames));
  std::vector<AdcFrame> got(frames + 10);
  size_t n = 0;
  while (size_t k = r->Read(got.data() + n, 1000)) n += k;  // odd block size: crosses frames
  ASSERT_EQ(n, frames);
  for (size_t t = 0; t < frames; ++t)
    for (size_t c = 0; c < 4; ++c) ASSERT_EQ(got[t].ch[c], samples[t * 4 + c]) << t << " " << c;
  EXPECT_EQ(r->clamped_samples(), 0u);
  std::filesystem::remove(path);
}

TEST(WavRoundTrip, UnclosedWriterIsReadToTheEndWithANote) {
  const std::string path = TempPath("unclosed.wav");
  {
    std::ofstream f(path, std::ios::binary);
    // What a writer that died before Close() leaves: placeholder sizes.
    std::string s = test_support::MakeWav(1, 4, 48000, 16, std::string(80, '\0'));
    std::memset(&s[40], 0xFF, 4);
    f << s;
  }
  auto r = OpenCapture(path);
  EXPECT_EQ(r->total_frames(), std::optional<uint64_t>(10));
  EXPECT_EQ(r->note(), "WAV data size 0xFFFFFFFF is a streaming writer's placeholder; read to the end of the file");
  std::filesystem::remove(path);
}

TEST(WavRoundTrip, NonIntegerSampleRateIsRefused) {
  EXPECT_THROW(WavWriter(TempPath("x.wav"), 1000000.5, 4), Error);
}

std::vector<AdcFrame> ReadAll(const std::string& bytes, uint64_t* clamped = nullptr) {
  WavReader r(std::make_unique<std::istringstream>(bytes), "mem.wav");
  std::vector<AdcFrame> out(r.total_frames().value());
  EXPECT_EQ(r.Read(out.data(), out.size()), out.size());
  if (clamped) *clamped = r.clamped_samples();
  return out;
}

TEST(WavFormats, Pcm24And32RoundToNearestAndClamp) {
  std::string d24, d32;
  // 24-bit: value v/256 rounded, ties away from zero.
  const int32_t v24[4] = {0x7FFFFF, -0x800000, 384, -384};  // 32767.99 -> clamp, -32768, 1.5->2, -1.5->-2
  for (int32_t v : v24) {
    const uint32_t u = static_cast<uint32_t>(v);
    d24.push_back(static_cast<char>(u & 0xFF));
    d24.push_back(static_cast<char>((u >> 8) & 0xFF));
    d24.push_back(static_cast<char>((u >> 16) & 0xFF));
  }
  uint64_t clamped = 0;
  auto f24 = ReadAll(test_support::MakeWav(1, 4, 1000, 24, d24), &clamped);
  EXPECT_EQ(f24[0].ch[0], 32767);
  EXPECT_EQ(f24[0].ch[1], -32768);
  EXPECT_EQ(f24[0].ch[2], 2);
  EXPECT_EQ(f24[0].ch[3], -2);
  EXPECT_EQ(clamped, 1u);  // 0x7FFFFF/256 rounds to 32768
  const int32_t v32[4] = {100 << 16, -(100 << 16) - (1 << 15), (1 << 15) - 1, INT32_MIN};
  for (int32_t v : v32) test_support::Put32(d32, static_cast<uint32_t>(v));
  auto f32 = ReadAll(test_support::MakeWav(1, 4, 1000, 32, d32), &clamped);
  EXPECT_EQ(f32[0].ch[0], 100);
  EXPECT_EQ(f32[0].ch[1], -101);
  EXPECT_EQ(f32[0].ch[2], 0);
  EXPECT_EQ(f32[0].ch[3], -32768);
  EXPECT_EQ(clamped, 0u);
}

TEST(WavFormats, FloatScalesBy32768AndClamps) {
  std::string d;
  const float v[8] = {0.5f, -1.0f, 1.0f, 3.0f, 1.0f / 32768, -2.5f / 32768, 0.0f, -7.0f};
  for (float f : v) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    test_support::Put32(d, u);
  }
  uint64_t clamped = 0;
  auto f = ReadAll(test_support::MakeWav(3, 4, 1000, 32, d), &clamped);
  EXPECT_EQ(f[0].ch[0], 16384);
  EXPECT_EQ(f[0].ch[1], -32768);
  EXPECT_EQ(f[0].ch[2], 32767);
  EXPECT_EQ(f[0].ch[3], 32767);
  EXPECT_EQ(f[1].ch[0], 1);
  EXPECT_EQ(f[1].ch[1], -3);
  EXPECT_EQ(f[1].ch[2], 0);
  EXPECT_EQ(f[1].ch[3], -32768);
  EXPECT_EQ(clamped, 3u);  // 1.0, 3.0, -7.0
}

TEST(WavFormats, ExtensiblePcmAndFloatAndSkippedChunks) {
  std::string d;
  for (int i = 0; i < 8; ++i) test_support::Put16(d, static_cast<uint16_t>(i * 1000 - 3000));
  std::string list = "LIST";
  test_support::Put32(list, 3);
  list += "abc";
  list.push_back('\0');  // pad byte of an odd chunk
  auto f = ReadAll(test_support::MakeWav(1, 4, 1000, 16, d, list, true, 1));
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[1].ch[3], 4000);
  std::string df;
  for (int i = 0; i < 4; ++i) {
    const float x = 0.25f * i;
    uint32_t u;
    std::memcpy(&u, &x, 4);
    test_support::Put32(df, u);
  }
  auto g = ReadAll(test_support::MakeWav(3, 4, 1000, 32, df, "", true, 3));
  EXPECT_EQ(g[0].ch[3], 24576);
}

}  // namespace
}  // namespace vlp::capture
