#!/usr/bin/python3
"""ctest: the watchdog resets the virtual board when the receiver loop hangs.
The harness parks the main loop (interrupts still run) at --stall-at-s; the
IWDG, started and kicked by the image, must reset the chip one timeout
(prescaler and reload per the registers, LSI 32 kHz) after the last kick,
and not before: while the loop runs, no reset.

  watchdog_test.py --elf ELF --svd SVD --readme firmware/README.md --work DIR
"""
import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from derived_config_test import make_capture  # noqa: E402


def main():
    p = argparse.ArgumentParser()
    for a in ("--elf", "--svd", "--readme", "--work"):
        p.add_argument(a, required=True)
    args = p.parse_args()
    os.makedirs(args.work, exist_ok=True)
    capture = os.path.join(args.work, "capture.wav")
    make_capture(capture, 1000000, 20000)
    report = os.path.join(args.work, "report.json")
    stall = 0.012
    r = subprocess.run(["/usr/bin/python3", os.path.join(HERE, "virtual_board.py"), "--elf", args.elf, "--svd", args.svd,
                        "--wiring", args.readme, "--capture", capture, "--uart", os.path.join(args.work, "uart.bin"),
                        "--candump", os.path.join(args.work, "can.log"), "--report", report,
                        "--stall-at-s", str(stall), "--max-s", "4"], capture_output=True, text=True)
    print(r.stderr.strip())
    with open(report) as f:
        rep = json.load(f)
    reset, stalled, timeout = rep["watchdog_reset_at_s"], rep["stalled_at_s"], rep["iwdg_timeout_s"]
    kick = rep["iwdg_max_kick_interval_s"] or 0
    print("stalled at %s s, watchdog reset at %s s, timeout %s s, longest kick interval before %.6f s"
          % (stalled, reset, timeout, kick))
    if reset is None or stalled is None or timeout is None:
        sys.exit("FAIL: no watchdog reset after the main loop hung")
    hang = reset - stalled
    if not timeout - kick - 1e-3 <= hang <= timeout + 1e-3:
        sys.exit("FAIL: reset %.6f s after the hang, the timeout is %.6f s" % (hang, timeout))
    print("PASS: the IWDG reset the board %.3f s after the main loop hung (timeout %.3f s)" % (hang, timeout))


if __name__ == "__main__":
    main()
