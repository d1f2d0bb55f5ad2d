// Proves the board's watchdog: initialise, then spin without kicking. The
// CMSDK watchdog's NMI must end the run with status 3 (fw-qemu test).
#include "board.h"
#include "firmware_main.h"

namespace vlp::firmware {

void FirmwareMain() {
  board::Init();
  board::Log("vlp-fw: spinning without kicking the watchdog");
  for (;;) {
    asm volatile("nop");
  }
}

}  // namespace vlp::firmware
