// NUCLEO-G474RE board (STM32G474RE, Cortex-M4F at 170 MHz), register level.
//
//   clock   HSE 24 MHz -> PLL (M 6, N 85, R 2) = 170 MHz SYSCLK/HCLK/PCLK1/PCLK2,
//           range 1 boost, 4 flash wait states
//   ADC     TIM6 update (TRGO) at fs triggers ADC1+ADC2 (X1 PA0 / X2 PA1) and
//           ADC3+ADC4 (Y1 PB1 / Y2 PB14) in dual regular-simultaneous mode: all
//           four anodes sample at the same instant, 12-bit, the offset
//           registers subtract mid-scale (signed -2048..2047)
//   DMA     DMA1 ch1 <- ADC12 CDR (X1|X2), ch2 <- ADC345 CDR (Y1|Y2), 32-bit,
//           circular over 2 blocks; ch2's half/full-transfer interrupt
//           interleaves the completed half into the ring's block (the DMA
//           cannot stride into 8-byte frames) and marks it complete
//   UART    USART2 (PA2 TX, ST-LINK VCP) 921600 8N1, TX queue drained by TXE
//   CAN     FDCAN1 (PA11/PA12), 500 kbit/s nominal, 2 Mbit/s data (BRS), FD;
//           a frame queue drained into the 3-deep Tx FIFO by the
//           transmission-complete interrupt (line 0)
//   epoch   PA5 (LD2) pulses once per window
//   wdg     IWDG, 2 s
//   cycles  DWT CYCCNT (extended to 64 bits)
#include <string.h>

#include "board.h"
#include "cortex_m.h"
#include "stm32g474_registers.h"
#include "stm32_run_config.h"  // generated: kRunConfig (CMake cache VLP_STM32_CONFIG)

