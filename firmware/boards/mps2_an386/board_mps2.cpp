// QEMU mps2-an386 board: the capture (WAV, read through semihosting) is the
// ADC; TIMER0 is the DMA, copying one block per period into the ring at the
// configured rate and raising the block event; frames leave on UART0; the
// CMSDK watchdog's NMI ends a stuck run; SysTick is the cycle counter.
#include <string.h>

#include "board.h"
#include "cmsdk.h"
#include "cortex_m.h"
#include "semihosting.h"
#include "text_format.h"
#include "wav_header.h"

namespace vlp::firmware::board {
namespace {

namespace cm = cortex_m;

// Under -icount shift=0 one instruction is 1 ns of virtual time and SysTick
// (25 MHz) ticks every 40 ns: ticks * 40 counts instructions.
constexpr uint32_t kInstructionsPerTick = 1000000000u / cmsdk::kSystemClockHz;
constexpr size_t kCaptureCapacityFrames = 3u << 17;  // 3 MiB of RAM

AdcFrame capture[kCaptureCapacityFrames];
size_t capture_frames = 0;
volatile size_t next_frame = 0;
AppRing* ring = nullptr;
volatile bool block_event = false;
volatile bool finished = false;
volatile uint32_t systick_wraps = 0;
volatile uint64_t producer_cycles = 0;
char command_line[1024];

// UART transmit queue, drained whenever the UART has room (never waits).
constexpr size_t kTxBytes = 8192;
uint8_t tx[kTxBytes];
size_t tx_head = 0, tx_tail = 0;  // main loop only

void PumpTx() {
  while (tx_tail != tx_head && !(cmsdk::kUart0.state() & cmsdk::Uart::kStateTxFull)) {
    cmsdk::kUart0.data() = tx[tx_tail];
    tx_tail = (tx_tail + 1) % kTxBytes;
  }
}

}  // namespace

uint64_t CycleCount() {
  uint32_t primask;
  asm volatile("mrs %0, primask" : "=r"(primask));
  cm::DisableInterrupts();
  uint32_t wraps = systick_wraps;
  uint32_t value = cm::Reg(cm::kSysTickVal);
  if (cm::Reg(cm::kScbIcsr) & cm::kIcsrPendStSet) {  // wrapped, handler not yet run
    value = cm::Reg(cm::kSysTickVal);
    ++wraps;
  }
  if (!primask) cm::EnableInterrupts();
  const uint64_t ticks = (uint64_t{wraps} << 24) + (0xFFFFFFu - value);
  return ticks * kInstructionsPerTick;
}

uint64_t ProducerCycles() {
  cm::DisableInterrupts();
  const uint64_t c = producer_cycles;
  cm::EnableInterrupts();
  return c;
}

void Init() {
  cm::Reg(cm::kSysTickLoad) = 0xFFFFFF;
  cm::Reg(cm::kSysTickVal) = 0;
  cm::Reg(cm::kSysTickCtrl) = 0x7;  // processor clock, interrupt, enable
  while (cm::Reg(cm::kSysTickVal) == 0) {
  }  // until the first reload: a 0 would read as a full period gone
  cmsdk::kUart0.bauddiv() = 16;
  cmsdk::kUart0.ctrl() = cmsdk::Uart::kCtrlTxEnable;
  // Watchdog: an NMI if the loop stops kicking for 250 ms (virtual time).
  cmsdk::kWatchdog.lock() = cmsdk::Watchdog::kUnlock;
  cmsdk::kWatchdog.load() = cmsdk::kSystemClockHz / 4;
  cmsdk::kWatchdog.ctrl() = cmsdk::Watchdog::kCtrlIntEnable;
}

const char* ConfigText() {
  if (!semihosting::CommandLine(command_line, sizeof(command_line))) return "";
  // QEMU may put the kernel's name first: start at the first key=value word.
  const char* p = command_line;
  for (const char* word = p; *word != '\0';) {
    const char* end = word;
    bool has_equals = false;
    while (*end != '\0' && *end != ' ') has_equals |= *end++ == '=';
    if (has_equals) return word;
    word = *end == ' ' ? end + 1 : end;
    p = word;
  }
  return p;
}

bool OpenSource(const AppConfig& config, const char** error) {
  if (config.capture[0] == '\0') return *error = "config: capture=PATH is required on mps2_an386", false;
  const int32_t h = semihosting::Open(config.capture, 1);
  if (h < 0) return *error = "capture: cannot open (semihosting)", false;
  const int32_t length = semihosting::FileLength(h);
  uint8_t head[512];
  const size_t got = semihosting::Read(h, head, sizeof(head));
  WavLayout wav;
  if (const char* e = ParseWavHeader(head, got, wav)) return semihosting::Close(h), *error = e, false;
  if (wav.sample_rate_hz != config.sample_rate_hz)
    return semihosting::Close(h), *error = "capture: sample rate differs from config fs", false;
  if (length < 0 || uint64_t{wav.data_offset} + wav.data_bytes > static_cast<uint32_t>(length))
    return semihosting::Close(h), *error = "capture: data chunk truncated", false;
  capture_frames = wav.data_bytes / sizeof(AdcFrame);
  if (capture_frames > kCaptureCapacityFrames)
    return semihosting::Close(h), *error = "capture: larger than the 3 MiB capture buffer", false;
  // The header read went past the data start: move those bytes, read the rest.
  uint8_t* dst = reinterpret_cast<uint8_t*>(capture);
  const size_t bytes = capture_frames * sizeof(AdcFrame);
  const size_t already = got > wav.data_offset ? got - wav.data_offset : 0;
  const size_t first = already < bytes ? already : bytes;
  memcpy(dst, head + wav.data_offset, first);
  if (semihosting::Read(h, dst + first, bytes - first) != bytes - first)
    return semihosting::Close(h), *error = "capture: short read", false;
  semihosting::Close(h);
  return true;
}

void StartAcquisition(AppRing& r, const AppConfig& config) {
  ring = &r;
  const uint64_t period = uint64_t{cmsdk::kSystemClockHz} * kBlockFrames * 100 /
                          (uint64_t{config.sample_rate_hz} * config.dma_rate_percent);
  cmsdk::kTimer0.reload() = static_cast<uint32_t>(period > 1 ? period - 1 : 1);
  cmsdk::kTimer0.value() = static_cast<uint32_t>(period > 1 ? period - 1 : 1);
  cm::EnableIrq(cmsdk::kTimer0Irq);
  if (capture_frames < kBlockFrames) {
    finished = true;
    return;
  }
  cmsdk::kTimer0.ctrl() = cmsdk::Timer::kCtrlEnable | cmsdk::Timer::kCtrlIrqEnable;
}

bool AcquisitionFinished() { return finished; }

void WaitForEvent() {
  PumpTx();
  cm::SleepUntil(block_event);
}

bool SendUart(const uint8_t* packet, size_t n) {
  const size_t used = (tx_head + kTxBytes - tx_tail) % kTxBytes;
  if (kTxBytes - 1 - used < n) {
    PumpTx();
    return false;
  }
  for (size_t i = 0; i < n; ++i) {
    tx[tx_head] = packet[i];
    tx_head = (tx_head + 1) % kTxBytes;
  }
  PumpTx();
  return true;
}

bool HasCan() { return false; }
bool SendCan(const protocol::CanFrame&) { return false; }

void EpochPulse() {
  // FPGAIO LED0 (0x40028000): toggles once per window.
  cm::Reg(0x40028000) ^= 1u;
}

void KickWatchdog() { cmsdk::kWatchdog.intclr() = 1; }

void Log(const char* text) {
  TextLine line;
  line.Add(text).Add("\n");
  semihosting::Write0(line.c_str());
}

void Exit(int status) {
  cmsdk::kTimer0.ctrl() = 0;
  while (tx_tail != tx_head) PumpTx();  // the last frames
  semihosting::Exit(status);
}

}  // namespace vlp::firmware::board

extern "C" {

void Timer0_Handler() {
  using namespace vlp::firmware;
  using namespace vlp::firmware::board;
  const uint64_t t0 = CycleCount();
  cmsdk::kTimer0.intclear() = 1;
  const size_t at = next_frame;
  if (capture_frames - at >= kBlockFrames) {
    memcpy(ring->ProducerBlock(), &capture[at], kBlockFrames * sizeof(vlp::AdcFrame));
    next_frame = at + kBlockFrames;
    ring->OnBlockComplete();
  }
  if (capture_frames - next_frame < kBlockFrames) {
    finished = true;
    cmsdk::kTimer0.ctrl() = 0;
  }
  block_event = true;
  producer_cycles += CycleCount() - t0;
}

void SysTick_Handler() { ++vlp::firmware::board::systick_wraps; }

void NMI_Handler() {
  vlp::firmware::board::Log("vlp-fw: watchdog expired");
  vlp::firmware::semihosting::Exit(3);
}

}
