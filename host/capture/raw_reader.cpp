#include "vlp/capture/raw_reader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "little_endian.h"
#include "read_frames.h"
#include "vlp/common/error.h"
#include "vlp/common/input_file.h"
#include "vlp/common/number_format.h"
#include "vlp/common/toml_reader.h"

namespace vlp::capture {
namespace {

constexpr size_t kFrameBytes = kChannels * 2;

}  // namespace

RawSidecar ParseRawSidecar(const std::string& text, const std::string& name) {
  return ParseRawSidecar(TomlDocument::Parse(text, name));
}

RawSidecar ParseRawSidecar(const TomlDocument& doc) {
  const TomlTable t = doc.Root();
  RawSidecar s;
  s.sample_rate_hz = t.Number("sample_rate_hz");
  if (!(s.sample_rate_hz > 0)) t.Fail("sample_rate_hz", "must be positive");
  if (const auto channels = t.OptionalInteger("channels")) {
    if (*channels != static_cast<int64_t>(kChannels))
      t.Fail("channels", std::to_string(*channels) + "; need 4 (X1, X2, Y1, Y2)");
    s.channels = static_cast<int>(*channels);
  }
  if (const auto format = t.OptionalString("format"); format && *format != "s16le")
    t.Fail("format", "must be \"s16le\" (interleaved little-endian int16)");
  t.Finish();
  return s;
}

std::string FindRawSidecar(const std::string& capture_path) {
  namespace fs = std::filesystem;
  const std::string appended = capture_path + ".toml";
  if (fs::exists(appended)) return appended;
  fs::path replaced(capture_path);
  replaced.replace_extension(".toml");
  if (replaced.string() != capture_path && fs::exists(replaced)) return replaced.string();
  return {};
}

RawReader::RawReader(std::unique_ptr<std::istream> in, std::string name, double sample_rate_hz)
    : in_(std::move(in)) {
  name_ = std::move(name);
  if (!std::isfinite(sample_rate_hz) || sample_rate_hz <= 0)
    throw Error(name_, "raw capture needs a positive sample rate");
  sample_rate_hz_ = sample_rate_hz;
  sample_format_ = "raw int16";
  in_->seekg(0, std::ios::end);
  const std::streamoff end = in_->tellg();
  in_->clear();
  if (end < 0) return;  // a pipe: read to its end
  in_->seekg(0, std::ios::beg);
  const uint64_t bytes = static_cast<uint64_t>(end);
  if (bytes % kFrameBytes != 0)
    throw Error(name_, "truncated raw capture: " + std::to_string(bytes) +
                           " bytes is not a whole number of 4-channel int16 frames");
  total_frames_ = bytes / kFrameBytes;
}

double RawSampleRate(const std::string& path, std::optional<double> sample_rate_hz, bool look_for_sidecar) {
  const std::string sidecar_path = look_for_sidecar ? FindRawSidecar(path) : std::string();
  std::optional<double> sidecar_rate;
  if (!sidecar_path.empty()) {
    std::ifstream s = OpenInputFile(sidecar_path);
    std::stringstream text;
    text << s.rdbuf();
    if (s.bad()) throw Error(sidecar_path, "read error");
    sidecar_rate = ParseRawSidecar(text.str(), sidecar_path).sample_rate_hz;
  }
  if (!sample_rate_hz && !sidecar_rate)
    throw Error(path, look_for_sidecar ? "raw capture without a sidecar " + path + ".toml; give --sample-rate-hz"
                                       : "raw capture from a pipe; give --sample-rate-hz");
  if (sample_rate_hz && sidecar_rate && *sample_rate_hz != *sidecar_rate)
    throw Error(path, "sample rate " + NumberForMessage(*sample_rate_hz) + " Hz does not match the sidecar's " +
                          NumberForMessage(*sidecar_rate) + " Hz (" + sidecar_path + ")");
  return sample_rate_hz ? *sample_rate_hz : *sidecar_rate;
}

std::unique_ptr<RawReader> RawReader::Open(const std::string& path,
                                           std::optional<double> sample_rate_hz) {
  auto in = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*in) throw Error(path, "cannot open file");
  const double rate = RawSampleRate(path, sample_rate_hz, true);
  return std::make_unique<RawReader>(std::move(in), path, rate);
}

size_t RawReader::Read(AdcFrame* out, size_t max) {
  static constexpr detail::ShortReadErrors kErrors = {
      [](uint64_t frame, uint64_t) { return "truncated raw capture: read failed at frame " + std::to_string(frame); },
      [](uint64_t bytes) {
        return "truncated raw capture: " + std::to_string(bytes) +
               " bytes is not a whole number of 4-channel int16 frames";
      }};
  const size_t n = detail::ReadFrameBytes(*this, *in_, kFrameBytes, max, &at_end_, &buffer_, kErrors);
  const unsigned char* p = buffer_.data();
  for (size_t t = 0; t < n; ++t)
    for (size_t c = 0; c < kChannels; ++c, p += 2) out[t].ch[c] = detail::LeS16(p);
  frames_read_ += n;
  return n;
}

}  // namespace vlp::capture