namespace vlp::firmware::board {
namespace {

using namespace stm32;
namespace cm = cortex_m;

constexpr uint32_t kSysClockHz = 170000000;
constexpr uint32_t kUartBaud = 921600;

// The DMA's two pair streams, 2 blocks each (SRAM1: DMA cannot reach CCM).
uint32_t x_pairs[AppRing::kCapacityFrames];
uint32_t y_pairs[AppRing::kCapacityFrames];
AppRing* ring = nullptr;
volatile bool block_event = false;

constexpr size_t kTxBytes = 4096;
uint8_t tx[kTxBytes];
volatile size_t tx_head = 0;  // main loop
volatile size_t tx_tail = 0;  // USART2 interrupt

// A window's frames come in a burst (up to 4 FD frames with 8 emitters, and
// the stream config's): more than the Tx FIFO's 3 elements, so they wait
// here. Only the FDCAN interrupt writes the FIFO (SendCan pends it).
constexpr size_t kCanQueueFrames = 16;
protocol::CanFrame can_queue[kCanQueueFrames];
volatile size_t can_head = 0;  // main loop
volatile size_t can_tail = 0;  // FDCAN1 interrupt

uint32_t cycles_high = 0, cycles_last = 0;

void SetPinMode(uintptr_t port, unsigned pin, uint32_t mode, uint32_t af) {
  Reg(port + kGpioModer) = (Reg(port + kGpioModer) & ~(3u << (2 * pin))) | (mode << (2 * pin));
  if (mode == 2) {
    const uintptr_t afr = port + (pin < 8 ? kGpioAfrl : kGpioAfrh);
    const unsigned shift = 4 * (pin % 8);
    Reg(afr) = (Reg(afr) & ~(0xFu << shift)) | (af << shift);
    Reg(port + kGpioOspeedr) |= 3u << (2 * pin);
  }
}

void ClockTo170MHz() {
  Reg(kRccCr) |= kCrHseOn;
  while (!(Reg(kRccCr) & kCrHseRdy)) {
  }
  Reg(kRccApb1enr1) |= kApb1Pwr;
  Reg(kPwrCr5) &= ~(1u << 8);                                      // R1MODE = 0: boost
  Reg(kFlashAcr) = (Reg(kFlashAcr) & ~0xFu) | 4u | (7u << 8);      // 4 WS, prefetch, I/D cache
  while ((Reg(kFlashAcr) & 0xFu) != 4u) {
  }
  // PLLSRC = HSE (3), M = 6 (code 5), N = 85, R = 2 (code 0), R output on.
  Reg(kRccPllcfgr) = 3u | (5u << 4) | (85u << 8) | (1u << 24);
  Reg(kRccCr) |= kCrPllOn;
  while (!(Reg(kRccCr) & kCrPllRdy)) {
  }
  // Above 80 MHz the switch goes through AHB/2 for 1 us (RM0440 6.1.5).
  Reg(kRccCfgr) = (Reg(kRccCfgr) & ~((0xFu << 4) | 3u)) | (8u << 4) | 3u;
  while (((Reg(kRccCfgr) >> 2) & 3u) != 3u) {
  }
  for (volatile int i = 0; i < 200; ++i) {
  }
  Reg(kRccCfgr) &= ~(0xFu << 4);  // AHB /1; APB1, APB2 /1
}

void StartCycleCounter() {
  cm::Reg(cm::kScbDemcr) |= 1u << 24;  // TRCENA
  cm::Reg(cm::kDwtCyccnt) = 0;
  cm::Reg(cm::kDwtCtrl) |= 1u;         // CYCCNTENA
}

void StartWatchdog() {
  Reg(kIwdg + kIwdgKr) = 0xCCCC;  // start (LSI on)
  Reg(kIwdg + kIwdgKr) = 0x5555;  // unlock PR/RLR
  Reg(kIwdg + kIwdgPr) = 4;       // /64: 500 Hz
  Reg(kIwdg + kIwdgRlr) = 1000;   // 2 s
  while (Reg(kIwdg + kIwdgSr) != 0) {
  }
  Reg(kIwdg + kIwdgKr) = 0xAAAA;
}

void StartUart() {
  Reg(kRccApb1enr1) |= kApb1Usart2;
  SetPinMode(kGpioA, 2, 2, 7);
  SetPinMode(kGpioA, 3, 2, 7);
  Reg(kUsart2 + kUsartBrr) = (kSysClockHz + kUartBaud / 2) / kUartBaud;
  Reg(kUsart2 + kUsartCr1) = kUsartCr1Te | kUsartCr1Ue;
  cm::SetIrqPriority(kIrqUsart2, 0x80);
  cm::EnableIrq(kIrqUsart2);
}

void StartCan() {
  Reg(kRccApb1enr1) |= kApb1Fdcan;
  Reg(kRccCcipr) = (Reg(kRccCcipr) & ~(3u << 24)) | (2u << 24);  // FDCAN clock = PCLK1
  SetPinMode(kGpioA, 11, 2, 9);
  SetPinMode(kGpioA, 12, 2, 9);
  const uintptr_t can = kFdcan1;
  Reg(can + kFdcanCccr) |= kCccrInit;
  while (!(Reg(can + kFdcanCccr) & kCccrInit)) {
  }
  Reg(can + kFdcanCccr) |= kCccrCce;
  // 170 MHz / 17 = 10 MHz time quanta. Nominal: 1 + 15 + 4 tq = 500 kbit/s
  // (sample point 80 %); data: 1 + 3 + 1 tq = 2 Mbit/s (80 %).
  Reg(can + kFdcanNbtp) = (3u << 25) | (16u << 16) | (14u << 8) | 3u;
  Reg(can + kFdcanDbtp) = (16u << 16) | (2u << 8) | (0u << 4) | 0u;
  Reg(can + kFdcanRxgfc) = (2u << 4) | (2u << 2);  // receive nothing: a sender only
  Reg(can + kFdcanTxbc) = 0;                        // Tx FIFO mode
  Reg(can + kFdcanCccr) |= kCccrFdoe | kCccrBrse;
  // Transmission complete (any of the 3 elements) on interrupt line 0.
  Reg(can + kFdcanTxbtie) = 7u;
  Reg(can + kFdcanIe) = kFdcanIeTce;
  Reg(can + kFdcanIls) = 0;
  Reg(can + kFdcanIle) = kFdcanIleEint0;
  Reg(can + kFdcanCccr) &= ~kCccrInit;
  cm::SetIrqPriority(kIrqFdcan1It0, 0x80);
  cm::EnableIrq(kIrqFdcan1It0);
}

// Moves queued frames into the Tx FIFO while it has room (interrupt only).
void FillCanFifo() {
  size_t t = can_tail;
  while (t != can_head) {
    const uint32_t status = Reg(kFdcan1 + kFdcanTxfqs);
    if (status & kTxfqsFull) break;
    const protocol::CanFrame& f = can_queue[t];
    const uint32_t index = (status >> 16) & 3u;
    volatile uint32_t* element = reinterpret_cast<volatile uint32_t*>(
        kFdcan1Ram + kFdcanRamTxBuffers + 4 * kFdcanTxElementWords * index);
    constexpr uint8_t kFdDlc[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 8, 8, 8, 9, 9, 9, 9, 10, 10, 10, 10, 11, 11, 11, 11, 12};
    const uint32_t dlc = f.size <= 24 ? kFdDlc[f.size] : f.size <= 32 ? 13 : f.size <= 48 ? 14 : 15;
    element[0] = (f.id & 0x7FFu) << 18;
    element[1] = (dlc << 16) | (f.fd ? (1u << 21) | (1u << 20) : 0u);  // FDF, BRS
    for (size_t w = 0; w < (f.size + 3u) / 4u; ++w) {
      uint32_t v = 0;
      memcpy(&v, f.data + 4 * w, 4);
      element[2 + w] = v;
    }
    Reg(kFdcan1 + kFdcanTxbar) = 1u << index;
    t = (t + 1) % kCanQueueFrames;
  }
  can_tail = t;
}

void EnableAdc(uintptr_t adc, uint32_t channel) {
  Reg(adc + kAdcCr) &= ~kAdcCrDeeppwd;
  Reg(adc + kAdcCr) |= kAdcCrAdvregen;
  for (volatile int i = 0; i < 20 * 170; ++i) {
  }  // regulator start-up, >= 20 us
  Reg(adc + kAdcCr) |= kAdcCrAdcal;  // single-ended calibration
  while (Reg(adc + kAdcCr) & kAdcCrAdcal) {
  }
  // 12-bit, overwrite on overrun, external trigger TIM6_TRGO on rising edge
  // (the slave's trigger bits are ignored in dual mode).
  Reg(adc + kAdcCfgr) = (1u << 12) | (kAdcExtselTim6Trgo << 5) | (1u << 10);
  Reg(adc + kAdcSqr1) = channel << 6;  // one conversion: the anode's channel
  Reg(adc + kAdcSmpr1) = 2u << (3 * channel);  // 12.5 cycles at 42.5 MHz
  // Subtract mid-scale: signed samples centred on 0.
  Reg(adc + kAdcOfr1) = (1u << 31) | (channel << 26) | 2048u;
  Reg(adc + kAdcIsr) = kAdcIsrAdrdy;
  Reg(adc + kAdcCr) |= kAdcCrAden;
  while (!(Reg(adc + kAdcIsr) & kAdcIsrAdrdy)) {
  }
}

void StartDma(unsigned channel, uint32_t request, uintptr_t source, uint32_t* target, bool interrupts) {
  Reg(DmamuxCcr(channel)) = request;
  Reg(DmaCpar(channel)) = static_cast<uint32_t>(source);
  Reg(DmaCmar(channel)) = reinterpret_cast<uint32_t>(target);
  Reg(DmaCndtr(channel)) = AppRing::kCapacityFrames;
  Reg(DmaCcr(channel)) = kDmaCirc | kDmaMinc | kDmaPsize32 | kDmaMsize32 |
                         (channel == 1 ? kDmaPlVeryHigh : kDmaPlHigh) |
                         (interrupts ? kDmaHtie | kDmaTcie : 0u) | kDmaEn;
}

}  // namespace

void Init() {
  ClockTo170MHz();
  StartCycleCounter();
  Reg(kRccAhb2enr) |= kAhb2GpioA | kAhb2GpioB;
  SetPinMode(kGpioA, 5, 1, 0);  // epoch pulse
  StartUart();
  StartCan();
  StartWatchdog();
}

const char* ConfigText() { return kRunConfig; }

bool OpenSource(const AppConfig& config, const char** error) {
  if (kSysClockHz % config.sample_rate_hz != 0 || kSysClockHz / config.sample_rate_hz < 170)
    return *error = "config: fs must divide 170 MHz and be at most 1 MS/s", false;
  return true;
}

void StartAcquisition(AppRing& r, const AppConfig& config) {
  ring = &r;
  Reg(kRccAhb1enr) |= kAhb1Dma1 | kAhb1Dmamux1;
  Reg(kRccAhb2enr) |= kAhb2Adc12 | kAhb2Adc345;
  Reg(kRccApb1enr1) |= kApb1Tim6;
  SetPinMode(kGpioA, 0, 3, 0);   // X1: ADC1_IN1
  SetPinMode(kGpioA, 1, 3, 0);   // X2: ADC2_IN2
  SetPinMode(kGpioB, 1, 3, 0);   // Y1: ADC3_IN1
  SetPinMode(kGpioB, 14, 3, 0);  // Y2: ADC4_IN4
  // Dual regular simultaneous (6), DMA for 12-bit pairs (MDMA 2), circular,
  // synchronous clock HCLK/4 = 42.5 MHz.
  const uint32_t ccr = 6u | (1u << 13) | (2u << 14) | (3u << 16);
  Reg(kAdc12Common + kAdcCommonCcr) = ccr;
  Reg(kAdc345Common + kAdcCommonCcr) = ccr;
  EnableAdc(kAdc1, 1);
  EnableAdc(kAdc2, 2);
  EnableAdc(kAdc3, 1);
  EnableAdc(kAdc4, 4);
  StartDma(1, kDmamuxReqAdc1, kAdc12Common + kAdcCommonCdr, x_pairs, false);
  StartDma(2, kDmamuxReqAdc3, kAdc345Common + kAdcCommonCdr, y_pairs, true);
  cm::SetIrqPriority(kIrqDma1Channel2, 0x40);
  cm::EnableIrq(kIrqDma1Channel2);
  Reg(kAdc1 + kAdcCr) |= kAdcCrAdstart;  // masters: each starts its pair
  Reg(kAdc3 + kAdcCr) |= kAdcCrAdstart;
  // TIM6 at 170 MHz: update (TRGO) every 170 MHz / fs cycles.
  Reg(kTim6 + kTimPsc) = 0;
  Reg(kTim6 + kTimArr) = kSysClockHz / config.sample_rate_hz - 1;
  Reg(kTim6 + kTimCr2) = 2u << 4;  // MMS = update
  Reg(kTim6 + kTimEgr) = 1;
  Reg(kTim6 + kTimCr1) = 1;
}

bool AcquisitionFinished() { return false; }

void WaitForEvent() { cm::SleepUntil(block_event); }

bool SendUart(const uint8_t* packet, size_t n) {
  const size_t head = tx_head;
  const size_t used = (head + kTxBytes - tx_tail) % kTxBytes;
  if (kTxBytes - 1 - used < n) return false;
  size_t h = head;
  for (size_t i = 0; i < n; ++i) {
    tx[h] = packet[i];
    h = (h + 1) % kTxBytes;
  }
  asm volatile("" ::: "memory");  // the bytes before the index the interrupt reads
  tx_head = h;
  Reg(kUsart2 + kUsartCr1) |= kUsartCr1Txeie;  // the interrupt sends it
  return true;
}

bool HasCan() { return true; }

bool SendCan(const protocol::CanFrame& f) {
  const size_t head = can_head;
  const size_t next = (head + 1) % kCanQueueFrames;
  if (next == can_tail) return false;
  can_queue[head] = f;
  asm volatile("" ::: "memory");  // the frame before the index the interrupt reads
  can_head = next;
  cm::PendIrq(kIrqFdcan1It0);  // the interrupt starts it if the FIFO has room
  return true;
}

void EpochPulse() {
  Reg(kGpioA + kGpioBsrr) = 1u << 5;
  asm volatile("nop\n nop\n nop\n nop");
  Reg(kGpioA + kGpioBsrr) = 1u << (5 + 16);
}

void KickWatchdog() { Reg(kIwdg + kIwdgKr) = 0xAAAA; }

uint64_t CycleCount() {
  // Called at least once per block: far more often than CYCCNT wraps (25 s).
  const uint32_t now = cm::Reg(cm::kDwtCyccnt);
  if (now < cycles_last) ++cycles_high;
  cycles_last = now;
  return (uint64_t{cycles_high} << 32) | now;
}

uint64_t ProducerCycles() { return 0; }

void Log(const char*) {}

void Exit(int) { cm::SystemReset(); }

}  // namespace vlp::firmware::board

