// Captures as recorders write them, made by the real tools (sox, ffmpeg,
// scipy.io.wavfile; tools/install-deps) from a 16-bit PCM reference this test
// writes with WavWriter, replayed through the `vlp` executable: every replay
// must be byte-identical to the reference's. A missing tool is a failure.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_command.h"
#include "support/temp_path.h"
#include "vlp/capture/wav_writer.h"

namespace {

using vlp::test_support::RunCommand;
using vlp::test_support::TempPath;

const std::string kVlp = VLP_EXE;
constexpr int kRate = 1000000;
constexpr int kFrames = 20500;  // 20 windows of 1000 and a partial one

const char kConfig[] = R"(sample_rate_hz = 1000000
window_samples = 1000
method = "iq"
[adc]
bits = 12
[psd]
length_x_mm = 9.0
length_y_mm = 9.0
[[emitter]]
id = 1
frequency_hz = 50000
[[emitter]]
id = 2
frequency_hz = 70000
[[emitter]]
id = 3
frequency_hz = 90000
)";

std::string Quote(const std::string& s) { return "'" + s + "'"; }

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

uint32_t Le32At(const std::string& s, size_t at) {
  uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(s[at + i]);
  return v;
}

// The data chunk's 32-bit size field as the tool wrote it.
uint32_t DataSizeField(const std::string& path) {
  const std::string s = ReadFile(path);
  const size_t at = s.find("data");
  return at == std::string::npos || at + 8 > s.size() ? 0xDEADBEEF : Le32At(s, at + 4);
}

// Runs a tool's command line; its stderr in the failure message.
::testing::AssertionResult Tool(const std::string& command) {
  std::string out, err;
  // In a subshell: RunCommand's redirections then leave the command's own.
  const int status = RunCommand("(" + command + ")", &out, &err);
  if (status == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << command << " exited " << status << ": " << err;
}

class RecorderFormats : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // The tools must be there (tools/install-deps); no skipping.
    for (const char* check : {"command -v sox", "command -v ffmpeg", "/usr/bin/python3 -c 'import scipy.io.wavfile'"})
      ASSERT_EQ(RunCommand(check), 0) << check << ": install it with tools/install-deps";
    config_ = vlp::test_support::WriteTempFile("receiver.toml", kConfig);
    // Three tones with a different amplitude per channel, and noise: a
    // 12-bit-ADC-like capture centred on 0.
    reference_ = TempPath("reference.wav");
    std::vector<int16_t> s(kFrames * 4);
    uint32_t lcg = 12345;
    for (int t = 0; t < kFrames; ++t)
      for (int c = 0; c < 4; ++c) {
        lcg = lcg * 1664525u + 1013904223u;
        double v = static_cast<double>(lcg >> 24) - 128.0;
        for (int k = 0; k < 3; ++k)
          v += (200 + 90 * ((c + k) % 4)) * std::sin(2 * M_PI * (50000 + 20000 * k) * t / kRate + c);
        s[t * 4 + c] = static_cast<int16_t>(std::lround(v));
      }
    vlp::capture::WavWriter w(reference_, kRate, 4);
    w.Write(s.data(), kFrames);
    w.Close();
    std::string err;
    ASSERT_EQ(RunCommand(Replay(Quote(reference_)), &expected_, &err), 0) << err;
    ASSERT_GT(std::count(expected_.begin(), expected_.end(), '\n'), 60);  // header + 20 windows x 3 emitters
  }

  static std::string Replay(const std::string& capture_arg, const std::string& extra = "") {
    return kVlp + " replay " + capture_arg + " --config " + Quote(config_) + extra;
  }

  // Replays command_line (ending in a vlp replay), expects the reference's
  // rows exactly; returns vlp's stderr.
  static std::string ExpectSameRows(const std::string& command_line) {
    std::string out, err;
    EXPECT_EQ(RunCommand(command_line, &out, &err), 0) << command_line << "\n" << err;
    EXPECT_TRUE(out == expected_) << command_line << ": the rows differ from the 16-bit reference's\n" << err;
    return err;
  }

  static std::string Path(const std::string& name) { return Quote(TempPath(name)); }

  static std::string config_, reference_, expected_;
};

std::string RecorderFormats::config_, RecorderFormats::reference_, RecorderFormats::expected_;

const std::string kFfmpeg = "ffmpeg -nostdin -loglevel error -y -i ";

