#include "vlp/capture/wav_writer.h"

#include <cmath>
#include <vector>

#include "little_endian.h"
#include "vlp/common/error.h"

namespace vlp::capture {
namespace {

constexpr uint32_t kHeaderBytes = 44;
// Sizes written until Close() patches them: the streaming writers'
// placeholder, so a file whose writer died is read to its end (with a note)
// instead of as zero frames.
constexpr uint32_t kUnclosedSize = 0xFFFFFFFFu;

void FillHeader(unsigned char* h, uint32_t sample_rate, int channels, uint32_t data_bytes,
                uint32_t riff_bytes) {
  const uint16_t block_align = static_cast<uint16_t>(channels * 2);
  std::memcpy(h, "RIFF", 4);
  detail::PutLe32(h + 4, riff_bytes);
  std::memcpy(h + 8, "WAVEfmt ", 8);
  detail::PutLe32(h + 16, 16);
  detail::PutLe16(h + 20, 1);  // PCM
  detail::PutLe16(h + 22, static_cast<uint16_t>(channels));
  detail::PutLe32(h + 24, sample_rate);
  detail::PutLe32(h + 28, sample_rate * block_align);
  detail::PutLe16(h + 32, block_align);
  detail::PutLe16(h + 34, 16);
  std::memcpy(h + 36, "data", 4);
  detail::PutLe32(h + 40, data_bytes);
}

}  // namespace

namespace {
// Checked before the output is opened, so a bad rate creates no file.
void CheckFormat(const std::string& path, double sample_rate_hz, int channels) {
  if (!(sample_rate_hz >= 1 && sample_rate_hz <= 4294967295.0) ||
      sample_rate_hz != std::floor(sample_rate_hz))
    throw Error(path, "WAV sample rate must be a positive integer in Hz");
  if (channels < 1 || channels > 65535) throw Error(path, "channel count out of range");
  if (uint64_t{static_cast<uint32_t>(sample_rate_hz)} * 2 * channels > 0xFFFFFFFFu)
    throw Error(path, "byte rate does not fit a WAV header");
}
}  // namespace

WavWriter::WavWriter(const std::string& path, double sample_rate_hz, int channels)
    : path_(path), channels_(channels) {
  CheckFormat(path, sample_rate_hz, channels);
  file_ = std::make_unique<OutputFile>(path);
  out_ = &file_->stream();
  unsigned char h[kHeaderBytes];
  FillHeader(h, static_cast<uint32_t>(sample_rate_hz), channels, kUnclosedSize, kUnclosedSize);
  out_->write(reinterpret_cast<const char*>(h), kHeaderBytes);
  if (!*out_) throw Error(path, "write failed");
  open_ = true;
  sample_rate_ = static_cast<uint32_t>(sample_rate_hz);
}

WavWriter::WavWriter(std::ostream& out, const std::string& name, double sample_rate_hz, int channels)
    : path_(name), out_(&out), channels_(channels) {
  CheckFormat(name, sample_rate_hz, channels);
  unsigned char h[kHeaderBytes];
  FillHeader(h, static_cast<uint32_t>(sample_rate_hz), channels, kUnclosedSize, kUnclosedSize);
  out_->write(reinterpret_cast<const char*>(h), kHeaderBytes);
  if (!*out_) throw Error(name, "write failed");
  open_ = true;
  sample_rate_ = static_cast<uint32_t>(sample_rate_hz);
}

WavWriter::~WavWriter() {
  try {
    Close();
  } catch (...) {
  }
}

void WavWriter::Write(const int16_t* interleaved, size_t frames) {
  if (!open_) throw Error(path_, "write after close");
  const uint64_t bytes = uint64_t{frames} * channels_ * 2;
  if ((frames_ + frames) * channels_ * 2 + kHeaderBytes - 8 > 0xFFFFFFFFu)
    throw Error(path_, "capture exceeds the 4 GiB WAV limit (use a raw capture)");
  // Little-endian on disk whatever the host is.
  std::vector<unsigned char> buf(static_cast<size_t>(bytes));
  for (size_t i = 0; i < frames * static_cast<size_t>(channels_); ++i)
    detail::PutLe16(&buf[2 * i], static_cast<uint16_t>(interleaved[i]));
  out_->write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(bytes));
  if (!*out_) throw Error(path_, "write failed");
  frames_ += frames;
}

void WavWriter::Close() {
  if (!open_) return;
  open_ = false;
  const uint32_t data_bytes = static_cast<uint32_t>(frames_ * channels_ * 2);
  unsigned char h[kHeaderBytes];
  FillHeader(h, sample_rate_, channels_, data_bytes, data_bytes + kHeaderBytes - 8);
  out_->seekp(0);
  out_->write(reinterpret_cast<const char*>(h), kHeaderBytes);
  out_->flush();
  if (!*out_) throw Error(path_, "closing failed");
  if (file_) file_->Commit();
}

}  // namespace vlp::capture