extern "C" {

// Half (HT) or full (TC) transfer of the Y stream: that half of both streams
// is complete (ch1 has the higher priority and the same trigger).
void DMA1_Channel2_IRQHandler() {
  using namespace vlp::firmware;
  using namespace vlp::firmware::stm32;
  using namespace vlp::firmware::board;
  const uint32_t isr = Reg(kDmaIsr);
  Reg(kDmaIfcr) = DmaFlagGlobal(2);
  if (!(isr & (DmaFlagHt(2) | DmaFlagTc(2)))) return;
  const size_t first = (isr & DmaFlagTc(2)) ? kBlockFrames : 0;
  vlp::AdcFrame* out = ring->ProducerBlock();
  for (size_t i = 0; i < kBlockFrames; ++i) {
    const uint32_t x = x_pairs[first + i], y = y_pairs[first + i];
    memcpy(&out[i].ch[0], &x, 4);  // X1 low half, X2 high half
    memcpy(&out[i].ch[2], &y, 4);  // Y1, Y2
  }
  ring->OnBlockComplete();
  block_event = true;
}

// A transmission completed (or SendCan queued a frame): refill the FIFO.
void FDCAN1_IT0_IRQHandler() {
  using namespace vlp::firmware::stm32;
  using namespace vlp::firmware::board;
  Reg(kFdcan1 + kFdcanIr) = kFdcanIrTc;  // write 1 to clear
  FillCanFifo();
}

void USART2_IRQHandler() {
  using namespace vlp::firmware::stm32;
  using namespace vlp::firmware::board;
  while (Reg(kUsart2 + kUsartIsr) & kUsartIsrTxe) {
    const size_t t = tx_tail;
    if (t == tx_head) {
      Reg(kUsart2 + kUsartCr1) &= ~kUsartCr1Txeie;
      return;
    }
    Reg(kUsart2 + kUsartTdr) = tx[t];
    tx_tail = (t + 1) % kTxBytes;
  }
}

}