TEST_F(RecorderFormats, StreamingWritersPlaceholderDataSizes) {
  // ffmpeg to a pipe leaves 0xFFFFFFFF; sox to a pipe, not knowing the
  // length (raw input from a pipe), 0x7FFFF000; 0 (the third placeholder) is
  // ffmpeg's file with that field set to 0, as no tool here leaves it.
  ASSERT_TRUE(Tool(kFfmpeg + Quote(reference_) + " -f wav - | cat > " + Path("ffmpeg_pipe.wav")));
  ASSERT_TRUE(Tool("sox " + Quote(reference_) + " -t raw - | sox -t raw -r 1000000 -c 4 -b 16 -e signed-integer - -t wav - | cat > " +
                   Path("sox_pipe.wav")));
  ASSERT_EQ(DataSizeField(TempPath("ffmpeg_pipe.wav")), 0xFFFFFFFFu);
  ASSERT_EQ(DataSizeField(TempPath("sox_pipe.wav")), 0x7FFFF000u);
  std::string zero = ReadFile(TempPath("ffmpeg_pipe.wav"));
  zero.replace(zero.find("data") + 4, 4, std::string(4, '\0'));
  vlp::test_support::WriteTempFile("zero_size.wav", zero);
  for (const auto& [name, size] : {std::pair{"ffmpeg_pipe.wav", "0xFFFFFFFF"}, std::pair{"sox_pipe.wav", "0x7FFFF000"},
                                   std::pair{"zero_size.wav", "0x0"}}) {
    const std::string err = ExpectSameRows(Replay(Path(name)));
    EXPECT_NE(err.find("vlp: note: " + TempPath(name) + ": WAV data size " + size +
                       " is a streaming writer's placeholder; read to the end of the file"),
              std::string::npos)
        << err;
  }
}

TEST_F(RecorderFormats, Rf64) {
  // -rf64 always: RF64 with ds64 sizes; the same to a pipe (ds64 left at 0);
  // -rf64 auto on a small capture: RIFF with a JUNK chunk reserved for ds64.
  ASSERT_TRUE(Tool(kFfmpeg + Quote(reference_) + " -rf64 always " + Path("always.wav")));
  ASSERT_TRUE(Tool(kFfmpeg + Quote(reference_) + " -rf64 always -f wav - | cat > " + Path("always_pipe.wav")));
  ASSERT_TRUE(Tool(kFfmpeg + Quote(reference_) + " -rf64 auto " + Path("auto.wav")));
  EXPECT_EQ(ReadFile(TempPath("always.wav")).substr(0, 4), "RF64");
  EXPECT_NE(ReadFile(TempPath("auto.wav")).find("JUNK"), std::string::npos);
  ExpectSameRows(Replay(Path("always.wav")));
  ExpectSameRows(Replay(Path("auto.wav")));
  const std::string err = ExpectSameRows(Replay(Path("always_pipe.wav")));
  EXPECT_NE(err.find("RF64 ds64 data size 0x0 is a streaming writer's placeholder"), std::string::npos) << err;
  // ffmpeg's RF64 from a pipe straight into vlp.
  ExpectSameRows(kFfmpeg + Quote(reference_) + " -rf64 always -f wav - | " + Replay("-"));
}

TEST_F(RecorderFormats, TwentyFourValidBitsIn32BitExtensible) {
  // ffmpeg writes 32-bit WAVE_FORMAT_EXTENSIBLE (the 16-bit samples shifted
  // left 16, so the low byte is zero); no tool here writes a valid-bit count
  // below the container, so the test sets wValidBitsPerSample to 24 as a
  // 24-bit ADC's recorder does.
  ASSERT_TRUE(Tool(kFfmpeg + Quote(reference_) + " -c:a pcm_s32le " + Path("s32.wav")));
  std::string wav = ReadFile(TempPath("s32.wav"));
  const size_t fmt = wav.find("fmt ");
  ASSERT_NE(fmt, std::string::npos);
  ASSERT_EQ(static_cast<unsigned char>(wav[fmt + 8]) | (static_cast<unsigned char>(wav[fmt + 9]) << 8), 0xFFFE);
  ASSERT_EQ(static_cast<unsigned char>(wav[fmt + 8 + 18]), 32);
  wav[fmt + 8 + 18] = 24;
  vlp::test_support::WriteTempFile("s24in32.wav", wav);
  ExpectSameRows(Replay(Path("s24in32.wav")));
}

