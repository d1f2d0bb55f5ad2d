#include "vlp/capture/wav_reader.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "little_endian.h"
#include "read_frames.h"
#include "sample_conversion.h"
#include "vlp/common/error.h"

// Hand-written rather than libsndfile (Debian's 1.2.0 was evaluated for this
// path): libsndfile opens a WAV whose data chunk is cut short, or ends inside
// a frame, without an error (it shortens the capture to what is there), and
// reads a data size of 0 (a streaming writer's placeholder; ffmpeg's RF64 to
// a pipe) as an empty capture. Here the first two are errors naming the file
// and the last is read to the end of the input, with a note.

namespace vlp::capture {
namespace {

constexpr uint16_t kFormatPcm = 1;
constexpr uint16_t kFormatFloat = 3;
constexpr uint16_t kFormatExtensible = 0xFFFE;
// KSDATAFORMAT_SUBTYPE_* GUIDs: the format tag, then this fixed tail.
constexpr unsigned char kGuidTail[14] = {0x00, 0x00, 0x00, 0x00, 0x10, 0x00, 0x80,
                                         0x00, 0x00, 0xAA, 0x00, 0x38, 0x9B, 0x71};
// Data sizes that streaming writers leave when they cannot seek back:
// 0xFFFFFFFF (ffmpeg to a pipe, an unclosed WavWriter), 0x7FFFF000 (sox to a
// pipe with an unknown length), 0 (others; RF64's ds64 from ffmpeg to a pipe).
constexpr uint32_t kPlaceholderSizes[] = {0u, 0xFFFFFFFFu, 0x7FFFF000u};
// ds64 chunk (EBU Tech 3306): RIFF size, data size, sample count (64-bit
// each), table length; the table follows.
constexpr uint32_t kDs64Bytes = 28;

// The stream's length, or nullopt if it cannot seek (a pipe).
std::optional<uint64_t> StreamLength(std::istream& in) {
  in.seekg(0, std::ios::end);
  const std::streamoff end = in.tellg();
  in.clear();
  if (end < 0) return std::nullopt;
  in.seekg(0, std::ios::beg);
  return static_cast<uint64_t>(end);
}

std::string Hex(uint64_t v) {
  char s[24];
  std::snprintf(s, sizeof s, "0x%llX", static_cast<unsigned long long>(v));
  return s;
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

bool WavReader::ReadBytes(unsigned char* p, size_t n) {
  in_->read(reinterpret_cast<char*>(p), static_cast<std::streamsize>(n));
  return static_cast<size_t>(in_->gcount()) == n;
}

void WavReader::ParseHeader() {
  const std::optional<uint64_t> length = StreamLength(*in_);
  unsigned char riff[12];
  if (!ReadBytes(riff, 12)) throw Error(name_, "truncated WAV: no RIFF header");
  const bool rf64 = std::memcmp(riff, "RF64", 4) == 0 || std::memcmp(riff, "BW64", 4) == 0;
  if ((!rf64 && std::memcmp(riff, "RIFF", 4) != 0) || std::memcmp(riff + 8, "WAVE", 4) != 0)
    throw Error(name_, "not a RIFF/WAVE file");
  uint64_t pos = 12;
  bool have_fmt = false;
  std::optional<uint64_t> ds64_data_bytes;
  uint16_t channels = 0;
  // Bytes left in the input after pos (no limit for a pipe).
  const auto fits = [&](uint64_t bytes) { return !length || bytes <= *length - pos; };
  while (true) {
    unsigned char ch[8];
    if (!ReadBytes(ch, 8)) {
      throw Error(name_, have_fmt ? "truncated WAV: no data chunk" : "truncated WAV: no fmt chunk");
    }
    pos += 8;
    const uint32_t size = detail::Le32(ch + 4);
    if (rf64 && pos == 20) {  // RF64's first chunk
      if (std::memcmp(ch, "ds64", 4) != 0) throw Error(name_, "RF64 WAV without a ds64 chunk first");
      if (size < kDs64Bytes) throw Error(name_, "RF64 ds64 chunk shorter than 28 bytes");
      const uint64_t chunk = uint64_t{size} + (size & 1u);
      if (!fits(chunk)) throw Error(name_, "truncated WAV: ds64 chunk runs past the end");
      unsigned char d[kDs64Bytes];
      if (!ReadBytes(d, kDs64Bytes)) throw Error(name_, "truncated WAV: ds64 chunk");
      ds64_data_bytes = detail::Le64(d + 8);
      pos += kDs64Bytes;
      SkipBytes(chunk - kDs64Bytes, &pos, length);
    } else if (std::memcmp(ch, "fmt ", 4) == 0) {
      if (have_fmt) throw Error(name_, "WAV has two fmt chunks");
      if (size < 16 || size > 256) throw Error(name_, "WAV fmt chunk of unexpected size " + std::to_string(size));
      if (!fits(size)) throw Error(name_, "truncated WAV: fmt chunk runs past the end");
      unsigned char f[256];
      if (!ReadBytes(f, size)) throw Error(name_, "truncated WAV: fmt chunk");
      pos += size;
      if (size & 1u) SkipBytes(1, &pos, length);
      uint16_t tag = detail::Le16(f);
      channels = detail::Le16(f + 2);
      const uint32_t rate = detail::Le32(f + 4);
      block_align_ = detail::Le16(f + 12);
      bits_ = detail::Le16(f + 14);
      int valid_bits = bits_;
      if (tag == kFormatExtensible) {
        if (size < 40) throw Error(name_, "WAVE_FORMAT_EXTENSIBLE fmt chunk shorter than 40 bytes");
        if (std::memcmp(f + 26, kGuidTail, 14) != 0)
          throw Error(name_, "WAVE_FORMAT_EXTENSIBLE with an unknown subformat GUID");
        tag = detail::Le16(f + 24);
        // Samples are left-justified in the container (24 valid bits in 32:
        // the low byte is zero), so the container's conversion holds for any
        // valid bit count up to the container's.
        if (detail::Le16(f + 18) != 0) valid_bits = detail::Le16(f + 18);
        if (valid_bits > bits_ || (tag == kFormatFloat && valid_bits != bits_))
          throw Error(name_, "WAV container of " + std::to_string(bits_) + " bits with " +
                                 std::to_string(valid_bits) + " valid bits is not supported");
      }
      if (tag == kFormatPcm) {
        if (bits_ != 16 && bits_ != 24 && bits_ != 32)
          throw Error(name_, "PCM WAV with " + std::to_string(bits_) + " bits per sample (need 16, 24 or 32)");
      } else if (tag == kFormatFloat) {
        if (bits_ != 32 && bits_ != 64)
          throw Error(name_, "float WAV with " + std::to_string(bits_) + " bits per sample (need 32 or 64)");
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
      if (valid_bits != bits_) sample_format_ += " (" + std::to_string(valid_bits) + " valid bits)";
    } else if (std::memcmp(ch, "data", 4) == 0) {
      if (!have_fmt) throw Error(name_, "WAV data chunk before the fmt chunk");
      // RF64: a data size of 0xFFFFFFFF defers to ds64's 64-bit one.
      const bool sized_by_ds64 = rf64 && size == 0xFFFFFFFFu;
      const uint64_t bytes = sized_by_ds64 ? *ds64_data_bytes : size;
      bool placeholder = false;
      if (sized_by_ds64) {
        placeholder = bytes == 0 || bytes == ~uint64_t{0};
      } else {
        for (uint32_t p : kPlaceholderSizes) placeholder = placeholder || size == p;
      }
      if (placeholder) {
        note_ = std::string(sized_by_ds64 ? "RF64 ds64 data size " : "WAV data size ") + Hex(bytes) +
                " is a streaming writer's placeholder; read to the end of the " + (length ? "file" : "input");
        if (length) {
          if ((*length - pos) % block_align_ != 0)
            throw Error(name_, "truncated WAV: data ends inside a frame");
          total_frames_ = (*length - pos) / block_align_;
        }
        return;
      }
      if (!fits(bytes))
        throw Error(name_, "truncated WAV: data chunk declares " + std::to_string(bytes) +
                               " bytes, file holds " + std::to_string(*length - pos));
      if (bytes % block_align_ != 0)
        throw Error(name_, "truncated WAV: data chunk ends inside a frame");
      total_frames_ = bytes / block_align_;
      return;
    } else {
      // LIST, fact, cue, PEAK, JUNK, ...: skip (word aligned).
      SkipBytes(uint64_t{size} + (size & 1u), &pos, length);
    }
  }
}

void WavReader::SkipBytes(uint64_t n, uint64_t* pos, const std::optional<uint64_t>& length) {
  if (length) {
    if (n > *length - *pos) throw Error(name_, "truncated WAV: chunk runs past the end");
    in_->seekg(static_cast<std::streamoff>(*pos + n));
  } else {
    // A pipe: read through (bounded by the input, not by the chunk's claim).
    in_->ignore(static_cast<std::streamsize>(n));
    if (static_cast<uint64_t>(in_->gcount()) != n) throw Error(name_, "truncated WAV: chunk runs past the end");
  }
  *pos += n;
}

size_t WavReader::Read(AdcFrame* out, size_t max) {
  static constexpr detail::ShortReadErrors kErrors = {
      [](uint64_t frame, uint64_t total) {
        return "truncated WAV: the data ends at frame " + std::to_string(frame) + " of " + std::to_string(total);
      },
      [](uint64_t) { return std::string("truncated WAV: data ends inside a frame"); }};
  const size_t n = detail::ReadFrameBytes(*this, *in_, block_align_, max, &at_end_, &buffer_, kErrors);
  const unsigned char* p = buffer_.data();
  const size_t bytes = static_cast<size_t>(bits_ / 8);
  for (size_t t = 0; t < n; ++t) {
    for (size_t c = 0; c < kChannels; ++c, p += bytes) {
      if (float_) {
        double v;
        if (bits_ == 32) {
          float f;
          const uint32_t u = detail::Le32(p);
          std::memcpy(&f, &u, 4);
          v = f;
        } else {
          const uint64_t u = detail::Le64(p);
          std::memcpy(&v, &u, 8);
        }
        if (!std::isfinite(v))
          throw Error(name_, "non-finite float sample at frame " + std::to_string(frames_read_ + t));
        out[t].ch[c] = detail::FloatToInt16(v, &clamped_samples_);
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
