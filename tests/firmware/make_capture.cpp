// Writes a small 4-channel 16-bit WAV capture of FDMA emitters on a PSD:
//   make_capture OUT.wav FS FRAMES SEED FREQ_HZ[:X_FRAC:Y_FRAC] ...
// Each emitter's spot sits at (X_FRAC, Y_FRAC) in [-1, 1] of the half-lengths,
// so the four anode currents follow the pin-cushion split; plus a DC offset,
// 100 Hz flicker and white noise (own generator: same file on every host).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

struct Tone {
  double f = 0, x = 0, y = 0;
};

uint64_t state = 0;
double Uniform() {
  state = state * 6364136223846793005ull + 1442695040888963407ull;
  return ((state >> 11) + 0.5) / 9007199254740992.0;
}
double Gauss() { return std::sqrt(-2 * std::log(Uniform())) * std::cos(6.283185307179586 * Uniform()); }

void Put16(std::FILE* f, uint32_t v) { std::fputc(v & 0xFF, f), std::fputc((v >> 8) & 0xFF, f); }
void Put32(std::FILE* f, uint32_t v) { Put16(f, v & 0xFFFF), Put16(f, v >> 16); }

}  // namespace

int main(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr, "usage: make_capture OUT.wav FS FRAMES SEED FREQ[:X:Y] ...\n");
    return 2;
  }
  const uint32_t fs = static_cast<uint32_t>(std::strtoul(argv[2], nullptr, 10));
  const uint32_t frames = static_cast<uint32_t>(std::strtoul(argv[3], nullptr, 10));
  state = std::strtoull(argv[4], nullptr, 10);
  std::vector<Tone> tones;
  for (int i = 5; i < argc; ++i) {
    Tone t;
    std::string s = argv[i];
    t.f = std::atof(s.c_str());
    const size_t a = s.find(':');
    if (a != std::string::npos) {
      t.x = std::atof(s.c_str() + a + 1);
      const size_t b = s.find(':', a + 1);
      if (b != std::string::npos) t.y = std::atof(s.c_str() + b + 1);
    }
    tones.push_back(t);
  }
  std::FILE* f = std::fopen(argv[1], "wb");
  if (f == nullptr) {
    std::fprintf(stderr, "%s: cannot create\n", argv[1]);
    return 2;
  }
  const uint32_t data_bytes = frames * 8;
  std::fwrite("RIFF", 1, 4, f);
  Put32(f, 36 + data_bytes);
  std::fwrite("WAVEfmt ", 1, 8, f);
  Put32(f, 16);
  Put16(f, 1);
  Put16(f, 4);
  Put32(f, fs);
  Put32(f, fs * 8);
  Put16(f, 8);
  Put16(f, 16);
  std::fwrite("data", 1, 4, f);
  Put32(f, data_bytes);
  const double kTwoPi = 6.283185307179586;
  for (uint32_t n = 0; n < frames; ++n) {
    const double t = static_cast<double>(n) / fs;
    double ch[4] = {0, 0, 0, 0};
    for (size_t k = 0; k < tones.size(); ++k) {
      const double s = 1500.0 / tones.size() * (1 + std::cos(kTwoPi * tones[k].f * t + k));
      // Pin-cushion split: X1/X2 share the current by (1 -+ x)/2, Y1/Y2 by y.
      ch[0] += s * (1 - tones[k].x) / 4, ch[1] += s * (1 + tones[k].x) / 4;
      ch[2] += s * (1 - tones[k].y) / 4, ch[3] += s * (1 + tones[k].y) / 4;
    }
    const double ambient = 800 + 40 * std::sin(kTwoPi * 100 * t);
    for (int c = 0; c < 4; ++c) {
      const double v = std::round(ch[c] + ambient / 4 - 600 + 3 * Gauss());
      const int16_t q = static_cast<int16_t>(v < -32768 ? -32768 : v > 32767 ? 32767 : v);
      Put16(f, static_cast<uint16_t>(q));
    }
  }
  return std::fclose(f) == 0 ? 0 : 2;
}
