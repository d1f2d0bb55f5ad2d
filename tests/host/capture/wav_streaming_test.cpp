// What recorders write (docs/capture-format.md): streaming writers'
// placeholder data sizes, RF64/BW64 with 64-bit sizes, 24 valid bits in a
// 32-bit container, float64; from a seekable file and from a pipe.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "non_seekable_stream.h"
#include "support/temp_path.h"
#include "vlp/capture/open_capture.h"
#include "vlp/capture/raw_reader.h"
#include "vlp/capture/wav_reader.h"
#include "vlp/common/error.h"
#include "wav_bytes.h"

namespace vlp::capture {
namespace {

// 16-bit samples i*37 - 500 for frames x 4 channels.
std::string Pcm16(int frames) {
  std::string d;
  for (int i = 0; i < 4 * frames; ++i) test_support::Put16(d, static_cast<uint16_t>(i * 37 - 500));
  return d;
}

std::string WithDataSize(std::string wav, uint32_t size) {
  const size_t at = wav.find("data") + 4;
  std::string s;
  test_support::Put32(s, size);
  return wav.replace(at, 4, s);
}

// RF64 with a ds64 chunk declaring data_bytes; the data chunk's own size
// is 0xFFFFFFFF.
std::string MakeRf64(uint64_t data_bytes, const std::string& data, const char* magic = "RF64") {
  const std::string riff = test_support::MakeWav(1, 4, 1000, 16, data);
  std::string ds64 = "ds64";
  test_support::Put32(ds64, 28);
  for (uint64_t v : {uint64_t{0}, data_bytes, data_bytes / 8}) {
    test_support::Put32(ds64, static_cast<uint32_t>(v));
    test_support::Put32(ds64, static_cast<uint32_t>(v >> 32));
  }
  test_support::Put32(ds64, 0);  // table length
  std::string s = magic;
  test_support::Put32(s, 0xFFFFFFFFu);
  s += "WAVE" + ds64 + riff.substr(12);
  return WithDataSize(s, 0xFFFFFFFFu);
}

std::vector<AdcFrame> ReadAll(CaptureReader& r) {
  std::vector<AdcFrame> all;
  AdcFrame block[7];  // odd block size: reads end mid-block
  while (size_t n = r.Read(block, 7)) all.insert(all.end(), block, block + n);
  return all;
}

void ExpectFrames(const std::vector<AdcFrame>& got, int frames) {
  ASSERT_EQ(got.size(), static_cast<size_t>(frames));
  for (int t = 0; t < frames; ++t)
    for (int c = 0; c < 4; ++c) ASSERT_EQ(got[t].ch[c], static_cast<int16_t>((4 * t + c) * 37 - 500)) << t;
}

std::string ErrorOf(std::unique_ptr<std::istream> in) {
  try {
    WavReader r(std::move(in), "s.wav");
    ReadAll(r);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(WavStreaming, PlaceholderDataSizesAreReadToTheEndWithANote) {
  for (uint32_t size : {0u, 0xFFFFFFFFu, 0x7FFFF000u}) {
    const std::string wav = WithDataSize(test_support::MakeWav(1, 4, 1000, 16, Pcm16(25)), size);
    WavReader file(std::make_unique<std::istringstream>(wav), "f.wav");
    EXPECT_EQ(file.total_frames(), std::optional<uint64_t>(25)) << size;  // seekable: from the file's length
    EXPECT_NE(file.note().find("streaming writer's placeholder; read to the end of the file"), std::string::npos)
        << file.note();
    ExpectFrames(ReadAll(file), 25);
    WavReader pipe(std::make_unique<fuzz::NonSeekableStream>(wav), "p.wav");
    EXPECT_FALSE(pipe.total_frames().has_value());
    EXPECT_NE(pipe.note().find("end of the input"), std::string::npos) << pipe.note();
    ExpectFrames(ReadAll(pipe), 25);
    // A last frame cut short is still an error, file or pipe.
    const std::string cut = wav.substr(0, wav.size() - 3);
    EXPECT_NE(ErrorOf(std::make_unique<std::istringstream>(cut)).find("s.wav: truncated WAV: data ends inside a frame"),
              std::string::npos);
    EXPECT_NE(ErrorOf(std::make_unique<fuzz::NonSeekableStream>(cut)).find("data ends inside a frame"),
              std::string::npos);
  }
}

TEST(WavStreaming, APipeWithARealSizeIsCheckedAsItIsRead) {
  const std::string wav = test_support::MakeWav(1, 4, 1000, 16, Pcm16(25), std::string("LIST\x04\0\0\0abcd", 12));
  WavReader pipe(std::make_unique<fuzz::NonSeekableStream>(wav), "p.wav");
  EXPECT_EQ(pipe.total_frames(), std::optional<uint64_t>(25));
  EXPECT_EQ(pipe.note(), "");
  ExpectFrames(ReadAll(pipe), 25);
  EXPECT_EQ(ErrorOf(std::make_unique<fuzz::NonSeekableStream>(wav.substr(0, wav.size() - 16))),
            "s.wav: truncated WAV: the data ends at frame 23 of 25");
  // A pipe that ends inside the header or a skipped chunk.
  for (size_t cut : {size_t{6}, size_t{30}, size_t{44}, size_t{50}, size_t{62}})
    EXPECT_EQ(ErrorOf(std::make_unique<fuzz::NonSeekableStream>(wav.substr(0, cut))).rfind("s.wav: truncated WAV", 0), 0u)
        << cut;
}

TEST(WavStreaming, Rf64AndBw64UseTheDs64DataSize) {
  for (const char* magic : {"RF64", "BW64"}) {
    const std::string wav = MakeRf64(25 * 8, Pcm16(25) + "trailing chunk", magic);
    WavReader r(std::make_unique<std::istringstream>(wav), "r.wav");
    EXPECT_EQ(r.total_frames(), std::optional<uint64_t>(25));
    ExpectFrames(ReadAll(r), 25);
    WavReader p(std::make_unique<fuzz::NonSeekableStream>(wav), "r.wav");
    ExpectFrames(ReadAll(p), 25);
  }
  // ffmpeg -rf64 always to a pipe: ds64 sizes left at 0.
  WavReader stream(std::make_unique<fuzz::NonSeekableStream>(MakeRf64(0, Pcm16(9))), "r.wav");
  EXPECT_NE(stream.note().find("RF64 ds64 data size 0x0 is a streaming writer's placeholder"), std::string::npos);
  ExpectFrames(ReadAll(stream), 9);
  // No ds64 first: an error, not a guess.
  std::string no_ds64 = test_support::MakeWav(1, 4, 1000, 16, Pcm16(2));
  no_ds64.replace(0, 4, "RF64");
  EXPECT_EQ(ErrorOf(std::make_unique<std::istringstream>(no_ds64)), "s.wav: RF64 WAV without a ds64 chunk first");
}

// The sizes of a capture over 4 GiB, without writing one: a 5 GiB ds64 data
// size against a short file, then a sparse file of 4 GiB + 64 bytes.
TEST(WavStreaming, Rf64SizesBeyond32Bits) {
  const uint64_t five_gib = uint64_t{5} << 30;
  EXPECT_EQ(ErrorOf(std::make_unique<std::istringstream>(MakeRf64(five_gib, Pcm16(2)))),
            "s.wav: truncated WAV: data chunk declares 5368709120 bytes, file holds 16");
  const uint64_t data_bytes = (uint64_t{1} << 32) + 64;
  const std::string head = MakeRf64(data_bytes, Pcm16(3));
  const std::string path = test_support::WriteTempFile("big.wav", head);
  std::error_code ec;
  std::filesystem::resize_file(path, head.size() - 24 + data_bytes, ec);
  ASSERT_FALSE(ec) << ec.message();
  auto r = OpenCapture(path);
  EXPECT_EQ(r->total_frames(), std::optional<uint64_t>(data_bytes / 8));
  AdcFrame f[3];
  ASSERT_EQ(r->Read(f, 3), 3u);
  EXPECT_EQ(f[2].ch[3], static_cast<int16_t>(11 * 37 - 500));
  std::filesystem::remove(path);
}

TEST(WavStreaming, ValidBitsBelowTheContainer) {
  // 24 valid bits in a 32-bit container: left-justified, the low byte zero;
  // read like 32-bit PCM (v / 2^16, rounded).
  std::string d;
  for (int32_t v : {1000 << 16, -(1000 << 16), 0x7FFFFF00, (3 << 15) & ~0xFF}) test_support::Put32(d, static_cast<uint32_t>(v));
  std::string wav = test_support::MakeWav(1, 4, 1000, 32, d, "", true, 1);
  wav[12 + 8 + 18] = 24;  // wValidBitsPerSample
  WavReader r(std::make_unique<std::istringstream>(wav), "v.wav");
  EXPECT_EQ(r.sample_format(), "PCM 32-bit (24 valid bits)");
  const auto f = ReadAll(r);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].ch[0], 1000);
  EXPECT_EQ(f[0].ch[1], -1000);
  EXPECT_EQ(f[0].ch[2], 32767);
  EXPECT_EQ(f[0].ch[3], 2);  // 1.5 rounds away from zero
  // More valid bits than the container, or a float with fewer: errors.
  wav[12 + 8 + 18] = 40;
  EXPECT_NE(ErrorOf(std::make_unique<std::istringstream>(wav)).find("container of 32 bits with 40 valid bits"),
            std::string::npos);
  std::string fl = test_support::MakeWav(3, 4, 1000, 32, std::string(16, '\0'), "", true, 3);
  fl[12 + 8 + 18] = 24;
  EXPECT_NE(ErrorOf(std::make_unique<std::istringstream>(fl)).find("with 24 valid bits is not supported"),
            std::string::npos);
}

TEST(WavStreaming, Float64ScalesBy32768) {
  std::string d;
  for (double v : {0.5, -1.0, 1.0, 2.5 / 32768, -2.5 / 32768, 1e300, 100.0 / 32768, 0.0}) {
    uint64_t u;
    std::memcpy(&u, &v, 8);
    test_support::Put32(d, static_cast<uint32_t>(u));
    test_support::Put32(d, static_cast<uint32_t>(u >> 32));
  }
  WavReader r(std::make_unique<std::istringstream>(test_support::MakeWav(3, 4, 1000, 64, d)), "d.wav");
  EXPECT_EQ(r.sample_format(), "float 64-bit");
  const auto f = ReadAll(r);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].ch[0], 16384);
  EXPECT_EQ(f[0].ch[1], -32768);
  EXPECT_EQ(f[0].ch[2], 32767);
  EXPECT_EQ(f[0].ch[3], 3);
  EXPECT_EQ(f[1].ch[0], -3);
  EXPECT_EQ(f[1].ch[1], 32767);
  EXPECT_EQ(f[1].ch[2], 100);
  EXPECT_EQ(r.clamped_samples(), 2u);  // 1.0 and 1e300
  std::string nan(32, '\0');
  const double q = std::nan("");
  std::memcpy(&nan[8], &q, 8);
  EXPECT_EQ(ErrorOf(std::make_unique<std::istringstream>(test_support::MakeWav(3, 4, 1000, 64, nan))),
            "s.wav: non-finite float sample at frame 0");
}

TEST(RawStreaming, APipeIsReadToItsEnd) {
  RawReader r(std::make_unique<fuzz::NonSeekableStream>(Pcm16(25)), "p.raw", 1e6);
  EXPECT_FALSE(r.total_frames().has_value());
  ExpectFrames(ReadAll(r), 25);
  RawReader cut(std::make_unique<fuzz::NonSeekableStream>(Pcm16(25).substr(0, 197)), "p.raw", 1e6);
  try {
    ReadAll(cut);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "p.raw: truncated raw capture: 197 bytes is not a whole number of 4-channel int16 frames");
  }
}

}  // namespace
}  // namespace vlp::capture
