#include "vlp/capture/raw_reader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>

#include "little_endian.h"
#include "vlp/common/error.h"

namespace vlp::capture {
namespace {

constexpr size_t kFrameBytes = kChannels * 2;

std::string FormatRate(double hz) {
  std::ostringstream s;
  s.precision(12);
  s << hz;
  return s.str();
}

}  // namespace

RawSidecar ParseRawSidecar(const std::string& text, const std::string& name) {
  toml::table t;
  try {
    t = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw Error(name, std::string("TOML error at line ") + std::to_string(e.source().begin.line) +
                          ": " + std::string(e.description()));
  }
  RawSidecar s;
  bool have_rate = false;
  for (const auto& [key, value] : t) {
    if (key == "sample_rate_hz") {
      const auto v = value.value<double>();
      if (!v || !std::isfinite(*v) || *v <= 0) throw Error(name, "sample_rate_hz must be a positive number");
      s.sample_rate_hz = *v;
      have_rate = true;
    } else if (key == "channels") {
      // Not value<int64_t>() on a float: toml++ converts it, with undefined behaviour
      // beyond int64 (the raw reader fuzzer's find).
      const auto v = value.is_integer() ? value.value<int64_t>() : std::nullopt;
      if (!v) throw Error(name, "channels must be an integer");
      if (*v != static_cast<int64_t>(kChannels))
        throw Error(name, "channels = " + std::to_string(*v) + "; need 4 (X1, X2, Y1, Y2)");
      s.channels = static_cast<int>(*v);
    } else if (key == "format") {
      const auto v = value.value<std::string>();
      if (!v || *v != "s16le") throw Error(name, "format must be \"s16le\" (interleaved little-endian int16)");
    } else {
      throw Error(name, "unknown key '" + std::string(key.str()) + "'");
    }
  }
  if (!have_rate) throw Error(name, "missing key 'sample_rate_hz'");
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
  in_->seekg(0, std::ios::beg);
  if (end < 0) throw Error(name_, "cannot determine the file length");
  const uint64_t bytes = static_cast<uint64_t>(end);
  if (bytes % kFrameBytes != 0)
    throw Error(name_, "truncated raw capture: " + std::to_string(bytes) +
                           " bytes is not a whole number of 4-channel int16 frames");
  total_frames_ = bytes / kFrameBytes;
}

std::unique_ptr<RawReader> RawReader::Open(const std::string& path,
                                           std::optional<double> sample_rate_hz) {
  auto in = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*in) throw Error(path, "cannot open file");
  const std::string sidecar_path = FindRawSidecar(path);
  std::optional<double> sidecar_rate;
  if (!sidecar_path.empty()) {
    std::ifstream s(sidecar_path);
    std::stringstream text;
    text << s.rdbuf();
    sidecar_rate = ParseRawSidecar(text.str(), sidecar_path).sample_rate_hz;
  }
  if (!sample_rate_hz && !sidecar_rate)
    throw Error(path, "raw capture without a sidecar " + path + ".toml; give --sample-rate");
  if (sample_rate_hz && sidecar_rate && *sample_rate_hz != *sidecar_rate)
    throw Error(path, "sample rate " + FormatRate(*sample_rate_hz) + " Hz does not match the sidecar's " +
                          FormatRate(*sidecar_rate) + " Hz (" + sidecar_path + ")");
  return std::make_unique<RawReader>(std::move(in), path, sample_rate_hz ? *sample_rate_hz : *sidecar_rate);
}

size_t RawReader::Read(AdcFrame* out, size_t max) {
  const uint64_t left = total_frames_ - frames_read_;
  const size_t n = static_cast<size_t>(max < left ? max : left);
  if (n == 0) return 0;
  buffer_.resize(n * kFrameBytes);
  if (!in_->read(reinterpret_cast<char*>(buffer_.data()), static_cast<std::streamsize>(buffer_.size())))
    throw Error(name_, "truncated raw capture: read failed at frame " + std::to_string(frames_read_));
  const unsigned char* p = buffer_.data();
  for (size_t t = 0; t < n; ++t)
    for (size_t c = 0; c < kChannels; ++c, p += 2) out[t].ch[c] = detail::LeS16(p);
  frames_read_ += n;
  return n;
}

}  // namespace vlp::capture
