// What `vlp replay` does for method iq|goertzel, for as long as host/replay is
// not built: Receiver<Bank>::Process over the whole capture (no ring, no
// protocol), printed as the impact rows `vlp replay` prints (host/rows).
//   reference_replay CAPTURE.wav CONFIG-WORDS...
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "app_config.h"
#include "vlp/demod/goertzel_bank.h"
#include "vlp/demod/iq_demodulator_bank.h"
#include "vlp/receiver/receiver.h"
#include "vlp/rows/impact_row_codec.h"
#include "vlp/rows/receiver_rows.h"
#include "wav_header.h"

namespace {

template <class Bank>
void Replay(const vlp::firmware::AppConfig& c, const std::vector<vlp::AdcFrame>& frames) {
  vlp::Receiver<Bank> receiver(vlp::firmware::MakeReceiverConfig(c));
  std::ostringstream out;
  vlp::rows::ImpactRowWriter writer(out, vlp::rows::Format::kCsv, vlp::rows::kImpactColumns);
  writer.Header();
  std::fputs(out.str().c_str(), stdout);
  out.str("");
  receiver.Process(frames.data(), frames.size(), [&](const vlp::Measurement& m) {
    for (size_t k = 0; k < m.num_emitters; ++k)
      writer.Write(vlp::rows::RowOfMeasurement(m, k, c.emitter[k].frequency_mhz, c.sample_rate_hz));
    std::fputs(out.str().c_str(), stdout);
    out.str("");
  });
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: reference_replay CAPTURE.wav key=value...\n");
    return 2;
  }
  std::string words;
  for (int i = 2; i < argc; ++i) words += std::string(argv[i]) + " ";
  vlp::firmware::AppConfig c;
  const char* error = nullptr;
  if (!vlp::firmware::ParseAppConfig(words.c_str(), c, &error)) {
    std::fprintf(stderr, "reference_replay: %s\n", error);
    return 2;
  }
  std::FILE* f = std::fopen(argv[1], "rb");
  if (f == nullptr) return std::fprintf(stderr, "%s: cannot open\n", argv[1]), 2;
  std::vector<uint8_t> bytes;
  uint8_t chunk[65536];
  for (size_t n; (n = std::fread(chunk, 1, sizeof(chunk), f)) > 0;) bytes.insert(bytes.end(), chunk, chunk + n);
  std::fclose(f);
  vlp::firmware::WavLayout wav;
  if (const char* e = vlp::firmware::ParseWavHeader(bytes.data(), bytes.size(), wav))
    return std::fprintf(stderr, "%s: %s\n", argv[1], e), 2;
  std::vector<vlp::AdcFrame> frames(wav.data_bytes / sizeof(vlp::AdcFrame));
  std::memcpy(frames.data(), bytes.data() + wav.data_offset, frames.size() * sizeof(vlp::AdcFrame));
  if (c.method == vlp::config::Method::kIq) Replay<vlp::demod::IqDemodulatorBank>(c, frames);
  else Replay<vlp::demod::GoertzelBank>(c, frames);
  return 0;
}
