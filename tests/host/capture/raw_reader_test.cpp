#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "vlp/capture/open_capture.h"
#include "vlp/capture/raw_reader.h"
#include "vlp/common/error.h"
#include "support/doc_key_table.h"
#include "support/temp_path.h"
#include "vlp/common/toml_reader.h"
#include "wav_bytes.h"

namespace vlp::capture {
namespace {

class RawFiles : public ::testing::Test {
 protected:
  std::string Write(const std::string& name, const std::string& bytes) {
    return test_support::WriteTempFile(name, bytes);
  }
  std::string ErrorOf(const std::string& path, std::optional<double> rate) {
    try {
      OpenCapture(path, rate);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
};

std::string Frames(int n) {
  std::string s;
  for (int i = 0; i < 4 * n; ++i) test_support::Put16(s, static_cast<uint16_t>(i - 100));
  return s;
}

TEST_F(RawFiles, ReadsLittleEndianWithSidecar) {
  const std::string p = Write("a.raw", Frames(10));
  Write("a.raw.toml", "sample_rate_hz = 250000\nchannels = 4\n");
  auto r = OpenCapture(p);
  EXPECT_EQ(r->sample_rate_hz(), 250000.0);
  EXPECT_EQ(r->total_frames(), std::optional<uint64_t>(10));
  AdcFrame f[16];
  EXPECT_EQ(r->Read(f, 3), 3u);
  EXPECT_EQ(r->Read(f + 3, 16), 7u);
  EXPECT_EQ(r->Read(f, 16), 0u);
  EXPECT_EQ(f[0].ch[0], -100);
  EXPECT_EQ(f[9].ch[3], 39 - 100);
}

TEST_F(RawFiles, StemSidecarAndCommandLineRate) {
  const std::string p = Write("b.bin", Frames(2));
  Write("b.toml", "sample_rate_hz = 1e6\n");
  EXPECT_EQ(OpenCapture(p)->sample_rate_hz(), 1e6);
  EXPECT_EQ(OpenCapture(p, 1e6)->sample_rate_hz(), 1e6);
  EXPECT_NE(ErrorOf(p, 2e6).find("does not match the sidecar"), std::string::npos);
  const std::string q = Write("c.raw", Frames(2));
  EXPECT_EQ(OpenCapture(q, 5e5)->sample_rate_hz(), 5e5);
  EXPECT_NE(ErrorOf(q, std::nullopt).find("give --sample-rate"), std::string::npos);
}

TEST_F(RawFiles, BadInputs) {
  const std::string p = Write("t.raw", Frames(3) + "abc");
  EXPECT_NE(ErrorOf(p, 1e6).find("truncated raw capture"), std::string::npos);
  const std::string q = Write("s.raw", Frames(3));
  Write("s.raw.toml", "sample_rate_hz = 1e6\nchannels = 4.9995e22\n");  // found by raw_reader_fuzzer
  EXPECT_NE(ErrorOf(q, std::nullopt).find("s.raw.toml:2: channels: must be an integer, not a float"), std::string::npos);
  Write("s.raw.toml", "sample_rate_hz = 1e6\nchannels = 2\n");
  EXPECT_NE(ErrorOf(q, std::nullopt).find("s.raw.toml:2: channels: 2; need 4"), std::string::npos);
  Write("s.raw.toml", "sample_rate_hz = 1e6\nrate = 3\n");
  EXPECT_NE(ErrorOf(q, std::nullopt).find("rate: unknown key"), std::string::npos);
  Write("s.raw.toml", "channels = 4\n");
  EXPECT_NE(ErrorOf(q, std::nullopt).find("s.raw.toml:1: sample_rate_hz: missing"), std::string::npos);
  Write("s.raw.toml", "sample_rate_hz = [\n");
  EXPECT_NE(ErrorOf(q, std::nullopt).find("s.raw.toml:1: not valid TOML"), std::string::npos);
  EXPECT_NE(ErrorOf(test_support::TempPath("none.wav"), std::nullopt).find("no such file"), std::string::npos);
  const std::string x = Write("x.flac", "x");
  EXPECT_NE(ErrorOf(x, std::nullopt).find("unknown capture type"), std::string::npos);
}

TEST(RawSidecarDoc, CaptureFormatPageListsExactlyTheKeysTheReaderKnows) {
  const auto keys = test_support::ReadDocKeyTable(VLP_SOURCE_DIR "/docs/capture-format.md");
  const TomlDocument doc = TomlDocument::Parse(test_support::TomlFromDocKeys(keys), "capture-format.md examples");
  EXPECT_EQ(ParseRawSidecar(doc).sample_rate_hz, 1e6);
  EXPECT_EQ(doc.KeysAskedFor(), test_support::DocKeyNames(keys));
}

}  // namespace
}  // namespace vlp::capture
