// Host board: the app runs natively (and under the sanitizers). Its "DMA"
// copies blocks of a WAV capture into the ring, dma_rate_percent / 100 blocks
// per wait (more than the ring holds = overrun); its UART is a file, its CAN a
// candump log next to it stamped with the capture time (samples delivered /
// fs, so runs are reproducible and canplayer replays them at the real pace),
// its watchdog aborts a loop that stops kicking.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "board.h"
#include "wav_header.h"

namespace vlp::firmware::board {
namespace {

std::string config_text;
std::vector<AdcFrame> capture;
size_t next_frame = 0;
AppRing* ring = nullptr;
uint32_t blocks_per_event = 1;
uint32_t sample_rate_hz = 0;
uint32_t link_budget_per_block = 0;
uint64_t link_budget = 0;
std::FILE* uart_out = nullptr;
std::FILE* can_out = nullptr;
uint32_t events_since_kick = 0;
constexpr uint32_t kWatchdogEvents = 1000;

bool ProduceBlock() {
  if (capture.size() - next_frame < kBlockFrames) return false;
  std::memcpy(ring->ProducerBlock(), &capture[next_frame], kBlockFrames * sizeof(AdcFrame));
  next_frame += kBlockFrames;
  ring->OnBlockComplete();
  return true;
}

}  // namespace

void Init() {}

const char* ConfigText() { return config_text.c_str(); }

bool OpenSource(const AppConfig& config, const char** error) {
  static std::string message;
  auto fail = [&](const std::string& m) {
    message = m;
    *error = message.c_str();
    return false;
  };
  if (config.capture[0] == '\0') return fail("config: capture=PATH is required on the host board");
  std::FILE* f = std::fopen(config.capture, "rb");
  if (f == nullptr) return fail(std::string(config.capture) + ": cannot open");
  std::vector<uint8_t> bytes;
  uint8_t chunk[65536];
  for (size_t n; (n = std::fread(chunk, 1, sizeof(chunk), f)) > 0;) bytes.insert(bytes.end(), chunk, chunk + n);
  std::fclose(f);
  WavLayout wav;
  if (const char* e = ParseWavHeader(bytes.data(), bytes.size() < 4096 ? bytes.size() : 4096, wav))
    return fail(std::string(config.capture) + ": " + e);
  if (wav.sample_rate_hz != config.sample_rate_hz)
    return fail(std::string(config.capture) + ": sample rate " + std::to_string(wav.sample_rate_hz) +
                " Hz, config says fs=" + std::to_string(config.sample_rate_hz));
  if (uint64_t{wav.data_offset} + wav.data_bytes > bytes.size())
    return fail(std::string(config.capture) + ": data chunk truncated");
  capture.resize(wav.data_bytes / sizeof(AdcFrame));
  std::memcpy(capture.data(), bytes.data() + wav.data_offset, capture.size() * sizeof(AdcFrame));
  if (config.out[0] == '\0') return fail("config: out=PATH is required on the host board");
  uart_out = std::fopen(config.out, "wb");
  if (uart_out == nullptr) return fail(std::string(config.out) + ": cannot create");
  if (config.can != CanMode::kOff) {
    const std::string can_path = std::string(config.out) + ".candump";
    can_out = std::fopen(can_path.c_str(), "w");
    if (can_out == nullptr) return fail(can_path + ": cannot create");
  }
  // One block per wait at <= 100 %, more above: more than the ring holds overruns.
  blocks_per_event = config.dma_rate_percent <= 100 ? 1 : config.dma_rate_percent / 100;
  sample_rate_hz = config.sample_rate_hz;
  link_budget_per_block = config.link_bytes_per_block;
  return true;
}

void StartAcquisition(AppRing& r, const AppConfig&) { ring = &r; }

bool AcquisitionFinished() { return capture.size() - next_frame < kBlockFrames; }

void WaitForEvent() {
  if (++events_since_kick > kWatchdogEvents) {
    std::fprintf(stderr, "vlp-fw host: watchdog: no kick for %u events\n", kWatchdogEvents);
    std::abort();
  }
  for (uint32_t b = 0; b < blocks_per_event; ++b) {
    if (!ProduceBlock()) break;
    link_budget += link_budget_per_block;
  }
}

bool SendUart(const uint8_t* packet, size_t n) {
  if (link_budget_per_block != 0) {
    if (link_budget < n) return false;
    link_budget -= n;
  }
  return std::fwrite(packet, 1, n, uart_out) == n;
}

bool HasCan() { return can_out != nullptr; }

bool SendCan(const protocol::CanFrame& f) {
  // The time the DMA has reached, in whole microseconds (candump's resolution).
  const uint64_t us = uint64_t{next_frame} * 1000000u / sample_rate_hz;
  std::fprintf(can_out, "(%llu.%06llu) vcan0 %03X%s", static_cast<unsigned long long>(us / 1000000u),
               static_cast<unsigned long long>(us % 1000000u), f.id, f.fd ? "##0" : "#");
  for (size_t i = 0; i < f.size; ++i) std::fprintf(can_out, "%02X", f.data[i]);
  std::fputc('\n', can_out);
  return true;
}

void EpochPulse() {}

void KickWatchdog() { events_since_kick = 0; }

uint64_t CycleCount() {
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::steady_clock::now().time_since_epoch()).count());
}

uint64_t ProducerCycles() { return 0; }

void Log(const char* text) { std::fprintf(stderr, "%s\n", text); }

void Exit(int status) {
  if (uart_out != nullptr) std::fclose(uart_out);
  if (can_out != nullptr) std::fclose(can_out);
  std::exit(status);
}

// argv after the program name, joined with spaces, is the config text.
void SetCommandLine(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (i > 1) config_text += ' ';
    config_text += argv[i];
  }
}

}  // namespace vlp::firmware::board
