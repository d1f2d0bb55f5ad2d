#!/usr/bin/python3
"""ctest: the virtual core's exception entry and return as the Cortex-M4F
does them (ARMv7-M B1.5.6-B1.5.8): with CONTROL.FPCA set the frame is 26
words, realigned to 8 bytes (stacked xPSR bit 9), EXC_RETURN 0xFFFFFFE9,
FPCA clear in the handler; return restores r0-r3, r12, s0-s15, FPSCR, SP.

  core_exception_test.py --work DIR   (assembles core_check/exception_frame.s)
"""
import argparse
import os
import struct
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import cortex_m4  # noqa: E402


class NoPeripherals:
    def next_event(self, now):
        return None

    def advance(self, now):
        pass


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--work", required=True)
    args = p.parse_args()
    os.makedirs(args.work, exist_ok=True)
    obj, elf = os.path.join(args.work, "exception_frame.o"), os.path.join(args.work, "exception_frame.elf")
    src = os.path.join(HERE, "core_check", "exception_frame.s")
    subprocess.run(["arm-none-eabi-as", "-o", obj, src], check=True)
    subprocess.run(["arm-none-eabi-ld", "-T", os.path.join(HERE, "core_check", "exception_frame.ld"), "-o", elf, obj],
                   check=True)
    core = cortex_m4.Core(elf)
    core.board = NoPeripherals()
    fault = core.run_until(20000)
    if fault:
        sys.exit("FAIL: %s" % fault)
    m = lambda a, n: struct.unpack("<%dI" % n, core.uc.mem_read(a, 4 * n))  # noqa: E731
    done, = m(0x20000200, 1)
    r2, r3, sp, s0, s15 = m(0x20000104, 5)
    control, exc_return = m(0x20000120, 2)
    want = {"the handler ran and thread code went on": done == 1,
            "r2, r3 restored": (r2, r3) == (0x11, 0x22),
            "SP restored after the realigned frame": sp == 0x20000FFC,
            "s0, s15 restored (FP context stacked)": (s0, s15) == (0x3F800000, 0x3F800000),
            "CONTROL.FPCA clear in the handler": not control & 4,
            "EXC_RETURN 0xFFFFFFE9 (thread, MSP, FP frame)": exc_return == 0xFFFFFFE9}
    for text, ok in want.items():
        print(("PASS: " if ok else "FAIL: ") + text)
    if not all(want.values()):
        sys.exit("FAIL: exception entry/return (r2 %x r3 %x sp %x s0 %x s15 %x control %x lr %x)"
                 % (r2, r3, sp, s0, s15, control, exc_return))


if __name__ == "__main__":
    main()