TEST_F(RecorderFormats, Float64) {
  ASSERT_TRUE(Tool("sox " + Quote(reference_) + " -e floating-point -b 64 " + Path("sox_f64.wav")));
  ASSERT_TRUE(Tool(kFfmpeg + Quote(reference_) + " -c:a pcm_f64le " + Path("ffmpeg_f64.wav")));
  ASSERT_TRUE(Tool("/usr/bin/python3 -c 'import sys; import numpy as np; from scipy.io import wavfile; "
                   "rate, d = wavfile.read(sys.argv[1]); wavfile.write(sys.argv[2], rate, d.astype(np.float64) / 32768)' " +
                   Quote(reference_) + " " + Path("scipy_f64.wav")));
  for (const char* name : {"sox_f64.wav", "ffmpeg_f64.wav", "scipy_f64.wav"}) ExpectSameRows(Replay(Path(name)));
}

// The formats read before (16/24/32-bit PCM, float32) as the tools write them.
TEST_F(RecorderFormats, EarlierFormatsFromTheTools) {
  ASSERT_TRUE(Tool("sox " + Quote(reference_) + " -b 24 " + Path("sox_s24.wav")));
  ASSERT_TRUE(Tool("sox " + Quote(reference_) + " -b 32 " + Path("sox_s32.wav")));
  ASSERT_TRUE(Tool("sox " + Quote(reference_) + " -e floating-point -b 32 " + Path("sox_f32.wav")));
  ASSERT_TRUE(Tool("/usr/bin/python3 -c 'import sys; import numpy as np; from scipy.io import wavfile; "
                   "rate, d = wavfile.read(sys.argv[1]); wavfile.write(sys.argv[2], rate, d.astype(np.float32) / 32768); "
                   "wavfile.write(sys.argv[3], rate, d.astype(np.int32) << 16)' " +
                   Quote(reference_) + " " + Path("scipy_f32.wav") + " " + Path("scipy_s32.wav")));
  for (const char* name : {"sox_s24.wav", "sox_s32.wav", "sox_f32.wav", "scipy_f32.wav", "scipy_s32.wav"})
    ExpectSameRows(Replay(Path(name)));
}

TEST_F(RecorderFormats, StdinWavOrRaw) {
  ExpectSameRows("cat " + Quote(reference_) + " | " + Replay("-"));
  const std::string err = ExpectSameRows(kFfmpeg + Quote(reference_) + " -f wav - | " + Replay("-"));
  EXPECT_NE(err.find("vlp: note: <stdin>: WAV data size 0xFFFFFFFF is a streaming writer's placeholder; read to the "
                     "end of the input"),
            std::string::npos)
      << err;
  ExpectSameRows("sox " + Quote(reference_) + " -e floating-point -b 64 -t wav - | " + Replay("-"));
  ExpectSameRows("sox " + Quote(reference_) + " -t raw - | " + Replay("-", " --sample-rate-hz 1000000"));
}

TEST_F(RecorderFormats, Fifo) {
  // The writer is bounded by timeout: if vlp never opens the FIFO, the test
  // fails instead of hanging.
  const auto fifo = [](const std::string& name) {
    const std::string p = TempPath(name);
    EXPECT_EQ(::mkfifo(p.c_str(), 0600), 0) << p;
    return Quote(p);
  };
  const std::string wav_fifo = fifo("capture.fifo");
  ExpectSameRows("(timeout 60 " + kFfmpeg + Quote(reference_) + " -f wav " + wav_fifo + " & " + Replay(wav_fifo) +
                 "; s=$?; wait; exit $s)");
  const std::string raw_fifo = fifo("stream.fifo");
  ExpectSameRows("(timeout 60 sox " + Quote(reference_) + " -t raw " + raw_fifo + " & " +
                 Replay(raw_fifo, " --sample-rate-hz 1000000") + "; s=$?; wait; exit $s)");
  // A raw FIFO with a sidecar.
  const std::string sidecar_fifo = fifo("run.raw");
  vlp::test_support::WriteTempFile("run.raw.toml", "sample_rate_hz = 1000000\n");
  ExpectSameRows("(timeout 60 sox " + Quote(reference_) + " -t raw " + sidecar_fifo + " & " + Replay(sidecar_fifo) +
                 "; s=$?; wait; exit $s)");
}

