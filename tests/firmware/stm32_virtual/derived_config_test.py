#!/usr/bin/python3
"""ctest: the STM32G474 image boots on the virtual board (every register
access checked against ST's SVD) and the configuration its registers
produce equals the documented one:

  SYSCLK 170 MHz with the FLASH latency legal for it (RM0440 table 9) in
  range 1 boost; TIM6 at the image's fs; an ADC conversion shorter than
  1/fs; USART2 921600 baud within 1 %; FDCAN1 500 kbit/s nominal and
  2 Mbit/s data with sample points 75..90 %; the pins equal to
  firmware/README.md's wiring table; the watchdog's timeout and kicks.

  derived_config_test.py --elf ELF --svd SVD --readme firmware/README.md
                         --config "VLP_STM32_CONFIG words" --work DIR [--flip P.R.F]
"""
import argparse
import json
import math
import os
import struct
import subprocess
import sys
import wave

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from virtual_board import read_wiring  # noqa: E402

failures = []


def check(ok, text):
    print(("PASS: " if ok else "FAIL: ") + text)
    if not ok:
        failures.append(text)


def make_capture(path, fs, frames):
    """A small 4-anode capture: tones well inside the 12-bit range."""
    with wave.open(path, "wb") as w:
        w.setnchannels(4)
        w.setsampwidth(2)
        w.setframerate(fs)
        data = bytearray()
        for i in range(frames):
            v = int(400 * math.sin(2 * math.pi * 50000 * i / fs))
            data += struct.pack("<4h", v, -v, v // 2, -v // 2)
        w.writeframes(bytes(data))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--elf", required=True)
    p.add_argument("--svd", required=True)
    p.add_argument("--readme", required=True)
    p.add_argument("--config", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--flip")
    args = p.parse_args()
    os.makedirs(args.work, exist_ok=True)
    words = dict(w.split("=", 1) for w in args.config.split() if "=" in w)
    fs = int(words.get("fs", "1000000"))
    capture = os.path.join(args.work, "capture.wav")
    make_capture(capture, fs, 3000)
    report_path = os.path.join(args.work, "report.json")
    cmd = ["/usr/bin/python3", os.path.join(HERE, "virtual_board.py"), "--elf", args.elf, "--svd", args.svd,
           "--wiring", args.readme, "--capture", capture, "--uart", os.path.join(args.work, "uart.bin"),
           "--candump", os.path.join(args.work, "can.log"), "--report", report_path, "--extra-s", "0.001"]
    if args.flip:
        cmd += ["--flip", args.flip]
    r = subprocess.run(cmd, capture_output=True, text=True)
    print(r.stderr.strip())
    check(r.returncode == 0, "the image ran on the virtual board with every access legal per the SVD")
    if not os.path.exists(report_path):
        sys.exit("FAIL: no report")
    with open(report_path) as f:
        rep = json.load(f)

    check(rep["sysclk_hz"] == 170e6 and rep["hclk_hz"] == 170e6, "SYSCLK = HCLK = %.0f Hz (170 MHz)" % rep["sysclk_hz"])
    check(rep["voltage_mode"] == "range1_boost", "voltage range %s (range 1 boost above 150 MHz)" % rep["voltage_mode"])
    check(rep["flash_latency_required"] is not None and rep["flash_latency"] >= rep["flash_latency_required"],
          "FLASH latency %d WS, %s needed at HCLK (RM0440 table 9)" % (rep["flash_latency"], rep["flash_latency_required"]))
    check(abs(rep["tim6_rate_hz"] - fs) < 1e-6 * fs, "TIM6 update rate %.3f Hz = fs %d" % (rep["tim6_rate_hz"], fs))
    for common, t in rep["adc_conversion_s"].items():
        check(t < 1.0 / fs, "%s conversion %.3f us < 1/fs = %.3f us (ADC clock %.1f MHz)"
              % (common, t * 1e6, 1e6 / fs, rep["adc_clock_hz"][common] / 1e6))
    check(rep["samples_converted"] > 0 and rep["dma_transfers"] == 2 * rep["samples_converted"],
          "%d TIM6-triggered conversion pairs, %d DMA transfers (both pair streams)"
          % (rep["samples_converted"], rep["dma_transfers"]))
    baud = rep["usart2_baud"]
    check(abs(baud / 921600 - 1) < 0.01, "USART2 %.0f baud, %.3f %% from 921600" % (baud, 100 * (baud / 921600 - 1)))
    check(rep["usart2_frame_bits"] == 10, "USART2 8N1 (%s bits a byte)" % rep["usart2_frame_bits"])
    check(abs(rep["fdcan_nominal_bps"] - 500e3) < 1, "FDCAN1 nominal %.0f bit/s" % rep["fdcan_nominal_bps"])
    check(abs(rep["fdcan_data_bps"] - 2e6) < 1, "FDCAN1 data %.0f bit/s" % rep["fdcan_data_bps"])
    for k in ("fdcan_nominal_sample_point", "fdcan_data_sample_point"):
        check(0.75 <= rep[k] <= 0.90, "%s %.1f %% within 75..90 %%" % (k, 100 * rep[k]))
    check(rep["fdcan_fd"] and rep["fdcan_brs"], "FDCAN1 FD with bit-rate switching enabled")
    # The pin map against firmware/README.md's wiring table.
    anodes, extra = read_wiring(args.readme)
    pins = rep["pins"]
    for anode, pin in sorted(anodes.items()):
        check(pins.get(pin) == "analog", "%s on %s: %s (analog)" % (anode, pin, pins.get(pin)))
    can_pins = extra.get("CAN transceiver", "").split("/")
    check(len(can_pins) == 2 and all(pins.get(pn) == "af9" for pn in can_pins),
          "CAN transceiver on %s: %s (AF9 = FDCAN1)" % ("/".join(can_pins), [pins.get(pn) for pn in can_pins]))
    epoch = extra.get("epoch pulse")
    check(epoch is not None and pins.get(epoch) == "output", "epoch pulse on %s: %s" % (epoch, pins.get(epoch)))
    check(pins.get("PA2") == "af7", "USART2 TX on PA2 (ST-LINK VCP): %s (AF7)" % pins.get("PA2"))
    t = rep["iwdg_timeout_s"]
    check(t is not None and 1.5 <= t <= 2.5, "IWDG timeout %s s (2 s documented)" % t)
    kick = rep["iwdg_max_kick_interval_s"]
    check(kick is not None and t is not None and kick < t / 10, "longest kick interval %s s, well inside the timeout" % kick)
    if failures:
        sys.exit("FAIL: %d checks failed" % len(failures))
    print("PASS: all derived-configuration checks")


if __name__ == "__main__":
    main()
