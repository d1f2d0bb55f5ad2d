// Every bad input of the issue: a one-line vlp::Error naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "vlp/capture/wav_writer.h"
#include "vlp/common/error.h"
#include "vlp/replay/replay.h"
#include "support/temp_path.h"

namespace vlp::replay {
namespace {

class ReplayBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test_support::TempPath("replay_bad/");
    std::filesystem::create_directories(dir_);
    wav_ = dir_ + "c.wav";
    std::vector<int16_t> s(4 * 5000);
    for (size_t i = 0; i < s.size(); ++i) s[i] = static_cast<int16_t>((i * 37) % 200 - 100);
    capture::WavWriter w(wav_, 1000000, 4);
    w.Write(s.data(), 5000);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string Config(const std::string& extra_top, const std::string& emitters) {
    const std::string p = dir_ + "rx.toml";
    std::ofstream(p) << extra_top << "method = \"iq\"\n[psd]\nlength_x_mm = 9\nlength_y_mm = 9\n" << emitters;
    return p;
  }
  static std::string Emitter(int id, double hz) {
    return "[[emitter]]\nid = " + std::to_string(id) + "\nfrequency_hz = " + std::to_string(hz) + "\n";
  }
  std::string ErrorOf(const std::string& capture, const std::string& config,
                      std::optional<double> rate = std::nullopt) {
    ReplayOptions o;
    o.capture_path = capture;
    o.config_path = config;
    o.sample_rate_hz = rate;
    std::ostringstream out, log;
    try {
      RunReplay(o, out, log);
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      return what;
    }
    return "";
  }
  std::string dir_, wav_;
};

TEST_F(ReplayBadInput, GoodInputRuns) {
  EXPECT_EQ(ErrorOf(wav_, Config("window_samples = 1000\n", Emitter(1, 50000))), "");
}

TEST_F(ReplayBadInput, TruncatedWav) {
  const std::string t = dir_ + "t.wav";
  std::ifstream in(wav_, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(t, std::ios::binary) << bytes.substr(0, bytes.size() - 1001);
  const std::string e = ErrorOf(t, Config("window_samples = 1000\n", Emitter(1, 50000)));
  EXPECT_EQ(e.rfind(t + ": truncated WAV", 0), 0u) << e;
}

TEST_F(ReplayBadInput, WrongChannelCount) {
  const std::string two = dir_ + "two.wav";
  {
    capture::WavWriter w(two, 1000000, 2);
    std::vector<int16_t> s(2 * 3000, 0);
    w.Write(s.data(), 3000);
  }
  const std::string e = ErrorOf(two, Config("window_samples = 1000\n", Emitter(1, 50000)));
  EXPECT_EQ(e, two + ": WAV has 2 channels; need 4 (X1, X2, Y1, Y2)");
}

TEST_F(ReplayBadInput, SampleRateMismatch) {
  const std::string cfg = Config("sample_rate_hz = 2000000\nwindow_samples = 1000\n", Emitter(1, 50000));
  EXPECT_EQ(ErrorOf(wav_, cfg), cfg + ": sample_rate_hz = 2000000 does not match the capture's 1000000 Hz");
  const std::string cfg2 = Config("window_samples = 1000\n", Emitter(1, 50000));
  EXPECT_NE(ErrorOf(wav_, cfg2, 48000).find(wav_ + ": sample rate 48000 Hz does not match the WAV header's 1000000 Hz"),
            std::string::npos);
}

TEST_F(ReplayBadInput, WindowLongerThanTheCapture) {
  const std::string cfg = Config("window_samples = 6000\n", Emitter(1, 50000));
  EXPECT_EQ(ErrorOf(wav_, cfg), cfg + ": window_samples = 6000 is longer than the capture " + wav_ + " (5000 frames)");
}

TEST_F(ReplayBadInput, EmitterAtOrAboveNyquist) {
  const std::string cfg = Config("window_samples = 1000\n", Emitter(1, 50000) + Emitter(2, 500000));
  EXPECT_EQ(ErrorOf(wav_, cfg), cfg + ": emitter 2: 500000 Hz is at or above fs/2 = 500000 Hz");
}

TEST_F(ReplayBadInput, EmittersTooClose) {
  const std::string cfg = Config("window_samples = 1000\n", Emitter(1, 50000) + Emitter(2, 51500));
  EXPECT_EQ(ErrorOf(wav_, cfg),
            cfg + ": emitters 1 and 2 are 1500 Hz apart, closer than 2*fs/N = 2000 Hz");
}

TEST_F(ReplayBadInput, MissingFiles) {
  EXPECT_EQ(ErrorOf(dir_ + "none.wav", Config("window_samples = 1000\n", Emitter(1, 50000))),
            dir_ + "none.wav: no such file");
  EXPECT_EQ(ErrorOf(wav_, dir_ + "none.toml"), dir_ + "none.toml: cannot open: No such file or directory");
}

}  // namespace
}  // namespace vlp::replay
