/* STM32G474RE: 512 KiB flash; SRAM1 + SRAM2 = 96 KiB contiguous at 0x20000000
   (the 32 KiB CCM SRAM is left out: the DMA cannot reach it). */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 512K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 96K
}
ENTRY(Reset_Handler)
_stack_size = 8K;
INCLUDE cortex_m_sections.ld
