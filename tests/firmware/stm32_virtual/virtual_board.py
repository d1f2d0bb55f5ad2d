#!/usr/bin/python3
"""Runs the STM32G474 image (the ELF `--target flash` programs) on the virtual
NUCLEO-G474RE: the anodes' ADC inputs play a capture, the UART stream and
the CAN frames are written out, and a JSON report gives the configuration
the registers produced (clocks, rates, bit timing, pins, watchdog) and the
load.

  virtual_board.py --elf vlp_firmware.elf --svd STM32G474.svd.xz --wiring firmware/README.md
                   --capture c.wav --uart uart.bin --candump can.log --report report.json
                   [--stall-at-s T] [--flip PERIPH.REG.FIELD] [--extra-s S]

Exit status 0 when the run ended cleanly (capture played, queues drained),
1 with a one-line `virtual-board: error: ...` naming the PC otherwise.
"""
import argparse
import json
import os
import re
import sys
import wave

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cortex_m4  # noqa: E402
import stm32g474  # noqa: E402
import svd  # noqa: E402

ANODES = ["X1", "X2", "Y1", "Y2"]   # the capture's channel order (docs/capture-format.md)


def read_wiring(readme):
    """Anode -> pin from firmware/README.md's 'Wiring:' line."""
    with open(readme) as f:
        text = f.read()
    m = re.search(r"Wiring:(.*?)(?:\n\n|Then)", text, re.S)
    if not m:
        raise ValueError("%s: no 'Wiring:' table" % readme)
    pins = dict(re.findall(r"\b([XY][12])\s+(P[A-G]\d+)", m.group(1)))
    if sorted(pins) != sorted(ANODES):
        raise ValueError("%s: the wiring table names %s, not X1 X2 Y1 Y2" % (readme, sorted(pins)))
    extra = dict(re.findall(r"(CAN transceiver|epoch pulse) on (P[A-G]\d+(?:/P[A-G]\d+)?)", m.group(1)))
    return pins, extra


def read_capture(path):
    with wave.open(path, "rb") as w:
        if w.getsampwidth() != 2 or w.getnchannels() != 4:
            raise ValueError("%s: want 4-channel 16-bit PCM" % path)
        rate = w.getframerate()
        raw = w.readframes(w.getnframes())
    import array
    a = array.array("h", raw)
    if sys.byteorder != "little":
        a.byteswap()
    return rate, [tuple(a[i:i + 4]) for i in range(0, len(a), 4)]


def write_candump(path, frames):
    with open(path, "w") as f:
        for t, ident, fd, brs, data in frames:
            sep = "##%X" % (1 if brs else 0) if fd else "#"
            f.write("(%.6f) can0 %03X%s%s\n" % (t, ident, sep, data.hex().upper()))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--elf", required=True)
    p.add_argument("--svd", required=True)
    p.add_argument("--wiring", required=True, help="firmware/README.md (its Wiring: line)")
    p.add_argument("--capture", required=True)
    p.add_argument("--uart", required=True)
    p.add_argument("--candump", required=True)
    p.add_argument("--report", required=True)
    p.add_argument("--stall-at-s", type=float, help="hang the main loop at this virtual time")
    p.add_argument("--flip", help="PERIPH.REG.FIELD: invert the field's lowest bit in every write (mutation check)")
    p.add_argument("--extra-s", type=float, default=0.02, help="run on after the capture so the links drain")
    p.add_argument("--max-s", type=float, default=10.0, help="virtual time limit")
    args = p.parse_args()
    try:
        device = svd.Device(args.svd)
        pins, _ = read_wiring(args.wiring)
        rate, frames = read_capture(args.capture)
        core = cortex_m4.Core(args.elf)
    except (OSError, ValueError, cortex_m4.Fault) as e:
        sys.exit("virtual-board: error: %s" % e)
    flip = tuple(args.flip.split(".")) if args.flip else None
    if flip:
        device.register(flip[0], flip[1]).field(flip[2])  # names must exist
    wiring = {pin: ANODES.index(anode) for anode, pin in pins.items()}
    board = stm32g474.Board(core, device, frames, wiring, flip)

    fault = None
    stalled = False
    # Boot: run until the TIM6 trigger starts (or a fault), then for the capture.
    while fault is None and not core.reset_requested:
        step = int(170e6 * (0.05 if stalled else 0.001))
        if args.stall_at_s is not None and not stalled and core.cycles >= args.stall_at_s * board.sysclk():
            stalled = core.stall()
        fault = core.run_until(core.cycles + step)
        s = board.seconds()
        if board.tim6_start is not None and board.samples_used >= len(frames) and args.stall_at_s is None:
            if s >= board.seconds(board.tim6_start) + len(frames) / rate + args.extra_s and \
                    board.uart_tdr is None and board.uart_shift_end is None and not board.can_queue:
                break
        if s > args.max_s:
            if args.stall_at_s is None:
                fault = "virtual time limit %.1f s reached (capture %d of %d frames converted)" % (
                    args.max_s, board.samples_used, len(frames))
            break
        if board.tim6_start is None and s > 0.5:
            fault = "no acquisition after 0.5 s: TIM6 never started"
    report = board.report()
    report.update({
        "instructions": core.cycles, "idle_cycles": core.idle_cycles,
        "longest_awake_cycles": core.longest_awake,
        "busy_fraction": (core.cycles - core.idle_cycles) / core.cycles if core.cycles else 0.0,
        "capture_rate_hz": rate, "capture_frames": len(frames),
        "reset_requested": core.reset_requested, "fault": fault, "wiring": pins,
        "stalled_at_s": board.seconds(core.stalled_at) if core.stalled_at is not None else None,
    })
    if board.tim6_start is not None and board.samples_used:
        run = core.cycles - board.tim6_start
        idle = core.idle_cycles
        report["busy_cycles_per_sample"] = (run - idle) / board.samples_used if run > idle else None
    with open(args.uart, "wb") as f:
        f.write(bytes(board.uart))
    write_candump(args.candump, board.can_frames)
    with open(args.report, "w") as f:
        json.dump(report, f, indent=1, default=str)
    if fault and not (args.stall_at_s is not None and core.reset_requested):
        sys.exit("virtual-board: error: %s" % fault)
    if core.reset_requested and args.stall_at_s is None:
        sys.exit("virtual-board: error: the board reset at %.6f s (%s)" % (
            board.seconds(), "watchdog" if board.watchdog_reset_at else "SYSRESETREQ"))


if __name__ == "__main__":
    main()
