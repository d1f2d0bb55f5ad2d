// Every malformed WAV is a vlp::Error naming the file and the problem.
#include <gtest/gtest.h>

#include <sstream>

#include "vlp/capture/wav_reader.h"
#include "vlp/common/error.h"
#include "wav_bytes.h"

namespace vlp::capture {
namespace {

// The error message for bytes, or "" if they parse and read cleanly.
std::string ErrorFor(const std::string& bytes) {
  try {
    WavReader r(std::make_unique<std::istringstream>(bytes), "bad.wav");
    std::vector<AdcFrame> out(64);
    while (r.Read(out.data(), out.size()) > 0) {
    }
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

void ExpectError(const std::string& bytes, const std::string& fragment) {
  const std::string what = ErrorFor(bytes);
  EXPECT_EQ(what.rfind("bad.wav: ", 0), 0u) << what;
  EXPECT_NE(what.find(fragment), std::string::npos) << what;
  EXPECT_EQ(what.find('\n'), std::string::npos) << what;
}

const std::string kEightFrames(8 * 8, '\x01');

TEST(WavBadInput, GoodFileParses) { EXPECT_EQ(ErrorFor(test_support::MakeWav(1, 4, 1000, 16, kEightFrames)), ""); }

TEST(WavBadInput, TruncatedData) {
  std::string s = test_support::MakeWav(1, 4, 1000, 16, kEightFrames);
  ExpectError(s.substr(0, s.size() - 10), "truncated");
}

TEST(WavBadInput, TruncatedHeader) {
  const std::string s = test_support::MakeWav(1, 4, 1000, 16, kEightFrames);
  ExpectError(s.substr(0, 8), "truncated");
  ExpectError(s.substr(0, 30), "truncated");
  ExpectError(s.substr(0, 40), "truncated");
}

TEST(WavBadInput, PartialFrame) { ExpectError(test_support::MakeWav(1, 4, 1000, 16, kEightFrames + "xyz"), "inside a frame"); }

TEST(WavBadInput, WrongChannelCount) {
  ExpectError(test_support::MakeWav(1, 2, 1000, 16, kEightFrames), "2 channels; need 4");
  ExpectError(test_support::MakeWav(1, 5, 1000, 16, std::string(50, '\0')), "5 channels");
}

TEST(WavBadInput, NonPcmFormats) {
  ExpectError(test_support::MakeWav(2, 4, 1000, 16, kEightFrames), "not PCM or IEEE float");   // ADPCM
  ExpectError(test_support::MakeWav(6, 4, 1000, 8, kEightFrames), "not PCM or IEEE float");    // A-law
  ExpectError(test_support::MakeWav(1, 4, 1000, 8, kEightFrames), "8 bits per sample");
  ExpectError(test_support::MakeWav(3, 4, 1000, 16, kEightFrames), "float WAV with 16 bits per sample (need 32 or 64)");
  ExpectError(test_support::MakeWav(1, 4, 1000, 16, kEightFrames, "", true, 2), "not PCM");
}

TEST(WavBadInput, NotRiffOrRf64) {
  std::string s = test_support::MakeWav(1, 4, 1000, 16, kEightFrames);
  std::string rifx = s;
  rifx[3] = 'X';
  ExpectError(rifx, "not a RIFF/WAVE file");
  std::string rf64 = s;
  rf64.replace(0, 4, "RF64");
  ExpectError(rf64, "RF64 WAV without a ds64 chunk first");
}

TEST(WavBadInput, UnknownChunkLayouts) {
  // data before fmt
  std::string body = "WAVEdata";
  test_support::Put32(body, 8);
  body += std::string(8, '\0');
  std::string file = "RIFF";
  test_support::Put32(file, static_cast<uint32_t>(body.size()));
  ExpectError(file + body, "data chunk before the fmt chunk");
  // a chunk that claims more bytes than the file has
  std::string junk = "junk";
  test_support::Put32(junk, 1000000);
  ExpectError(test_support::MakeWav(1, 4, 1000, 16, kEightFrames, junk), "runs past the end");
  // two fmt chunks
  const std::string wav = test_support::MakeWav(1, 4, 1000, 16, kEightFrames);
  const std::string fmt_chunk = wav.substr(12, 24);
  ExpectError(test_support::MakeWav(1, 4, 1000, 16, kEightFrames, fmt_chunk), "two fmt chunks");
  // a fmt chunk of a strange size
  std::string odd = wav;
  odd[16] = 12;
  ExpectError(odd, "fmt chunk of unexpected size 12");
  // block align that does not match channels x bits
  std::string align = wav;
  align[32] = 6;
  ExpectError(align, "block align 6");
}

TEST(WavBadInput, FloatNanAndZeroRate) {
  std::string d;
  for (int i = 0; i < 4; ++i) test_support::Put32(d, i == 2 ? 0x7FC00000u : 0u);
  ExpectError(test_support::MakeWav(3, 4, 1000, 32, d), "non-finite float sample at frame 0");
  ExpectError(test_support::MakeWav(1, 4, 0, 16, kEightFrames), "sample rate is zero");
}

}  // namespace
}  // namespace vlp::capture
