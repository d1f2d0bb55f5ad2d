#include "firmware_main.h"

#include "app_ring.h"
#include "board.h"
#include "receiver_app.h"

namespace vlp::firmware {
namespace {
// The DMA target: in .bss, never on the heap.
AppRing ring;
}  // namespace

void FirmwareMain() {
  board::Init();
  const int status = RunReceiverApp(ring);
  board::Exit(status);
}

}  // namespace vlp::firmware
