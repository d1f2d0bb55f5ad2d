#include "vlp/capture/open_capture.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>

#include "vlp/capture/raw_reader.h"
#include "vlp/capture/wav_reader.h"
#include "vlp/common/error.h"

namespace vlp::capture {

std::unique_ptr<CaptureReader> OpenCapture(const std::string& path,
                                           std::optional<double> sample_rate_hz) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (!std::filesystem::exists(path)) throw Error(path, "no such file");
  if (ext == ".raw" || ext == ".bin") return RawReader::Open(path, sample_rate_hz);
  if (ext != ".wav") throw Error(path, "unknown capture type '" + ext + "' (need .wav, .raw or .bin)");
  auto reader = WavReader::Open(path);
  if (sample_rate_hz && *sample_rate_hz != reader->sample_rate_hz()) {
    std::ostringstream s;
    s.precision(12);
    s << "sample rate " << *sample_rate_hz << " Hz does not match the WAV header's "
      << reader->sample_rate_hz() << " Hz";
    throw Error(path, s.str());
  }
  return reader;
}

}  // namespace vlp::capture
