#include "vlp/capture/open_capture.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sstream>
#include <unistd.h>

#include "fd_streambuf.h"
#include "vlp/capture/raw_reader.h"
#include "vlp/capture/wav_reader.h"
#include "vlp/common/error.h"

namespace vlp::capture {
namespace {

std::string LowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::unique_ptr<CaptureReader> CheckWavRate(std::unique_ptr<WavReader> reader, std::optional<double> sample_rate_hz) {
  if (sample_rate_hz && *sample_rate_hz != reader->sample_rate_hz()) {
    std::ostringstream s;
    s.precision(12);
    s << "sample rate " << *sample_rate_hz << " Hz does not match the WAV header's "
      << reader->sample_rate_hz() << " Hz";
    throw Error(reader->name(), s.str());
  }
  return reader;
}

// stdin or a FIFO (character device, socket): streamed, never seeked. WAV or
// raw by the extension if it is .wav/.raw/.bin, else by the first 4 bytes.
std::unique_ptr<CaptureReader> OpenPipe(const std::string& path, std::optional<double> sample_rate_hz) {
  const bool is_stdin = path == "-";
  const std::string name = is_stdin ? "<stdin>" : path;
  int fd = 0;
  if (!is_stdin) {
    fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw Error(path, std::string("cannot open: ") + std::strerror(errno));
  }
  auto in = std::make_unique<detail::FdInputStream>(fd, !is_stdin);
  const std::string ext = is_stdin ? "" : LowerExtension(path);
  bool wav = ext == ".wav";
  if (ext != ".wav" && ext != ".raw" && ext != ".bin") {
    if (in->buf().Peek(4) >= 4) {
      const char* magic = in->buf().peeked();
      wav = std::memcmp(magic, "RIFF", 4) == 0 || std::memcmp(magic, "RF64", 4) == 0 ||
            std::memcmp(magic, "BW64", 4) == 0;
    }
  }
  if (wav) return CheckWavRate(std::make_unique<WavReader>(std::move(in), name), sample_rate_hz);
  const double rate = RawSampleRate(name, sample_rate_hz, !is_stdin);
  return std::make_unique<RawReader>(std::move(in), name, rate);
}

}  // namespace

std::unique_ptr<CaptureReader> OpenCapture(const std::string& path,
                                           std::optional<double> sample_rate_hz) {
  namespace fs = std::filesystem;
  if (path == "-") return OpenPipe(path, sample_rate_hz);
  std::error_code ec;
  const fs::file_type type = fs::status(path, ec).type();
  if (type == fs::file_type::not_found || type == fs::file_type::none) throw Error(path, "no such file");
  if (type == fs::file_type::directory) throw Error(path, "is a directory, not a capture");
  if (type != fs::file_type::regular) return OpenPipe(path, sample_rate_hz);
  const std::string ext = LowerExtension(path);
  if (ext == ".raw" || ext == ".bin") return RawReader::Open(path, sample_rate_hz);
  if (ext != ".wav") throw Error(path, "unknown capture type '" + ext + "' (need .wav, .raw or .bin)");
  return CheckWavRate(WavReader::Open(path), sample_rate_hz);
}

}  // namespace vlp::capture
