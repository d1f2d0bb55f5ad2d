// Experiments of the multiple-access paper (Section 4), run on our simulator
// models in double precision:
//   NoiseExperiment   - Tables 2, A1-A7: one emitter, 10 receiver positions,
//                       11 SNRs (dBHz over fs/2), IQ / BPF / FFT / CDMA.
//   WindowExperiment  - Table 4: three FDMA emitters, IQ with 1 kHz filters,
//                       SNR in dB vs. window length.
//   MaiExperiment     - Figs. 16-17: CDMA bias from MAI with and without PIC,
//                       and the FDMA three-emitter bias.
#pragma once

#include <string>
#include <vector>

namespace vlp::reproduce::multiple_access {

enum class Technique { kIq, kBpf, kFft, kCdma };

struct ErrorStats {
  double mean = 0.0, std = 0.0, max = 0.0;  // mm
};

struct ImpactSample {
  int position = 0;
  double snr = 0.0;
  double true_x = 0.0, true_y = 0.0, x = 0.0, y = 0.0;
};

struct NoiseExperimentConfig {
  Technique technique = Technique::kIq;
  int bits = 10;                    // signal length (2^bits - 1) * 20 samples
  std::vector<double> snr_dbhz;     // over fs/2
  int trials = 100;
  int threads = 0;                  // 0: all cores
  unsigned long long seed = 0;
  double bpf_bandwidth_hz = 1000.0;
  int keep_points = 0;              // impact points kept per cell (Fig. 14)
};

struct NoiseExperimentResult {
  std::vector<std::vector<ErrorStats>> cells;  // [position][snr]
  std::vector<ImpactSample> points;
  double seconds = 0.0;
};

// Receiver floor positions (mm) of the ten position indices and their true
// impact points (through vlp_geometry), emitter at (0, 0, 3000) mm.
struct Placement {
  double rx_x_mm, rx_y_mm, psd_x_mm, psd_y_mm;
};
std::vector<Placement> TenPositions();

NoiseExperimentResult RunNoiseExperiment(const NoiseExperimentConfig& cfg);

struct WindowExperimentConfig {
  std::vector<int> windows;
  std::vector<double> snr_db;
  double snr_band_hz = 1000.0;   // the band the printed SNR refers to (0: fs/2)
  double lpf_bandwidth_hz = 1000.0;  // IQ low-pass: two-sided (band-pass equivalent) width
  int trials = 50;
  int threads = 0;
  unsigned long long seed = 0;
};

struct WindowExperimentResult {
  std::vector<std::vector<ErrorStats>> cells;  // [window][snr], error averaged over the 3 emitters
  double seconds = 0.0;
};

WindowExperimentResult RunWindowExperiment(const WindowExperimentConfig& cfg);

struct MaiRow {
  int emitters = 0;
  double bias_no_pic_um_mean = 0, bias_no_pic_um_max = 0;
  double bias_pic_um_mean = 0, bias_pic_um_max = 0;
};

struct MaiPoint {
  int scenario = 0;  // number of emitters (Fig. 17) or 100 + bits (Fig. 16)
  int emitter = 0;
  double true_x, true_y, x_no_pic, y_no_pic, x_pic, y_pic;
};

struct MaiResult {
  std::vector<MaiRow> rows;             // 2..10 emitters, 10-bit codes
  std::vector<MaiRow> fig16;            // 5 emitters, 8 and 10 bits
  std::vector<MaiPoint> points;
  double fdma_three_emitter_bias_um = 0.0;  // max over emitters, noiseless IQ
  int pic_iterations = 1;
};

MaiResult RunMaiExperiment(int trials, int pic_iterations, unsigned long long seed, int threads);

}  // namespace vlp::reproduce::multiple_access