// One line naming the input, exit status 2, for a pipe or FIFO cut short or
// without the sample rate it needs.
TEST_F(RecorderFormats, PipeErrorsAreOneLine) {
  const auto expect_error = [](const std::string& command_line, const std::string& line) {
    std::string out, err;
    EXPECT_EQ(RunCommand(command_line, &out, &err), 2) << command_line << "\n" << err;
    // The error is the last line, after any note or warning, and the only one.
    EXPECT_GE(err.size(), line.size() + 1);
    EXPECT_EQ(err.substr(err.size() - std::min(err.size(), line.size() + 1)), line + "\n") << command_line << "\n" << err;
    EXPECT_EQ(err.find("vlp: error:"), err.rfind("vlp: error:")) << err;
  };
  expect_error("head -c 30 " + Quote(reference_) + " | " + Replay("-"), "vlp: error: <stdin>: truncated WAV: fmt chunk");
  expect_error("head -c 50000 " + Quote(reference_) + " | " + Replay("-"),
               "vlp: error: <stdin>: truncated WAV: the data ends at frame 6244 of 20500");
  expect_error(kFfmpeg + Quote(reference_) + " -f wav - 2> /dev/null | head -c 50003 | " + Replay("-"),
               "vlp: error: <stdin>: truncated WAV: data ends inside a frame");
  expect_error("sox " + Quote(reference_) + " -t raw - | head -c 50003 | " + Replay("-", " --sample-rate-hz 1000000"),
               "vlp: error: <stdin>: truncated raw capture: 50003 bytes is not a whole number of 4-channel int16 frames");
  expect_error("printf 'RIFF' | " + Replay("-"), "vlp: error: <stdin>: truncated WAV: no RIFF header");
  expect_error("sox " + Quote(reference_) + " -t raw - | head -c 4000 | " + Replay("-", " --sample-rate-hz 1000000"),
               "vlp: error: " + config_ + ": window_samples = 1000 is longer than the capture <stdin> (500 frames)");
  expect_error("sox " + Quote(reference_) + " -t raw - 2> /dev/null | " + Replay("-"),
               "vlp: error: <stdin>: raw capture from a pipe; give --sample-rate-hz");
  expect_error("cat " + Quote(reference_) + " | " + Replay("-", " --sample-rate-hz 2000000"),
               "vlp: error: <stdin>: sample rate 2000000 Hz does not match the WAV header's 1000000 Hz");
  const std::string p = TempPath("cut.fifo");
  ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
  expect_error("(timeout 60 dd status=none bs=20 count=1 if=" + Quote(reference_) + " of=" + Quote(p) + " & " +
                   Replay(Quote(p)) +
                   "; s=$?; wait; exit $s)",
               "vlp: error: " + p + ": truncated WAV: fmt chunk");
}

// The peak RSS (KiB) of a shell command line and everything it waited for
// (wait4 sums a child's own and its children's usage): here, vlp's.
long PeakRssKiB(const std::string& command_line) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command_line.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  EXPECT_EQ(::wait4(pid, &status, 0, &usage), pid);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command_line;
  return usage.ru_maxrss;
}

// A capture longer than the bound streams through a pipe: vlp's peak RSS
// grows by less than the bound (16 MiB) from a one-copy stream to a
// 200-copy one (32 MiB).
TEST_F(RecorderFormats, PipeMemoryIsFlat) {
  ASSERT_TRUE(Tool("sox " + Quote(reference_) + " -t raw " + Path("ref.raw")));
  // Under ASan the quarantine of freed blocks (the rows' strings, per
  // window) would grow with the window count; it is switched off, so what is
  // measured is what vlp holds. Other builds ignore the variable.
  const auto stream = [&](int copies) {
    return "for i in $(seq " + std::to_string(copies) + "); do cat " + Path("ref.raw") + "; done | " +
           "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}quarantine_size_mb=0\" " +
           Replay("-", " --sample-rate-hz 1000000") + " > " + Path("rows.csv") + " 2> " + Path("rows.err");
  };
  const long small_kib = PeakRssKiB(stream(1));
  const long large_kib = PeakRssKiB(stream(200));
  const std::string rows = ReadFile(TempPath("rows.csv"));
  EXPECT_EQ(std::count(rows.begin(), rows.end(), '\n'), 4100 * 3 + 1) << ReadFile(TempPath("rows.err"));
  const long bound_kib = 16 * 1024;
  EXPECT_LT(large_kib, small_kib + bound_kib) << "peak RSS " << small_kib << " KiB for 1 copy, " << large_kib
                                                << " KiB for 200 (" << 200 * kFrames * 8 / 1024 << " KiB)";
  std::cout << "peak RSS through a pipe: " << small_kib << " KiB for " << kFrames * 8 / 1024 << " KiB, " << large_kib
            << " KiB for " << 200 * kFrames * 8 / 1024 << " KiB\n";
}

}  // namespace
