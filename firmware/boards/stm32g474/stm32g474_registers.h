// The STM32G474 registers this board touches (RM0440), written here from the
// reference manual: base addresses, offsets and the bits used. No vendor HAL.
#pragma once

#include <stdint.h>

namespace vlp::firmware::stm32 {

inline volatile uint32_t& Reg(uintptr_t address) { return *reinterpret_cast<volatile uint32_t*>(address); }

// RCC
inline constexpr uintptr_t kRcc = 0x40021000;
inline constexpr uintptr_t kRccCr = kRcc + 0x00, kRccCfgr = kRcc + 0x08, kRccPllcfgr = kRcc + 0x0C,
                           kRccAhb1enr = kRcc + 0x48, kRccAhb2enr = kRcc + 0x4C,
                           kRccApb1enr1 = kRcc + 0x58, kRccApb2enr = kRcc + 0x60, kRccCcipr = kRcc + 0x88,
                           kRccCsr = kRcc + 0x94;
inline constexpr uint32_t kCrHseOn = 1u << 16, kCrHseRdy = 1u << 17, kCrPllOn = 1u << 24, kCrPllRdy = 1u << 25;
// AHB1ENR: DMA1, DMAMUX1; AHB2ENR: GPIOA, GPIOB, ADC12, ADC345
inline constexpr uint32_t kAhb1Dma1 = 1u << 0, kAhb1Dmamux1 = 1u << 2;
inline constexpr uint32_t kAhb2GpioA = 1u << 0, kAhb2GpioB = 1u << 1, kAhb2Adc12 = 1u << 13,
                          kAhb2Adc345 = 1u << 14;
// APB1ENR1: TIM6, USART2, FDCAN, PWR
inline constexpr uint32_t kApb1Tim6 = 1u << 4, kApb1Usart2 = 1u << 17, kApb1Fdcan = 1u << 25,
                          kApb1Pwr = 1u << 28;

// PWR (CR5.R1MODE = 0: range 1 boost, needed above 150 MHz) and FLASH
inline constexpr uintptr_t kPwrCr5 = 0x40007000 + 0x80;
inline constexpr uintptr_t kFlashAcr = 0x40022000 + 0x00;

// GPIO
inline constexpr uintptr_t kGpioA = 0x48000000, kGpioB = 0x48000400;
inline constexpr uintptr_t kGpioModer = 0x00, kGpioOspeedr = 0x08, kGpioBsrr = 0x18, kGpioAfrl = 0x20,
                           kGpioAfrh = 0x24;

// TIM6 (basic timer: its update event is TRGO, which triggers the ADCs)
inline constexpr uintptr_t kTim6 = 0x40001000;
inline constexpr uintptr_t kTimCr1 = 0x00, kTimCr2 = 0x04, kTimEgr = 0x14, kTimPsc = 0x28, kTimArr = 0x2C;

// ADC: ADC1 0x50000000, ADC2 +0x100, common ADC12 +0x300; ADC3 0x50000400,
// ADC4 0x50000500, common ADC345 0x50000700.
inline constexpr uintptr_t kAdc1 = 0x50000000, kAdc2 = 0x50000100, kAdc12Common = 0x50000300;
inline constexpr uintptr_t kAdc3 = 0x50000400, kAdc4 = 0x50000500, kAdc345Common = 0x50000700;
inline constexpr uintptr_t kAdcIsr = 0x00, kAdcCr = 0x08, kAdcCfgr = 0x0C, kAdcSmpr1 = 0x14,
                           kAdcSqr1 = 0x30, kAdcOfr1 = 0x60;
inline constexpr uintptr_t kAdcCommonCcr = 0x08, kAdcCommonCdr = 0x0C;
inline constexpr uint32_t kAdcCrAden = 1u << 0, kAdcCrAdstart = 1u << 2, kAdcCrAdvregen = 1u << 28,
                          kAdcCrDeeppwd = 1u << 29, kAdcCrAdcal = 1u << 31;
inline constexpr uint32_t kAdcIsrAdrdy = 1u << 0;
inline constexpr uint32_t kAdcExtselTim6Trgo = 13;  // same code for ADC12 and ADC345

// DMA1 + DMAMUX1
inline constexpr uintptr_t kDma1 = 0x40020000, kDmamux1 = 0x40020800;
inline constexpr uintptr_t kDmaIsr = kDma1 + 0x00, kDmaIfcr = kDma1 + 0x04;
constexpr uintptr_t DmaCcr(unsigned ch) { return kDma1 + 0x08 + 0x14 * (ch - 1); }
constexpr uintptr_t DmaCndtr(unsigned ch) { return kDma1 + 0x0C + 0x14 * (ch - 1); }
constexpr uintptr_t DmaCpar(unsigned ch) { return kDma1 + 0x10 + 0x14 * (ch - 1); }
constexpr uintptr_t DmaCmar(unsigned ch) { return kDma1 + 0x14 + 0x14 * (ch - 1); }
constexpr uintptr_t DmamuxCcr(unsigned dma1_channel) { return kDmamux1 + 4 * (dma1_channel - 1); }
inline constexpr uint32_t kDmaEn = 1u << 0, kDmaTcie = 1u << 1, kDmaHtie = 1u << 2, kDmaCirc = 1u << 5,
                          kDmaMinc = 1u << 7, kDmaPsize32 = 2u << 8, kDmaMsize32 = 2u << 10,
                          kDmaPlVeryHigh = 3u << 12, kDmaPlHigh = 2u << 12;
inline constexpr uint32_t kDmamuxReqAdc1 = 5, kDmamuxReqAdc3 = 37;
constexpr uint32_t DmaFlagHt(unsigned ch) { return 1u << (4 * (ch - 1) + 2); }
constexpr uint32_t DmaFlagTc(unsigned ch) { return 1u << (4 * (ch - 1) + 1); }
constexpr uint32_t DmaFlagGlobal(unsigned ch) { return 1u << (4 * (ch - 1)); }

// USART2 (PA2 TX / PA3 RX, AF7: the ST-LINK virtual COM port on NUCLEO-G474RE)
inline constexpr uintptr_t kUsart2 = 0x40004400;
inline constexpr uintptr_t kUsartCr1 = 0x00, kUsartBrr = 0x0C, kUsartIsr = 0x1C, kUsartTdr = 0x28;
inline constexpr uint32_t kUsartCr1Ue = 1u << 0, kUsartCr1Te = 1u << 3, kUsartCr1Txeie = 1u << 7;
inline constexpr uint32_t kUsartIsrTxe = 1u << 7;

// FDCAN1 (PA11 RX / PA12 TX, AF9) and its message RAM (fixed layout on G4)
inline constexpr uintptr_t kFdcan1 = 0x40006400, kFdcan1Ram = 0x4000A400;
inline constexpr uintptr_t kFdcanDbtp = 0x00C, kFdcanCccr = 0x018, kFdcanNbtp = 0x01C, kFdcanIr = 0x050,
                           kFdcanIe = 0x054, kFdcanIls = 0x058, kFdcanIle = 0x05C, kFdcanRxgfc = 0x080,
                           kFdcanTxbc = 0x0C0, kFdcanTxfqs = 0x0C4, kFdcanTxbar = 0x0CC, kFdcanTxbtie = 0x0DC;
inline constexpr uint32_t kFdcanIrTc = 1u << 7, kFdcanIeTce = 1u << 7, kFdcanIleEint0 = 1u << 0;
inline constexpr uint32_t kCccrInit = 1u << 0, kCccrCce = 1u << 1, kCccrFdoe = 1u << 8, kCccrBrse = 1u << 9;
inline constexpr uint32_t kTxfqsFull = 1u << 21;
inline constexpr uintptr_t kFdcanRamTxBuffers = 0x278;  // 3 elements of 18 words
inline constexpr uint32_t kFdcanTxElementWords = 18;

// IWDG (LSI 32 kHz)
inline constexpr uintptr_t kIwdg = 0x40003000;
inline constexpr uintptr_t kIwdgKr = 0x00, kIwdgPr = 0x04, kIwdgRlr = 0x08, kIwdgSr = 0x0C;

// Interrupt lines
inline constexpr unsigned kIrqDma1Channel2 = 12;
inline constexpr unsigned kIrqFdcan1It0 = 21;
inline constexpr unsigned kIrqUsart2 = 38;

}  // namespace vlp::firmware::stm32
