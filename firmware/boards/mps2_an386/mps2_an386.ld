/* MPS2 AN386 under QEMU: 4 MiB code SRAM at 0 (the flash alias), 4 MiB SRAM at 0x20000000. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
ENTRY(Reset_Handler)
INCLUDE cortex_m_sections.ld
