// Checks the board's instruction counter: a loop of known length (4
// instructions per turn: 2 nops, subs, bne) timed with board::CycleCount().
// Under -icount shift=0 the ratio must be 1; tools/bench-firmware prints it.
#include "board.h"
#include "firmware_main.h"
#include "text_format.h"

namespace vlp::firmware {

void FirmwareMain() {
  board::Init();
  constexpr uint32_t kTurns = 1000000;
  const uint64_t t0 = board::CycleCount();
  uint32_t n = kTurns;
  asm volatile(
      "1: nop\n"
      "   nop\n"
      "   subs %0, %0, #1\n"
      "   bne 1b\n"
      : "+r"(n));
  const uint64_t counted = board::CycleCount() - t0;
  TextLine line;
  line.Add("calibration: expected_instructions=").Add(uint64_t{4} * kTurns).Add(" counted=").Add(counted);
  board::Log(line.c_str());
  board::Exit(0);
}

}  // namespace vlp::firmware
