#include "vlp/capture/wav_reader.h"

#include <cmath>
#include <cstring>
#include <fstream>

#include "little_endian.h"
#include "sample_conversion.h"
#include "vlp/common/error.h"

namespace vlp::capture {
namespace {

constexpr uint16_t kFormatPcm = 1;
constexpr uint16_t kFormatFloat = 3;
constexpr uint16_t kFormatExtensible = 0xFFFE;
// KSDATAFORMAT_SUBTYPE_* GUIDs: the format tag, then this fixed tail.
constexpr unsigned char kGuidTail[14] = {0x00, 0x00, 0x00, 0x00, 0x10, 0x00, 0x80,
                                         0x00, 0x00, 0xAA, 0x00, 0x38, 0x9B, 0x71};

uint64_t StreamLength(std::istream& in) {
  in.seekg(0, std::ios::end);
  const std::streamoff end = in.tellg();
  in.seekg(0, std::ios::beg);
  return end < 0 ? 0 : static_cast<uint64_t>(end);
}

}  // namespace

WavReader::WavReader(std::unique_ptr<std::istream> in, std::string name) : in_(std::move(in)) {
  name_ = std::move(name);
  ParseHeader();
}

std::unique_ptr<WavReader> WavReader::Open(const std::string& path) {
  auto in = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*in) throw Error(path, "cannot open file");
  return std::make_unique<WavReader>(std::move(in), path);
}

void WavReader::ParseHeader() {
  const uint64_t length = StreamLength(*in_);
  unsigned char riff[12];
  if (!in_->read(reinterpret_cast<char*>(riff), 12))
    throw Error(name_, "truncated WAV: no RIFF header");
  if (std::memcmp(riff, "RF64", 4) == 0) throw Error(name_, "RF64 WAV is not supported (use a raw capture)");
  if (std::memcmp(riff, "RIFF", 4) != 0 || std::memcmp(riff + 8, "WAVE", 4) != 0)
    throw Error(name_, "not a RIFF/WAVE file");
  uint64_t pos = 12;
  bool have_fmt = false;
  uint16_t channels = 0;
  while (true) {
    unsigned char ch[8];
    if (!in_->read(reinterpret_cast<char*>(ch), 8)) {
      throw Error(name_, have_fmt ? "truncated WAV: no data chunk" : "truncated WAV: no fmt chunk");
    }
    pos += 8;
    const uint32_t size = detail::Le32(ch + 4);
    if (std::memcmp(ch, "fmt ", 4) == 0) {
      if (have_fmt) throw Error(name_, "WAV has two fmt chunks");
      if (size < 16 || size > 256) throw Error(name_, "WAV fmt chunk of unexpected size " + std::to_string(size));
      if (pos + size > length) throw Error(name_, "truncated WAV: fmt chunk runs past the end");
      unsigned char f[256];
      if (!in_->read(reinterpret_cast<char*>(f), size)) throw Error(name_, "truncated WAV: fmt chunk");
      pos += size;
      uint16_t tag = detail::Le16(f);
      channels = detail::Le16(f + 2);
      const uint32_t rate = detail::Le32(f + 4);
      block_align_ = detail::Le16(f + 12);
      bits_ = detail::Le16(f + 14);
      if (tag == kFormatExtensible) {
        if (size < 40) throw Error(name_, "WAVE_FORMAT_EXTENSIBLE fmt chunk shorter than 40 bytes");
        const uint16_t valid_bits = detail::Le16(f + 18);
        if (std::memcmp(f + 26, kGuidTail, 14) != 0)
          throw Error(name_, "WAVE_FORMAT_EXTENSIBLE with an unknown subformat GUID");
        tag = detail::Le16(f + 24);
        if (valid_bits != 0 && valid_bits != bits_)
          throw Error(name_, "WAV container of " + std::to_string(bits_) + " bits with " +
                                 std::to_string(valid_bits) + " valid bits is not supported");
      }
      if (tag == kFormatPcm) {
        if (bits_ != 16 && bits_ != 24 && bits_ != 32)
          throw Error(name_, "PCM WAV with " + std::to_string(bits_) + " bits per sample (need 16, 24 or 32)");
      } else if (tag == kFormatFloat) {
        if (bits_ != 32)
          throw Error(name_, "float WAV with " + std::to_string(bits_) + " bits per sample (need 32)");
        float_ = true;
      } else {
        throw Error(name_, "WAV format tag " + std::to_string(tag) + " is not PCM or IEEE float");
      }
      if (channels != kChannels)
        throw Error(name_, "WAV has " + std::to_string(channels) +
                               " channels; need 4 (X1, X2, Y1, Y2)");
      if (block_align_ != static_cast<uint32_t>(channels * (bits_ / 8)))
        throw Error(name_, "WAV block align " + std::to_string(block_align_) + " does not match " +
                               std::to_string(channels) + " x " + std::to_string(bits_) + " bits");
      if (rate == 0) throw Error(name_, "WAV sample rate is zero");
      sample_rate_hz_ = rate;
      have_fmt = true;
      sample_format_ = (float_ ? "float " : "PCM ") + std::to_string(bits_) + "-bit";
    } else if (std::memcmp(ch, "data", 4) == 0) {
      if (!have_fmt) throw Error(name_, "WAV data chunk before the fmt chunk");
      if (size == 0xFFFFFFFFu && pos + size > length)
        throw Error(name_, "truncated WAV: data size not set (writer not closed?)");
      if (pos + size > length)
        throw Error(name_, "truncated WAV: data chunk declares " + std::to_string(size) +
                               " bytes, file holds " + std::to_string(length - pos));
      if (size % block_align_ != 0)
        throw Error(name_, "truncated WAV: data chunk ends inside a frame");
      total_frames_ = size / block_align_;
      return;
    } else {
      // LIST, fact, cue, PEAK, ...: skip (word aligned).
      const uint64_t skip = uint64_t{size} + (size & 1u);
      if (pos + skip > length) throw Error(name_, "truncated WAV: chunk runs past the end");
      in_->seekg(static_cast<std::streamoff>(pos + skip));
      pos += skip;
    }
  }
}

