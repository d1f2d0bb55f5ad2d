// `vlp config --from-words / --to-words` through the executable.
#include <gtest/gtest.h>

#include <string>

#include "support/run_command.h"
#include "support/temp_path.h"
#include "vlp/config/receiver_toml.h"

namespace {

using vlp::test_support::RunCommand;

const std::string kVlp = VLP_EXE;

TEST(ConfigCli, WordsToTomlAndBack) {
  const std::string words = "fs=250000 window=5000 taper=0.25 estimator=magnitude min_snr_db=6 emitter=3:6000.125 "
                            "emitter=4:8000 psd_x_mm=10.5 psd_y_mm=8 adc_bits=12";
  const std::string toml = vlp::test_support::TempPath("config_cli.toml");
  ASSERT_EQ(RunCommand(kVlp + " config --from-words " + words + " --out " + toml), 0);
  std::string out;
  ASSERT_EQ(RunCommand(kVlp + " config --to-words " + toml, &out), 0);
  const vlp::config::ReceiverParams p = vlp::config::ParseReceiverWordsText(words, "w");
  EXPECT_EQ(out, vlp::config::ReceiverWordsText(p) + "\n");
  EXPECT_EQ(vlp::config::LoadReceiverToml(toml).params.emitter[0].frequency_mhz, 6000125u);
  // One argument holding every word works as well.
  ASSERT_EQ(RunCommand(kVlp + " config --from-words '" + words + "'", &out), 0);
  EXPECT_EQ(out, vlp::config::ReceiverTomlText(p));
}

TEST(ConfigCli, BadInputIsOneLineAndStatus2) {
  std::string err;
  EXPECT_EQ(RunCommand(kVlp + " config --from-words fs=1000000 bogus=1 emitter=1:5000", nullptr, &err), 2);
  EXPECT_EQ(err, "vlp: error: config words: unknown config word 'bogus'\n");
  EXPECT_EQ(RunCommand(kVlp + " config --from-words fs=1000000 emitter=1:600000", nullptr, &err), 2);
  EXPECT_EQ(err, "vlp: error: config words: emitter 1: 600000 Hz is at or above fs/2 = 500000 Hz\n");
  const std::string no_rate = vlp::test_support::WriteTempFile(
      "config_cli_no_rate.toml", "window_samples = 100\nmethod = \"iq\"\n[psd]\nlength_x_mm = 9\nlength_y_mm = 9\n"
                                 "[[emitter]]\nid = 1\nfrequency_hz = 1000\n");
  EXPECT_EQ(RunCommand(kVlp + " config --to-words " + no_rate, nullptr, &err), 2);
  EXPECT_EQ(err, "vlp: error: " + no_rate + ": sample_rate_hz: missing (the firmware's words need the rate, fs=)\n");
  EXPECT_EQ(RunCommand(kVlp + " config", nullptr, &err), 2);
}

}  // namespace