size_t WavReader::Read(AdcFrame* out, size_t max) {
  const uint64_t left = total_frames_ - frames_read_;
  const size_t n = static_cast<size_t>(max < left ? max : left);
  if (n == 0) return 0;
  buffer_.resize(n * block_align_);
  if (!in_->read(reinterpret_cast<char*>(buffer_.data()), static_cast<std::streamsize>(buffer_.size())))
    throw Error(name_, "truncated WAV: read failed at frame " + std::to_string(frames_read_));
  const unsigned char* p = buffer_.data();
  const size_t bytes = static_cast<size_t>(bits_ / 8);
  for (size_t t = 0; t < n; ++t) {
    for (size_t c = 0; c < kChannels; ++c, p += bytes) {
      if (float_) {
        float f;
        const uint32_t bitsv = detail::Le32(p);
        std::memcpy(&f, &bitsv, 4);
        if (!std::isfinite(f))
          throw Error(name_, "non-finite float sample at frame " + std::to_string(frames_read_ + t));
        out[t].ch[c] = detail::FloatToInt16(f, &clamped_samples_);
      } else if (bits_ == 16) {
        out[t].ch[c] = detail::LeS16(p);
      } else if (bits_ == 24) {
        const int32_t v = static_cast<int32_t>((uint32_t{p[0]} << 8) | (uint32_t{p[1]} << 16) |
                                               (uint32_t{p[2]} << 24)) >> 8;
        out[t].ch[c] = detail::ShiftToInt16(v, 8, &clamped_samples_);
      } else {
        out[t].ch[c] = detail::ShiftToInt16(static_cast<int32_t>(detail::Le32(p)), 16, &clamped_samples_);
      }
    }
  }
  frames_read_ += n;
  return n;
}

}  // namespace vlp::capture
